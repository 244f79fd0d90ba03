#include "rbsim/thermal/surface_convection.hpp"

#include <algorithm>
#include <cmath>

#include "rbsim/thermal/bearing_network.hpp"
#include "rbsim/thermal/correlations.hpp"

namespace rbsim {

const std::vector<std::string>& surface_convection_names() {
  static const std::vector<std::string> names = {
      "fixed", "vertical_plate", "horizontal_plate_up", "horizontal_plate_down", "cylinder", "ball"};
  return names;
}

double air_heat_transfer_coefficient(const SurfaceConvection& s, double Ts, double Ta) {
  using K = SurfaceConvection::Kind;
  if (s.kind == K::fixed) return s.fixed_W_per_m2K;
  if (s.kind == K::cylinder) return cylinder_air_coefficient(Ts, Ta, s.length_m, s.speed_rad_s);
  const AirProperties air = air_properties(0.5 * (Ts + Ta));
  const double L = s.length_m;
  if (s.kind == K::ball) {
    const double Re = std::abs(s.speed_rad_s) * L * L / air.kinematic_viscosity;
    return rotating_ball(std::max(Re, 1.0), air.prandtl).value * air.conductivity / L;
  }
  // Free convection: Ra from the magnitude of the difference (a surface cooler than the air is heated alike); Ra >= 1
  // keeps h finite and positive as the difference vanishes.
  const double Ra = std::max(grashof(air.expansion, std::abs(Ts - Ta), L, air.kinematic_viscosity) * air.prandtl, 1.0);
  const double Nu = s.kind == K::vertical_plate        ? vertical_plate(Ra, air.prandtl).value
                    : s.kind == K::horizontal_plate_up ? horizontal_plate_hot_up(Ra).value
                                                       : horizontal_plate_hot_down(Ra).value;
  return Nu * air.conductivity / L;
}

} // namespace rbsim
