#pragma once
// Physical and numerical constants (SI).
#include <numbers>

namespace rbsim::constants {
inline constexpr double pi = std::numbers::pi;
inline constexpr double zero_celsius_K = 273.15;
inline constexpr double gravity_m_per_s2 = 9.80665;
inline constexpr double rpm_to_rad_per_s = 2.0 * pi / 60.0;
} // namespace rbsim::constants
