#pragma once
// Generic bearing network (docs/theory/thermal_network.md): shaft - inner ring - rolling elements - outer ring -
// housing, with convection and radiation of the housing and convection of the exposed shaft to ambient. Conductances
// come from the geometry, the solved contacts and the correlation library; used by the P0, P2 and P3 examples.
#include <string>
#include <vector>

#include "rbsim/geometry/bearing_geometry.hpp"
#include "rbsim/mechanics/quasi_static.hpp"
#include "rbsim/thermal/network.hpp"

namespace rbsim {

struct BearingNetworkInputs {
  double ambient_K = 293.15;
  int bearings = 1; ///< identical bearings sharing the housing and shaft (a pair: 2)
  // Housing: a steel ring around the outer ring(s)
  double housing_outer_diameter_m = 0.0;
  double housing_width_m = 0.0;
  double housing_conductivity = 50.0;
  double housing_emissivity = 0.81;
  // Exposed shaft (convection while rotating) and the shaft's conduction path to its drive/support, if any.
  double shaft_diameter_m = 0.0;
  double shaft_exposed_length_m = 0.0;
  double shaft_to_ambient_resistance_K_per_W = 0.0; ///< 0: none
  double shaft_speed_rad_s = 0.0;
  double ring_width_m = 0.0; ///< bearing width for the ring conduction
  double inner_heat_W = 0.0, outer_heat_W = 0.0;
};

/// Node indices (ambient 0, shaft 1, inner ring 2, elements 3, outer ring 4, housing 5).
struct BearingNodes {
  static constexpr int ambient = 0, shaft = 1, inner_ring = 2, elements = 3, outer_ring = 4, housing = 5;
};

/// Builds the network; `warnings` receives correlation validity warnings.
ThermalNetwork bearing_network(const BearingGeometry& g, const QuasiStaticResult& state, const BearingNetworkInputs& in,
                               std::vector<std::string>* warnings);

/// Thermal conductance of the loaded contacts between the elements and one raceway (W/K): Holm/Yovanovich
/// constriction of two half-spaces at each contact spot, G = 2 k sqrt(a b) (point) or, per roller slice band,
/// G = k (2 b l) / (D/2) (conduction across the roller half-thickness), summed over the contacts.
double contact_conductance(const BearingGeometry& g, const QuasiStaticResult& state, bool inner);

} // namespace rbsim
