#include "rbsim/thermal/bearing_network.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>

#include <algorithm>
#include <cmath>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/thermal/correlations.hpp"

namespace rbsim {

double strip_constriction_resistance(double theta0) {
  if (!(theta0 > 0.0 && theta0 <= 0.5 * constants::pi + 1e-12))
    throw ModelError("strip constriction: half-angle " + std::to_string(theta0) + " rad outside (0, pi/2]");
  // S(t) = int_0^t (t - u) ln cot u du. Small strips (every contact short of a tenth of the roller's radius): the
  // series of ln cot u = -ln u - u^2/3 - 7 u^4/90 - 62 u^6/2835 - ..., integrated term by term, error below
  // 1e-12 relative at t = 0.1. Wider ones: tanh-sinh quadrature, which takes the logarithmic end in its stride.
  double S;
  const double t = theta0;
  if (t <= 0.1) {
    const double t2 = t * t;
    S = t2 * (0.75 - 0.5 * std::log(t)) - t2 * t2 / 36.0 - 7.0 * t2 * t2 * t2 / 2700.0 -
        62.0 * t2 * t2 * t2 * t2 / (2835.0 * 56.0);
  } else {
    boost::math::quadrature::tanh_sinh<double> integrator;
    S = integrator.integrate([t](double u) { return u > 0.0 ? (t - u) * std::log(1.0 / std::tan(u)) : 0.0; }, 0.0, t);
  }
  return 2.0 / constants::pi * S / (t * t);
}

double contact_conductance(const BearingGeometry& g, const QuasiStaticResult& state, bool inner, bool film) {
  const double k = 2.0 / (1.0 / g.ring_material.thermal_conductivity_W_per_mK +
                          1.0 / g.element_material.thermal_conductivity_W_per_mK);
  double G = 0.0;
  for (const ElementReport& e : state.elements) {
    const auto add = [&](const ContactReport& c) {
      if (!c.loaded) return;
      const double a = c.half_width_m, b = c.half_length_m;
      // Rollers: until 2026-12-18 k (2a l)/(D/2), a slab of the strip's width down to the axis, which ignores the
      // heat's spreading and was 100-200 x too small for light loads (a lightly loaded NUP 226 ran its rollers to
      // 2600 degC). Both sides as the roller's own strip constriction: "two equal cylinders", as Holm's two
      // half-spaces for balls.
      const double conduction = is_ball(g.type)
                                    ? 2.0 * k * std::sqrt(a * b)
                                    : 2.0 * b * k /
                                          (2.0 * strip_constriction_resistance(
                                                     std::min(a / (0.5 * g.element_diameter_m), 0.5 * constants::pi)));
      if (!film || !(c.film_conductance_W_per_m2K > 0.0)) {
        G += conduction;
        return;
      }
      const double area = is_ball(g.type) ? constants::pi * a * b : 2.0 * a * 2.0 * b;
      const double film_G = c.film_conductance_W_per_m2K * area;
      G += conduction * film_G / (conduction + film_G);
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

double cylinder_air_coefficient(double Ts, double Tamb, double diameter, double speed_rad_s) {
  const double Tf = 0.5 * (Ts + Tamb);
  const AirProperties air = air_properties(Tf);
  const double Re = std::abs(speed_rad_s) * diameter * diameter / (2.0 * air.kinematic_viscosity);
  const double Gr = grashof(air.expansion, Ts - Tamb, diameter, air.kinematic_viscosity);
  const double Nu = Re > 1e2 ? rotating_cylinder(Re).value : rotating_cylinder_mixed(Re, Gr, air.prandtl).value;
  return Nu * air.conductivity / diameter;
}

namespace {

/// Free convection of a horizontal cylinder (the rotating-cylinder correlation of P2 Table 1 at Re = 0) or forced
/// convection while it rotates, for a temperature-dependent conductance to ambient air.
double cylinder_air_conductance(double Ts, double Tamb, double diameter, double area, double speed_rad_s) {
  return cylinder_air_coefficient(Ts, Tamb, diameter, speed_rad_s) * area;
}

void note(std::vector<std::string>* warnings, const CorrelationResult& c) {
  if (!c.warning.empty() && warnings != nullptr) warnings->push_back(c.warning);
}

} // namespace

std::array<double, 3> oil_coefficients(const BearingGeometry& g, const BearingNetworkInputs& in,
                                       std::vector<std::string>* warnings) {
  if (in.oil_convection == OilConvection::none) return {0.0, 0.0, 0.0};
  if (in.oil_convection != OilConvection::flat_plate) {
    // P1 eq. 15-17: k_a at the relative speed in r/min, '+' when the inner ring rotates.
    const double n_rpm = std::abs(in.inner_speed_rad_s - in.outer_speed_rad_s) * 30.0 / constants::pi;
    const bool inner_rotates = std::abs(in.inner_speed_rad_s) >= std::abs(in.outer_speed_rad_s);
    const CorrelationResult h = bearing_oil_convection(std::max(n_rpm, 1.0), in.oil_kinematic_viscosity,
                                                       g.element_diameter_m, g.contact_angle_rad, g.pitch_diameter_m,
                                                       in.oil_conductivity, in.oil_prandtl, inner_rotates);
    note(warnings, h);
    return {h.value, h.value, h.value};
  }
  // P0 eq. 20: V_x = (pi/60) n_r D_x with the element set's revolution speed n_r and D_x the raceway diameter
  // (inner, outer) or the pitch diameter (elements).
  const double Dw = g.element_diameter_m, dm = g.pitch_diameter_m;
  const double gamma = Dw / dm;
  const double cage = 0.5 * (in.inner_speed_rad_s * (1.0 - gamma) + in.outer_speed_rad_s * (1.0 + gamma));
  const double Dx[3] = {g.inner_raceway_diameter_m(), dm, g.outer_raceway_diameter_m()};
  std::array<double, 3> h{};
  for (int s = 0; s < 3; ++s) {
    const double V = std::max(std::abs(cage) * 0.5 * Dx[s], 1e-6);
    const CorrelationResult c =
        flat_plate_laminar(V, Dx[s], in.oil_conductivity, in.oil_kinematic_viscosity, in.oil_prandtl);
    note(warnings, c);
    h[s] = c.value;
  }
  return h;
}

namespace {

/// Oil convection of the wetted surfaces (inner raceway, elements, outer raceway), W/K for all bearings.
void add_oil_convection(ThermalNetwork& net, int oil, const BearingGeometry& g, const BearingNetworkInputs& in,
                        std::vector<std::string>* warnings) {
  using N = BearingNodes;
  const double pi = constants::pi, n = in.bearings * std::max(1, g.rows()), B = in.ring_width_m;
  const double Dw = g.element_diameter_m;
  const double di = g.inner_raceway_diameter_m(), d_o = g.outer_raceway_diameter_m();
  const double element_area =
      g.element_count * (is_ball(g.type) ? pi * Dw * Dw : pi * Dw * std::max(g.element_length_m, Dw));
  const double areas[3] = {pi * di * B, element_area, pi * d_o * B};
  const int nodes[3] = {N::inner_ring, N::elements, N::outer_ring};
  const char* labels[3] = {"oil convection, inner raceway", "oil convection, elements",
                           "oil convection, outer raceway"};
  const std::array<double, 3> h = oil_coefficients(g, in, warnings);
  for (int s = 0; s < 3; ++s) net.add_conductance(nodes[s], oil, h[s] * areas[s] * n, labels[s]);
}

} // namespace

ThermalNetwork bearing_network(const BearingGeometry& g, const QuasiStaticResult& state, const BearingNetworkInputs& in,
                               std::vector<std::string>* warnings) {
  const bool housing = in.housing_outer_diameter_m > 0.0;
  if (housing && !(in.housing_outer_diameter_m > g.outer_ring_diameter_m && in.housing_width_m > 0.0))
    throw InputError("thermal.housing", "needs outer_diameter above the bearing's outer_diameter and a positive width");
  if (!(g.outer_ring_diameter_m > 0.0))
    throw InputError("bearing.outer_diameter", "the bearing network needs the outer ring's outer_diameter");
  // A full-complement needle bearing runs on the shaft: no inner ring unless a bore is given.
  const bool shaft_raceway = g.inner_ring_bore_m <= 0.0;
  if (shaft_raceway && g.type != BearingType::needle_full_complement)
    throw InputError("bearing.bore_diameter", "the bearing network needs bore_diameter");
  if (in.oil_convection != OilConvection::none &&
      !(in.oil_K > 0.0 && in.oil_conductivity > 0.0 && in.oil_kinematic_viscosity > 0.0 && in.oil_prandtl > 0.0))
    throw InputError("thermal.oil", "oil convection needs the oil temperature and the lubricant's conductivity, "
                                    "viscosity and Prandtl number");
  ThermalNetwork net;
  net.add_node({"ambient", 0.0, in.ambient_K, 0.0});
  net.add_node({"shaft", 0.0, std::nullopt, 0.0});
  net.add_node({shaft_raceway ? "shaft_raceway" : "inner_ring", 0.0, std::nullopt, 0.0});
  net.add_node({"elements", 0.0, std::nullopt, 0.0});
  net.add_node({"outer_ring", 0.0, std::nullopt, 0.0});
  net.add_node({housing ? "housing" : "outer_ring_surface", 0.0, std::nullopt, 0.0});
  using N = BearingNodes;
  const double pi = constants::pi, n = in.bearings, B = in.ring_width_m;
  const double k_ring = g.ring_material.thermal_conductivity_W_per_mK;
  // Ring walls (P1 eq. 14), raceway to fit, for all bearings in parallel. A shaft raceway: surface to the mean
  // temperature of a solid cylinder heated over its surface, R = 1/(8 pi k B).
  if (shaft_raceway)
    net.add_resistance(N::inner_ring, N::shaft, 1.0 / (8.0 * pi * k_ring * B) / n, "shaft, raceway to core");
  else
    net.add_resistance(N::inner_ring, N::shaft,
                       ring_conduction_resistance(g.inner_raceway_diameter_m(), g.inner_ring_bore_m, k_ring, B) / n,
                       "inner ring wall");
  net.add_resistance(N::outer_ring, N::housing,
                     ring_conduction_resistance(g.outer_ring_diameter_m, g.outer_raceway_diameter_m(), k_ring, B) / n,
                     housing ? "outer ring wall" : "outer ring wall, raceway to outside");
  // Contacts (the solved state is per bearing).
  const double per_row = n / std::max(1, g.rows());
  net.add_conductance(N::elements, N::inner_ring,
                      std::max(contact_conductance(g, state, true, in.contact_film), 1e-6) * per_row, "inner contacts");
  net.add_conductance(N::elements, N::outer_ring,
                      std::max(contact_conductance(g, state, false, in.contact_film), 1e-6) * per_row,
                      "outer contacts");
  const double Ta = in.ambient_K;
  if (housing) {
    // Conduction through the housing wall to its outer surface, then free convection (vertical plate over the
    // outside diameter as height) and radiation, both at the surface temperature.
    const double Dh = in.housing_outer_diameter_m, W = in.housing_width_m;
    const double R_wall = ring_conduction_resistance(Dh, g.outer_ring_diameter_m, in.housing_conductivity, W);
    const double area = pi * Dh * W + 2.0 * 0.25 * pi * (Dh * Dh - g.outer_ring_diameter_m * g.outer_ring_diameter_m);
    const int surface = net.add_node({"housing_surface", 0.0, std::nullopt, 0.0});
    net.add_resistance(N::housing, surface, R_wall, "housing wall");
    net.add_temperature_dependent(
        surface, N::ambient,
        [=](double Ts, double Tamb) {
          const AirProperties air = air_properties(0.5 * (Ts + Tamb));
          const double Ra = std::max(grashof(air.expansion, Ts - Tamb, Dh, air.kinematic_viscosity) * air.prandtl, 1.0);
          return vertical_plate(Ra, air.prandtl).value * air.conductivity / Dh * area;
        },
        "housing free convection");
    net.add_temperature_dependent(
        surface, N::ambient,
        [=](double Ts, double Tamb) { return radiation_coefficient(in.housing_emissivity, Ts, Tamb) * area; },
        "housing radiation");
  } else {
    // Bare outer ring: its cylindrical outside surface (and both faces) to air, rotating with the outer ring.
    const double D = g.outer_ring_diameter_m, d_o = g.outer_raceway_diameter_m();
    const double area = n * (pi * D * B + 2.0 * 0.25 * pi * (D * D - d_o * d_o));
    const double omega = in.outer_speed_rad_s;
    const AirProperties air = air_properties(Ta);
    if (std::abs(omega) > 0.0)
      note(warnings, rotating_cylinder(std::abs(omega) * D * D / (2.0 * air.kinematic_viscosity)));
    net.add_temperature_dependent(
        N::housing, N::ambient,
        [=](double Ts, double Tamb) { return cylinder_air_conductance(Ts, Tamb, D, area, omega); },
        "outer ring convection to air");
    net.add_temperature_dependent(
        N::housing, N::ambient,
        [=](double Ts, double Tamb) { return radiation_coefficient(in.outer_surface_emissivity, Ts, Tamb) * area; },
        "outer ring radiation");
  }
  // Exposed shaft: Nu = 0.33 Re^0.5 while it rotates, free convection when it does not (P2 Table 1).
  if (in.shaft_diameter_m > 0.0 && in.shaft_exposed_length_m > 0.0) {
    const double Ds = in.shaft_diameter_m, area = pi * Ds * in.shaft_exposed_length_m, omega = in.inner_speed_rad_s;
    const AirProperties air = air_properties(Ta);
    if (std::abs(omega) > 0.0)
      note(warnings, rotating_cylinder(std::abs(omega) * Ds * Ds / (2.0 * air.kinematic_viscosity)));
    net.add_temperature_dependent(
        N::shaft, N::ambient,
        [=](double Ts, double Tamb) { return cylinder_air_conductance(Ts, Tamb, Ds, area, omega); },
        "shaft convection");
  }
  if (in.shaft_to_ambient_resistance_K_per_W > 0.0)
    net.add_resistance(N::shaft, N::ambient, in.shaft_to_ambient_resistance_K_per_W, "shaft to drive");
  if (in.oil_convection != OilConvection::none) {
    const int oil = net.add_node({"oil", 0.0, in.oil_K, 0.0});
    add_oil_convection(net, oil, g, in, warnings);
  }
  net.nodes()[N::inner_ring].source_W = 0.5 * in.inner_heat_W;
  net.nodes()[N::elements].source_W = 0.5 * (in.inner_heat_W + in.outer_heat_W) + in.elements_heat_W;
  net.nodes()[N::outer_ring].source_W = 0.5 * in.outer_heat_W;
  return net;
}

} // namespace rbsim
