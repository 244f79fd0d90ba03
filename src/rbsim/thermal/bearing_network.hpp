#pragma once
#include <array>
// Generic bearing network (docs/theory/thermal_network.md): shaft - inner ring - rolling elements - outer ring -
// housing (or the bare, possibly rotating, outer ring), with convection and radiation to ambient air, optionally an
// oil held at a fixed temperature washing the raceways and elements, and optionally the EHL film resistance in series
// with each contact (P0 eq. 21). Conductances come from the geometry, the solved contacts and the correlation
// library; used by the P0, P2 and P3 examples.
#include <string>
#include <vector>

#include "rbsim/geometry/bearing_geometry.hpp"
#include "rbsim/mechanics/quasi_static.hpp"
#include "rbsim/thermal/network.hpp"

namespace rbsim {

/// How the oil in the bearing cavity exchanges heat with the raceways and elements.
enum class OilConvection {
  none,        ///< no oil node (grease, or oil not modelled)
  flat_plate,  ///< P0 eq. 20: laminar flat plate, D_x and V_x as P0 defines them
  bearing_oil, ///< P1 eq. 15-16 (Harris): one coefficient for every wetted surface
};

struct BearingNetworkInputs {
  double ambient_K = 293.15;
  int bearings = 1; ///< identical bearings sharing the housing and shaft (a pair: 2)
  // Housing: a steel ring around the outer ring(s); outer diameter 0: no housing, the outer ring's outside surface
  // convects (rotating cylinder at the outer ring's speed) and radiates to ambient itself.
  double housing_outer_diameter_m = 0.0;
  double housing_width_m = 0.0;
  double housing_conductivity = 50.0;
  double housing_emissivity = 0.81;
  double outer_surface_emissivity = 0.3; ///< bare outer ring (no housing)
  // Exposed shaft (forced convection while rotating, free convection when fixed) and its conduction path to its
  // drive/support, if any.
  double shaft_diameter_m = 0.0;
  double shaft_exposed_length_m = 0.0;
  double shaft_to_ambient_resistance_K_per_W = 0.0; ///< 0: none
  // Oil at a fixed temperature (sump, jet or splash from a cooled circuit).
  OilConvection oil_convection = OilConvection::none;
  double oil_K = 0.0;
  double oil_conductivity = 0.0, oil_kinematic_viscosity = 0.0, oil_prandtl = 0.0; ///< at oil_K
  bool contact_film = false; ///< EHL film conductance (P0 eq. 21) in series with each contact's conduction
  // Set by the pipeline from the case.
  double inner_speed_rad_s = 0.0, outer_speed_rad_s = 0.0;
  double ring_width_m = 0.0;                     ///< bearing width for the ring conduction and wetted areas
  double inner_heat_W = 0.0, outer_heat_W = 0.0; ///< H_i, H_e: heat at the raceway contacts, shared 1:1
  double elements_heat_W = 0.0;                  ///< heat generated in the elements and the cage
};

/// Node indices (ambient 0, shaft 1, inner ring 2, elements 3, outer ring 4, housing 5). Without a housing, node 5
/// is the outer ring's outside surface. Further nodes (housing surface, oil) are found by name.
struct BearingNodes {
  static constexpr int ambient = 0, shaft = 1, inner_ring = 2, elements = 3, outer_ring = 4, housing = 5;
};

/// Builds the network; `warnings` receives correlation validity warnings.
ThermalNetwork bearing_network(const BearingGeometry& g, const QuasiStaticResult& state, const BearingNetworkInputs& in,
                               std::vector<std::string>* warnings);

/// Heat-transfer coefficient (W/m^2 K) of air on a cylinder of `diameter` turning at `speed` (P2 Table 1: forced
/// while it rotates, mixed/free at rest), at the film temperature of surface Ts and ambient Tamb.
double cylinder_air_coefficient(double Ts_K, double Tamb_K, double diameter_m, double speed_rad_s);

/// Oil heat-transfer coefficients (W/m^2 K) of the wetted inner raceway, elements and outer raceway, as the network
/// uses them: P0 eq. 20 (flat plate at the element set's orbit speed) or P1 eq. 15-17 (one k_a for all); zero without
/// oil convection. `warnings` receives validity notes.
std::array<double, 3> oil_coefficients(const BearingGeometry& g, const BearingNetworkInputs& in,
                                       std::vector<std::string>* warnings);

/// Dimensionless resistance R' k (R' per unit length, K m / W) from a contact strip of half-angle theta0 on a long
/// cylinder to the cylinder's mean temperature, the heat entering uniformly over the strip and leaving through the
/// diametrically opposite one (a roller between its two raceways): the Fourier solution of Laplace's equation in the
/// disk, R' k = (2/pi) S(theta0)/theta0^2 with S(t) = sum over odd m of sin^2(m t)/m^3 = int_0^t (t - u) ln cot u du
/// (docs/theory/thermal_network.md). For small strips (1/pi)(ln(1/theta0) + 3/2). theta0 in (0, pi/2].
double strip_constriction_resistance(double theta0);

/// Thermal conductance of the loaded contacts between the elements and one raceway (W/K): Holm/Yovanovich
/// constriction of two half-spaces at each contact spot, G = 2 k sqrt(a b) (point) or, per roller contact band of
/// half-width a and length l, the strip constriction of the roller (above) on both sides, G = l / (2 R'),
/// R' = strip_constriction_resistance(2a/D) / k, summed over the contacts (k: the harmonic mean of ring and
/// element). With `film`, the EHL film conductance (P0 eq. 21) of each contact's area is in series with its
/// conduction.
double contact_conductance(const BearingGeometry& g, const QuasiStaticResult& state, bool inner, bool film = false);

} // namespace rbsim
