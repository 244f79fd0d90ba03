#pragma once
// Heat-transfer coefficient of air on a named surface by one of P2's correlations (Table 1; docs/theory/
// thermal_correlations.md), evaluated at the surface temperature: the FEM's temperature-dependent boundaries.
#include <string>
#include <vector>

namespace rbsim {

struct SurfaceConvection {
  enum class Kind {
    fixed,                 ///< a given coefficient
    vertical_plate,        ///< P2 Table 1 no. 1 (laminar, Churchill-Chu form), length: the plate's height
    horizontal_plate_up,   ///< no. 3, Nu = 0.54 Ra^0.25, length: area / perimeter
    horizontal_plate_down, ///< no. 2, Nu = 0.27 Ra^0.25
    cylinder,              ///< nos. 4-5: rotating (or resting) cylinder of the given diameter
    ball,                  ///< no. 6: rotating ball, Re_D = omega D^2 / nu
  };
  Kind kind = Kind::fixed;
  double length_m = 0.0;        ///< plate length, cylinder or ball diameter
  double speed_rad_s = 0.0;     ///< cylinder: its rotation; ball: its spin
  double fixed_W_per_m2K = 0.0; ///< fixed
};

/// Names as the case file spells them ("fixed", "vertical_plate", ...), in Kind order.
const std::vector<std::string>& surface_convection_names();

/// h (W/m^2 K) at surface temperature Ts and ambient Ta (air properties at the film temperature).
double air_heat_transfer_coefficient(const SurfaceConvection& s, double Ts_K, double Ta_K);

} // namespace rbsim
