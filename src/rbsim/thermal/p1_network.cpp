#include "rbsim/thermal/p1_network.hpp"

#include <algorithm>

namespace rbsim {

ThermalNetwork p1_network(const P1NetworkInputs& in) {
  ThermalNetwork net;
  net.add_node({"ambient", 0.0, in.ambient_K, 0.0});
  net.add_node({"spindle", in.C.spindle, std::nullopt, 0.0});
  net.add_node({"inner_ring", in.C.inner_ring, std::nullopt, 0.0});
  net.add_node({"balls", in.C.balls, std::nullopt, 0.0});
  net.add_node({"outer_ring", in.C.outer_ring, std::nullopt, 0.0});
  net.add_node({"housing", in.C.housing, std::nullopt, 0.0});
  net.add_node({"oil_tank", in.C.tank, std::nullopt, 0.0});
  using N = P1Nodes;
  const P1Resistances& R = in.R;
  net.add_resistance(N::ambient, N::spindle, R.Rz0, "Rz0");
  net.add_resistance(N::inner_ring, N::spindle, R.Rzi, "Rzi");
  net.add_resistance(N::balls, N::inner_ring, R.Rb + R.Ri, "Rb+Ri");
  net.add_resistance(N::tank, N::inner_ring, R.Rir, "Rir");
  net.add_resistance(N::tank, N::balls, R.Rbr, "Rbr");
  net.add_resistance(N::outer_ring, N::balls, R.Rb + R.Re, "Rb+Re");
  net.add_resistance(N::housing, N::outer_ring, R.Reh, "Reh");
  // Eq. 34: only the share delta of the oil reaches the outer ring.
  net.add_conductance(N::tank, N::outer_ring, in.penetration_rate / R.Rer, "delta/Rer");
  net.add_resistance(N::ambient, N::housing, R.Rh0, "Rh0");
  // Eq. 24 with Tr1 eliminated: the tank receives the heat the oil took up and loses (Tr0 - T0)/Rr0.
  net.add_resistance(N::ambient, N::tank, R.Rr0, "Rr0");
  set_p1_heat(net, in.inner_heat_W, in.outer_heat_W, in.elements_heat_W);
  return net;
}

void set_p1_heat(ThermalNetwork& net, double Hi, double He, double elements_W) {
  net.nodes()[P1Nodes::inner_ring].source_W = 0.5 * Hi;
  net.nodes()[P1Nodes::balls].source_W = 0.5 * (Hi + He) + elements_W;
  net.nodes()[P1Nodes::outer_ring].source_W = 0.5 * He;
}

double p1_penetration_rate(double n, double m) {
  const double delta = 0.6193 - 3.83e-5 * n + 0.0712 * m + 8.825e-10 * n * n - 0.004 * m * m + 1.2e-6 * n * m;
  return std::clamp(delta, 1e-3, 1.0);
}

double p1_oil_heat_W(const ThermalNetwork& net, const std::vector<double>& T) {
  double q = 0.0;
  for (const ThermalConductance& c : net.conductances()) {
    const bool tank_a = c.a == P1Nodes::tank, tank_b = c.b == P1Nodes::tank;
    if (tank_a == tank_b || c.a == P1Nodes::ambient || c.b == P1Nodes::ambient) continue;
    const int other = tank_a ? c.b : c.a;
    q += c.conductance_W_per_K * (T[other] - T[P1Nodes::tank]);
  }
  return q;
}

double p1_oil_outlet_K(const ThermalNetwork& net, const std::vector<double>& T, double capacity_rate) {
  return T[P1Nodes::tank] + p1_oil_heat_W(net, T) / capacity_rate;
}

} // namespace rbsim
