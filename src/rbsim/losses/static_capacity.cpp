#include "rbsim/losses/static_capacity.hpp"

#include <algorithm>
#include <cmath>

namespace rbsim {

double static_load_rating_N(const BearingGeometry& g, HertzMethod method) {
  const double D = g.element_diameter_m;
  const double alpha = g.free_contact_angle_rad();
  const double ca = std::cos(alpha);
  if (!is_ball(g.type))
    return 44e6 * (1.0 - D * ca / g.pitch_diameter_m) * g.element_count * g.element_length_m * D * ca;
  const double Ep = reduced_modulus(g.ring_material, g.element_material);
  const double gamma = D * ca / g.pitch_diameter_m;
  const double limit_Pa = 4.2e9;
  // p0 grows as Q^(1/3): the load reaching the limit follows from p0 at 1 N.
  const auto limit_load = [&](double Rx, double r_groove) {
    const double Ry = r_groove * D / (2.0 * r_groove - D);
    const double p1 = hertz_point(1.0, Rx, Ry, Ep, method).max_pressure_Pa;
    return std::pow(limit_Pa / p1, 3.0);
  };
  const double Q_inner = limit_load(0.5 * D * (1.0 - gamma), g.inner_groove_radius_m);
  const double Q_outer = limit_load(0.5 * D * (1.0 + gamma), g.outer_groove_radius_m);
  return g.element_count * std::max(ca, 1e-3) * std::min(Q_inner, Q_outer) / 5.0 * g.rows();
}

} // namespace rbsim
