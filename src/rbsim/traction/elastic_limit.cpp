#include "rbsim/traction/elastic_limit.hpp"

#include <algorithm>
#include <cmath>

namespace rbsim {

double film_shear_stiffness(double G, double area, double semi_axis, double film, double entrainment) {
  if (!(film > 0.0) || !(G > 0.0)) return 0.0;
  return G * area * semi_axis / (film * std::max(entrainment, 1e-3));
}

double elastic_limited_traction_N(const TractionModel& law, const TractionState& s, double load, double ke) {
  const double vs = s.sliding_speed_m_s;
  const double law_force = law.coefficient(s) * load; // mu(v_s) Q, odd in v_s
  if (!(ke > 0.0)) return law_force;
  if (vs == 0.0 || !(load > 0.0)) return 0.0;
  // Stress at a distance x from the inlet: G (v_s / u) x / h until it reaches F_L / A. With the mean distance a
  // (the semi-axis of k_e's transit time) the elastic stress reaches F_L at x* = a F_L / (k_e v_s); averaged over
  // the length 2a: F = k_e v_s for x* >= 2a, F = F_L (1 - x* / (4a)) otherwise.
  const double elastic = ke * vs;
  const double limit = law_force;
  if (!(std::abs(limit) > 0.0)) return 0.0;
  const double ratio = elastic / limit; // > 0: mu is odd, so both carry the sign of v_s
  if (!(ratio > 0.5)) return ratio > 0.0 ? elastic : 0.0;
  return limit * (1.0 - 0.25 / ratio);
}

} // namespace rbsim
