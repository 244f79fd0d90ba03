#include "rbsim/thermal/bearing_network.hpp"

#include <algorithm>
#include <cmath>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/thermal/correlations.hpp"

namespace rbsim {

double contact_conductance(const BearingGeometry& g, const QuasiStaticResult& state, bool inner) {
  const double k = 2.0 / (1.0 / g.ring_material.thermal_conductivity_W_per_mK +
                          1.0 / g.element_material.thermal_conductivity_W_per_mK);
  double G = 0.0;
  for (const ElementReport& e : state.elements) {
    const auto add = [&](const ContactReport& c) {
      if (!c.loaded) return;
      if (is_ball(g.type))
        G += 2.0 * k * std::sqrt(c.half_width_m * c.half_length_m);
      else
        G += k * 2.0 * c.half_width_m * 2.0 * c.half_length_m / (0.5 * g.element_diameter_m);
    };
    if (inner) {
      add(e.inner);
      add(e.inner_second);
    } else {
      add(e.outer);
    }
  }
  return G;
}

ThermalNetwork bearing_network(const BearingGeometry& g, const QuasiStaticResult& state, const BearingNetworkInputs& in,
                               std::vector<std::string>* warnings) {
  if (!(in.housing_outer_diameter_m > g.outer_ring_diameter_m && in.housing_width_m > 0.0))
    throw InputError("thermal.housing", "needs outer_diameter above the bearing's outer_diameter and a positive width");
  if (!(g.inner_ring_bore_m > 0.0 && g.outer_ring_diameter_m > 0.0))
    throw InputError("bearing.bore_diameter", "the bearing network needs bore_diameter and outer_diameter");
  ThermalNetwork net;
  net.add_node({"ambient", 0.0, in.ambient_K, 0.0});
  net.add_node({"shaft", 0.0, std::nullopt, 0.0});
  net.add_node({"inner_ring", 0.0, std::nullopt, 0.0});
  net.add_node({"elements", 0.0, std::nullopt, 0.0});
  net.add_node({"outer_ring", 0.0, std::nullopt, 0.0});
  net.add_node({"housing", 0.0, std::nullopt, 0.0});
  using N = BearingNodes;
  const double n = in.bearings, B = in.ring_width_m;
  const double k_ring = g.ring_material.thermal_conductivity_W_per_mK;
  // Ring walls (P1 eq. 14), raceway to fit, for all bearings in parallel.
  net.add_resistance(N::inner_ring, N::shaft,
                     ring_conduction_resistance(g.inner_raceway_diameter_m(), g.inner_ring_bore_m, k_ring, B) / n,
                     "inner ring wall");
  net.add_resistance(N::outer_ring, N::housing,
                     ring_conduction_resistance(g.outer_ring_diameter_m, g.outer_raceway_diameter_m(), k_ring, B) / n,
                     "outer ring wall");
  // Contacts (the solved state is per bearing).
  const double Gi = std::max(contact_conductance(g, state, true), 1e-6) * n / std::max(1, g.rows());
  const double Go = std::max(contact_conductance(g, state, false), 1e-6) * n / std::max(1, g.rows());
  net.add_conductance(N::elements, N::inner_ring, Gi, "inner contacts");
  net.add_conductance(N::elements, N::outer_ring, Go, "outer contacts");
  // Housing: conduction through its wall to its outer surface, then free convection (vertical plate over the
  // outside diameter as height) and radiation, both at the surface temperature (temperature-dependent conductances).
  const double Dh = in.housing_outer_diameter_m, W = in.housing_width_m;
  const double R_wall = ring_conduction_resistance(Dh, g.outer_ring_diameter_m, in.housing_conductivity, W);
  const double area = constants::pi * Dh * W +
                      2.0 * 0.25 * constants::pi * (Dh * Dh - g.outer_ring_diameter_m * g.outer_ring_diameter_m);
  const int surface = net.add_node({"housing_surface", 0.0, std::nullopt, 0.0});
  net.add_resistance(N::housing, surface, R_wall, "housing wall");
  const double Ta = in.ambient_K;
  net.add_temperature_dependent(
      surface, N::ambient,
      [=](double Ts, double Tamb) {
        const double Tf = 0.5 * (Ts + Tamb);
        const AirProperties air = air_properties(Tf);
        const double Ra = std::max(grashof(air.expansion, Ts - Tamb, Dh, air.kinematic_viscosity) * air.prandtl, 1.0);
        const double h = vertical_plate(Ra, air.prandtl).value * air.conductivity / Dh;
        return h * area;
      },
      "housing free convection");
  net.add_temperature_dependent(
      surface, N::ambient,
      [=](double Ts, double Tamb) { return radiation_coefficient(in.housing_emissivity, Ts, Tamb) * area; },
      "housing radiation");
  // Exposed rotating shaft: Nu = 0.33 Re^0.5 (P2 Table 1), air at ambient.
  if (in.shaft_diameter_m > 0.0 && in.shaft_exposed_length_m > 0.0) {
    const AirProperties air = air_properties(Ta);
    const double Re = std::max(std::abs(in.shaft_speed_rad_s) * in.shaft_diameter_m * in.shaft_diameter_m /
                                   (2.0 * air.kinematic_viscosity),
                               1.0);
    const CorrelationResult c = rotating_cylinder(Re);
    if (!c.warning.empty() && warnings != nullptr) warnings->push_back(c.warning);
    const double h = c.value * air.conductivity / in.shaft_diameter_m;
    net.add_conductance(N::shaft, N::ambient, h * constants::pi * in.shaft_diameter_m * in.shaft_exposed_length_m,
                        "shaft convection");
  }
  if (in.shaft_to_ambient_resistance_K_per_W > 0.0)
    net.add_resistance(N::shaft, N::ambient, in.shaft_to_ambient_resistance_K_per_W, "shaft to drive");
  net.nodes()[N::inner_ring].source_W = 0.5 * in.inner_heat_W;
  net.nodes()[N::elements].source_W = 0.5 * (in.inner_heat_W + in.outer_heat_W);
  net.nodes()[N::outer_ring].source_W = 0.5 * in.outer_heat_W;
  return net;
}

} // namespace rbsim
