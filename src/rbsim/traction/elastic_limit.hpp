#pragma once
// The fluid's elastic limit on a traction law (Johnson & Tevaarwerk 1977; docs/theory/traction.md, "Elastic limit"):
// a fluid element entering the contact shears elastically, its stress growing with the distance it has travelled,
// until it reaches the stress the traction law gives at the contact's sliding speed; beyond that point it flows.
// Integrated over the transit (uniform pressure along the rolling direction) this gives a closed form: linear,
// F = k_e v_s, while k_e |v_s| <= F_L / 2 (F_L = mu(v_s) Q, the law alone), and F_L (1 - F_L / (4 k_e |v_s|)) beyond,
// which tends to F_L. The two branches meet with equal value and slope for any law, so the traction curve is
// continuously differentiable through the stick-slip transition (a lumped elastic element in series with the law,
// the form used until 2026-12-17, has a kink there), and its slope at v_s = 0 is k_e, not eta(p) / h.
#include "rbsim/traction/traction.hpp"

namespace rbsim {

/// Shear stiffness k_e = G A t / h of the film: shear modulus G, loaded area A, mean transit time t = (rolling-
/// direction semi-axis)/(entrainment speed, at least 1 mm/s), film h. N s/m: force per sliding speed.
double film_shear_stiffness(double shear_modulus_Pa, double area_m2, double rolling_semi_axis_m, double film_m,
                            double entrainment_speed_m_s);

/// Traction force (signed like state.sliding_speed_m_s) for the contact in `state` carrying `load_N`; `stiffness`
/// = k_e (0 or less: the traction law alone, mu(v_s) Q).
double elastic_limited_traction_N(const TractionModel& law, const TractionState& state, double load_N,
                                  double stiffness);

} // namespace rbsim
