#include "rbsim/mechanics/quasi_static.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rbsim/contact/hertz_line.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/mechanics/ball_bearing.hpp"
#include "rbsim/mechanics/roller_bearing.hpp"

namespace rbsim {

void applied_load_vector(const OperatingPoint& op, double out[5]) {
  const double c = std::cos(op.radial_load_angle_rad), s = std::sin(op.radial_load_angle_rad);
  out[0] = op.axial_load_N;
  out[1] = op.radial_load_N * c;
  out[2] = op.radial_load_N * s;
  // The moment tilts the ring in the plane at azimuth phi: (M_y, M_z) = M (-sin phi, cos phi), the sense in which a
  // tilt theta in that plane moves a point at axial position X radially by theta X along phi.
  const double phi = std::isnan(op.tilt_moment_angle_rad) ? op.radial_load_angle_rad : op.tilt_moment_angle_rad;
  out[3] = -op.tilt_moment_Nm * std::sin(phi);
  out[4] = op.tilt_moment_Nm * std::cos(phi);
}

/// An interference fit must not load the contacts beyond the static limit at rest (ISO 76), or the bearing cannot
/// be assembled without permanent raceway deformation.
void check_assembly(const BearingGeometry& g, const QuasiStaticOptions& o) {
  if (g.radial_clearance_m >= 0.0) return;
  const double interference = -0.5 * g.radial_clearance_m; // radial, shared by the two contacts of an element
  const double Ep = reduced_modulus(g.ring_material, g.element_material);
  const double D = g.element_diameter_m;
  double p_inner = 0.0, limit = 0.0;
  if (is_ball(g.type)) {
    const double gamma = D / g.pitch_diameter_m;
    const double Ry_i = g.inner_groove_radius_m * D / (2.0 * g.inner_groove_radius_m - D);
    const double Ry_o = g.outer_groove_radius_m * D / (2.0 * g.outer_groove_radius_m - D);
    const double Ki = hertz_point_stiffness(0.5 * D * (1.0 - gamma), Ry_i, Ep, o.hertz);
    const double Ko = hertz_point_stiffness(0.5 * D * (1.0 + gamma), Ry_o, Ep, o.hertz);
    const double Q = std::pow(interference / (std::pow(Ki, -2.0 / 3.0) + std::pow(Ko, -2.0 / 3.0)), 1.5);
    p_inner = hertz_point(Q, 0.5 * D * (1.0 - gamma), Ry_i, Ep, o.hertz).max_pressure_Pa;
    limit = o.assembly_pressure_limit_ball_Pa;
  } else {
    const double Q = palmgren_load(0.5 * interference, g.element_length_m, Ep);
    p_inner = hertz_line(Q / g.element_length_m, 0.5 * D * (1.0 - D / g.pitch_diameter_m), Ep).max_pressure_Pa;
    limit = o.assembly_pressure_limit_roller_Pa;
  }
  if (p_inner > limit) {
    std::ostringstream os;
    os.precision(4);
    os << g.radial_clearance_m * 1e6 << " um (interference) loads every element to a contact pressure of "
       << p_inner * 1e-9 << " GPa at rest, above the static limit of " << limit * 1e-9
       << " GPa (ISO 76): the bearing cannot be assembled";
    throw InputError("bearing.radial_clearance", os.str());
  }
}

QuasiStaticResult solve_quasi_static(const BearingGeometry& g, const Lubricant& lub, const OperatingPoint& op,
                                     const QuasiStaticOptions& options) {
  check_assembly(g, options);
  if (g.type == BearingType::angular_contact_ball && g.arrangement == Arrangement::single && !(op.axial_load_N > 0.0) &&
      !op.held[0] && (op.radial_load_N != 0.0 || op.tilt_moment_Nm != 0.0))
    throw InputError("operating.axial_load",
                     "a single angular-contact ball bearing needs a positive axial load (along its contact direction) "
                     "to carry radial load or moment");
  if (!is_ball(g.type)) return solve_roller_bearing(g, lub, op, options);
  QuasiStaticResult r = solve_ball_bearing(g, lub, op, options);
  // The axial load each row carries through its inner-ring contacts (a preloaded pair's preload at this state).
  r.row_axial_load_N.assign(std::max(1, g.rows()), 0.0);
  for (const ElementReport& e : r.elements) {
    const int row = std::clamp(e.row, 0, g.rows() - 1);
    for (const ContactReport* k : {&e.inner, &e.inner_second})
      if (k->loaded) r.row_axial_load_N[row] += k->load_N * std::abs(std::sin(k->contact_angle_rad));
  }
  return r;
}

} // namespace rbsim
