#pragma once
// P1's seven-node bearing + oil tank network (P1 eq. 21-29 and 33-34, MODELS.md P1 item 5), with the lubricant
// penetration rate delta(n, m) of P1 eq. 30-32 (docs/theory/thermal_network.md).
#include <string>

#include "rbsim/thermal/network.hpp"

namespace rbsim {

/// Thermal resistances of P1 Table 1 (K/W).
struct P1Resistances {
  double Rh0 = 0.3677, Rz0 = 1.055, Reh = 0.0834, Rzi = 0.1203, Re = 0.008, Ri = 0.012, Rb = 0.174, Rbr = 0.386,
         Rer = 0.294, Rir = 0.21, Rr0 = 0.114;
};

/// Heat capacities rho c V of the nodes (J/K).
struct P1Capacities {
  double spindle = 0.0, inner_ring = 0.0, balls = 0.0, outer_ring = 0.0, housing = 0.0, tank = 0.0;
};

struct P1NetworkInputs {
  P1Resistances R;
  P1Capacities C;
  double ambient_K = 299.15;
  double penetration_rate = 1.0; ///< delta: 1 = the "traditional" network
  double inner_heat_W = 0.0;     ///< H_i
  double outer_heat_W = 0.0;     ///< H_e
  double elements_heat_W = 0.0;  ///< heat generated in the balls and the cage (heat_placement.hpp)
};

/// Node indices of the network built by `p1_network` (T0 ambient, Tz spindle, Ti, Tb, Te, Th housing, Tr0 tank).
struct P1Nodes {
  static constexpr int ambient = 0, spindle = 1, inner_ring = 2, balls = 3, outer_ring = 4, housing = 5, tank = 6;
};

ThermalNetwork p1_network(const P1NetworkInputs& in);

/// Sets the P1 heat sources (H_i/2 inner ring, (H_i + H_e)/2 balls, H_e/2 outer ring) on a built network.
void set_p1_heat(ThermalNetwork& net, double inner_heat_W, double outer_heat_W, double elements_heat_W);

/// P1 eq. 32 with the minus signs restored (MODELS.md P1 item 6): n in r/min, m in L/min, clamped to (0, 1];
/// fitted for 8000-18000 r/min and 5-15 L/min.
double p1_penetration_rate(double n_rpm, double flow_L_per_min);

/// Oil outlet temperature Tr1 from P1 eq. 23/33: rho c V_dot (Tr1 - Tr0) = heat taken up by the oil.
double p1_oil_outlet_K(const ThermalNetwork& net, const std::vector<double>& T_K, double capacity_rate_W_per_K);
/// Heat absorbed by the oil from the bearing nodes (W).
double p1_oil_heat_W(const ThermalNetwork& net, const std::vector<double>& T_K);

} // namespace rbsim
