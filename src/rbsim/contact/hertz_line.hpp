#pragma once
// Hertz line contact and the Palmgren load-deflection relation for (sliced) rollers (docs/theory/hertz.md).
namespace rbsim {

struct HertzLineResult {
  double half_width_m = 0.0;    ///< b, semi-width in the rolling direction
  double max_pressure_Pa = 0.0; ///< p0 = 2 w / (pi b)
};

/// Half-width b = sqrt(8 w R / (pi E')) and p0 for load per unit length w (N/m) and effective radius R.
HertzLineResult hertz_line(double load_per_length_N_per_m, double Rx_m, double reduced_modulus_Pa);

/// Palmgren: delta = 3.84e-5 Q^0.9 / l^0.8 (mm, N), i.e. Q = 8.06e4 l^(8/9) delta^(10/9), for steel-steel
/// (E' = 2.28e11 Pa); scaled linearly with E'/2.28e11 for other materials. Per contact (one raceway).
double palmgren_stiffness_SI(double length_m, double reduced_modulus_Pa);
inline constexpr double palmgren_exponent = 10.0 / 9.0;
double palmgren_load(double approach_m, double length_m, double reduced_modulus_Pa);
/// Stiffness of one of n laminae of a roller of effective length l (ISO/TS 16281): 1/n of the whole roller's,
/// q_k = (K(l)/n) delta_k^(10/9), so that a uniformly loaded roller gives Palmgren's law whatever n.
double lamina_stiffness_SI(double length_m, int laminae, double reduced_modulus_Pa);
/// Approach of a lamina carrying q (N) on a roller of length l cut into n laminae.
double lamina_approach(double lamina_load_N, double length_m, int laminae, double reduced_modulus_Pa);
double palmgren_approach(double load_N, double length_m, double reduced_modulus_Pa);

} // namespace rbsim
