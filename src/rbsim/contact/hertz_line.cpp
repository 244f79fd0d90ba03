#include "rbsim/contact/hertz_line.hpp"

#include <cmath>

#include "rbsim/core/constants.hpp"

namespace rbsim {

namespace {
// E' of steel-steel (E = 208 GPa, nu = 0.3) for which Palmgren's constant was established.
constexpr double palmgren_reference_modulus_Pa = 2.0 / (2.0 * (1.0 - 0.09) / 208e9);
} // namespace

HertzLineResult hertz_line(double w, double Rx, double Ep) {
  HertzLineResult r;
  if (w <= 0.0) return r;
  r.half_width_m = std::sqrt(8.0 * w * Rx / (constants::pi * Ep));
  r.max_pressure_Pa = 2.0 * w / (constants::pi * r.half_width_m);
  return r;
}

double palmgren_stiffness_SI(double length_m, double Ep) {
  // 8.06e4 N mm^(-10/9) mm^(-8/9) = 8.06e4 * 1e3^(10/9) * 1e3^(8/9) N m^-2 = 8.06e10 in SI.
  return 8.06e10 * std::pow(length_m, 8.0 / 9.0) * (Ep / palmgren_reference_modulus_Pa);
}

double palmgren_load(double approach_m, double length_m, double Ep) {
  if (approach_m <= 0.0) return 0.0;
  return palmgren_stiffness_SI(length_m, Ep) * std::pow(approach_m, palmgren_exponent);
}

double lamina_stiffness_SI(double length_m, int laminae, double Ep) {
  return palmgren_stiffness_SI(length_m, Ep) / laminae;
}

double lamina_approach(double lamina_load_N, double length_m, int laminae, double Ep) {
  if (lamina_load_N <= 0.0) return 0.0;
  return std::pow(lamina_load_N / lamina_stiffness_SI(length_m, laminae, Ep), 1.0 / palmgren_exponent);
}

double palmgren_approach(double load_N, double length_m, double Ep) {
  if (load_N <= 0.0) return 0.0;
  return std::pow(load_N / palmgren_stiffness_SI(length_m, Ep), 1.0 / palmgren_exponent);
}

} // namespace rbsim
