#include "rbsim/app/pipeline.hpp"

#include <algorithm>

#include "rbsim/losses/losses.hpp"

#include <cmath>

namespace rbsim {

const std::vector<std::string>& known_analyses() {
  static const std::vector<std::string> names = {"quasi_static", "losses", "thermal"};
  return names;
}

Results run_case(const Case& c) {
  Results r;
  const auto wants = [&](const char* name) {
    return std::find(c.analyses.begin(), c.analyses.end(), name) != c.analyses.end();
  };
  // Losses are evaluated on the quasi-static state and feed the thermal network: each analysis runs what it needs.
  if (wants("quasi_static") || wants("losses") || wants("thermal"))
    r.quasi_static = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  if (wants("losses") || wants("thermal")) {
    const LossContext ctx{c.bearing, c.lubricant, c.operating, *r.quasi_static, c.losses};
    const std::vector<std::string> models =
        c.losses.models.empty() ? std::vector<std::string>{applicable_loss_models(c.bearing, c.losses).front()}
                                : c.losses.models;
    for (const std::string& m : models) r.losses.push_back(evaluate_losses(m, ctx));
  }
  if (wants("thermal")) r.thermal = run_thermal(c, r.losses.front());
  return r;
}

ThermalNetwork build_p1_network(const Case& c, const LossReport& losses, double* penetration_rate) {
  const ThermalOptions& t = c.thermal;
  P1NetworkInputs in;
  in.R = t.resistances;
  in.C = t.capacities;
  const double T0 = t.initial_K;
  in.C.tank = c.lubricant.density_kg_per_m3(T0) * c.lubricant.specific_heat_J_per_kgK * t.tank_volume_m3;
  in.ambient_K = t.ambient_K;
  const double n_rpm =
      std::abs(c.operating.inner_speed_rad_s - c.operating.outer_speed_rad_s) * 60.0 / (2.0 * 3.14159265358979323846);
  in.penetration_rate =
      t.penetration_from_fit ? p1_penetration_rate(n_rpm, t.oil_flow_m3_per_s * 60000.0) : t.penetration_rate;
  // P1 splits the bearing's total heat into H_i and H_e; heat not located at a contact (cage, drag) is shared in
  // proportion to the contact heats.
  double Hi = 0.0, He = 0.0;
  for (double w : losses.element_inner_W) Hi += w;
  for (double w : losses.element_outer_W) He += w;
  const double located = Hi + He;
  const double scale = located > 0.0 ? losses.total_W / located : 0.0;
  in.inner_heat_W = located > 0.0 ? Hi * scale : 0.5 * losses.total_W;
  in.outer_heat_W = located > 0.0 ? He * scale : 0.5 * losses.total_W;
  if (penetration_rate != nullptr) *penetration_rate = in.penetration_rate;
  return p1_network(in);
}

ThermalRunResult run_thermal(const Case& c, const LossReport& losses) {
  const ThermalOptions& t = c.thermal;
  ThermalRunResult out;
  ThermalNetwork net = build_p1_network(c, losses, &out.penetration_rate);
  out.inner_heat_W = 2.0 * net.nodes()[P1Nodes::inner_ring].source_W;
  out.outer_heat_W = 2.0 * net.nodes()[P1Nodes::outer_ring].source_W;
  out.transient = t.transient;
  for (const ThermalNode& node : net.nodes()) out.names.push_back(node.name);
  out.names.push_back("oil_outlet");
  const double capacity_rate =
      c.lubricant.density_kg_per_m3(t.initial_K) * c.lubricant.specific_heat_J_per_kgK * t.oil_flow_m3_per_s;
  const auto record = [&](double time, const std::vector<double>& T) {
    out.times_s.push_back(time);
    std::vector<double> row;
    for (double T_K : T) row.push_back(T_K - 273.15);
    row.push_back(p1_oil_outlet_K(net, T, capacity_rate) - 273.15);
    out.T_degC.push_back(std::move(row));
    out.oil_heat_W.push_back(p1_oil_heat_W(net, T));
  };
  if (!t.transient) {
    const SteadyResult s = solve_steady(net);
    out.energy_imbalance_relative = s.energy_imbalance_relative;
    record(0.0, s.T_K);
    return out;
  }
  std::vector<double> times;
  for (double time = 0.0; time < t.duration_s + 1e-9; time += t.output_interval_s) times.push_back(time);
  if (times.back() < t.duration_s - 1e-9) times.push_back(t.duration_s);
  TransientOptions o;
  o.method = t.method;
  o.rk4_step_s = t.rk4_step_s;
  std::vector<double> T0(net.size(), t.initial_K);
  T0[P1Nodes::ambient] = t.ambient_K;
  const TransientResult tr = solve_transient(net, T0, times, o);
  out.steps = tr.steps;
  for (std::size_t k = 0; k < tr.times_s.size(); ++k) record(tr.times_s[k], tr.T_K[k]);
  return out;
}

std::vector<LossReport> compare_losses(const Case& c) {
  const QuasiStaticResult qs = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  const LossContext ctx{c.bearing, c.lubricant, c.operating, qs, c.losses};
  std::vector<LossReport> out;
  for (const std::string& m : applicable_loss_models(c.bearing, c.losses)) out.push_back(evaluate_losses(m, ctx));
  return out;
}

} // namespace rbsim
