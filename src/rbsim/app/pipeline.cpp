#include "rbsim/app/pipeline.hpp"

#include <algorithm>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/losses/losses.hpp"

#include <cmath>

namespace rbsim {

const std::vector<std::string>& known_analyses() {
  static const std::vector<std::string> names = {"quasi_static", "losses", "thermal", "slip", "dynamics", "fem"};
  return names;
}

Results run_case(const Case& input) {
  Results r;
  const auto wants = [&](const char* name) {
    return std::find(input.analyses.begin(), input.analyses.end(), name) != input.analyses.end();
  };
  // Steady slip first: with a shaft model it also fixes the radial load the other stages see.
  if (wants("slip") && input.slip.series_file.empty()) r.slip = run_slip(input);
  Case shaft_loaded;
  if (input.slip.from_shaft && r.slip) {
    shaft_loaded = input;
    shaft_loaded.operating.radial_load_N = r.slip->load.magnitude_N;
    shaft_loaded.operating.radial_load_angle_rad = r.slip->load.azimuth_rad;
  }
  const Case& c = input.slip.from_shaft && r.slip ? shaft_loaded : input;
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
  if (wants("dynamics")) {
    if (is_ball(c.bearing.type))
      r.ball_dynamics = run_ball_dynamics(c);
    else
      r.dynamics = run_dynamics(c);
  }
  if (wants("thermal")) {
    const std::string heat = heat_model_name(c);
    if (heat == "dynamics") {
      // The first heat is the dynamics' window average (this run's, when it is also an analysis).
      const LossReport first = r.dynamics        ? r.dynamics->average.heat
                               : r.ball_dynamics ? r.ball_dynamics->average.heat
                                                 : heat_source(c).losses;
      r.thermal = run_thermal(c, first);
    } else {
      const auto it =
          std::find_if(r.losses.begin(), r.losses.end(), [&](const LossReport& l) { return l.model == heat; });
      r.thermal = run_thermal(c, it != r.losses.end() ? *it : r.losses.front());
    }
  }
  if (wants("fem")) r.fem = run_fem(c, heat_source(c));
  return r;
}

MechanicsAndLosses heat_source(const Case& c) {
  if (heat_model_name(c) != "dynamics") return mechanics_and_losses(c);
  // The averaged dynamics as the mechanics provider: the network's geometry still takes the quasi-static state.
  MechanicsAndLosses out{solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options), {}};
  out.losses = is_ball(c.bearing.type) ? run_ball_dynamics(c).average.heat : run_dynamics(c).average.heat;
  return out;
}

void raceway_heat(const LossReport& losses, double* Hi, double* He) {
  double inner = 0.0, outer = 0.0;
  for (double w : losses.element_inner_W) inner += w;
  for (double w : losses.element_outer_W) outer += w;
  const double located = inner + outer;
  *Hi = located > 0.0 ? inner * losses.total_W / located : 0.5 * losses.total_W;
  *He = located > 0.0 ? outer * losses.total_W / located : 0.5 * losses.total_W;
}

namespace {
double relative_rpm(const Case& c) {
  return std::abs(c.operating.inner_speed_rad_s - c.operating.outer_speed_rad_s) * 60.0 /
         (2.0 * 3.14159265358979323846);
}
} // namespace

ThermalNetwork build_p1_network(const Case& c, const LossReport& losses, double* penetration_rate,
                                P1Resistances* resistances, std::vector<std::string>* warnings) {
  const ThermalOptions& t = c.thermal;
  P1NetworkInputs in;
  in.R = t.resistances;
  if (t.resistances_from_geometry) {
    const P1Conditions at{c.operating.inner_speed_rad_s,
                          c.operating.outer_speed_rad_s,
                          t.initial_K,
                          t.ambient_K,
                          t.oil_flow_m3_per_s,
                          t.tank_volume_m3};
    in.R = p1_resistances_from_geometry(c.bearing, c.lubricant, t.rig, at, warnings);
    for (const auto& [field, value] : t.resistance_overrides) in.R.*field = value;
  }
  if (resistances != nullptr) *resistances = in.R;
  in.C = t.capacities;
  in.C.tank = c.lubricant.density_kg_per_m3(t.initial_K) * c.lubricant.specific_heat_J_per_kgK * t.tank_volume_m3;
  in.ambient_K = t.ambient_K;
  in.penetration_rate =
      t.penetration_from_fit ? p1_penetration_rate(relative_rpm(c), t.oil_flow_m3_per_s * 60000.0) : t.penetration_rate;
  raceway_heat(losses, &in.inner_heat_W, &in.outer_heat_W);
  if (penetration_rate != nullptr) *penetration_rate = in.penetration_rate;
  return p1_network(in);
}

BearingNetworkInputs bearing_network_inputs(const Case& c) {
  BearingNetworkInputs in = c.thermal.bearing_network;
  in.ring_width_m = std::max(c.bearing.element_length_m, c.bearing.element_diameter_m);
  in.inner_speed_rad_s = c.operating.inner_speed_rad_s;
  in.outer_speed_rad_s = c.operating.outer_speed_rad_s;
  if (in.oil_convection != OilConvection::none) {
    // The oil node stays at the case's oil temperature; the contacts see the mean bearing temperature.
    if (!(in.oil_K > 0.0)) in.oil_K = c.operating.lubricant_temperature_K;
    in.oil_conductivity = c.lubricant.thermal_conductivity_W_per_mK;
    in.oil_kinematic_viscosity = c.lubricant.kinematic_viscosity_m2_per_s(in.oil_K);
    in.oil_prandtl = c.lubricant.prandtl_number(in.oil_K);
  }
  return in;
}

namespace {
/// Generic bearing + housing network, steady; coupled as P2 iterates: losses at the current mean bearing temperature
/// (rings and elements averaged, P2 sec. 3) and thermal clearance, until no node changes by the tolerance.
ThermalRunResult run_bearing_network(const Case& c, const LossReport& first_losses) {
  const ThermalOptions& t = c.thermal;
  ThermalRunResult out;
  out.transient = false;
  using N = BearingNodes;
  MechanicsAndLosses ml{solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options), first_losses};
  std::vector<double> x, r_prev;
  double omega = 1.0;
  std::vector<std::string> warnings;
  ThermalNetwork net;
  for (int it = 1; it <= t.coupling_max_iterations; ++it) {
    BearingNetworkInputs in = bearing_network_inputs(c);
    raceway_heat(ml.losses, &in.inner_heat_W, &in.outer_heat_W);
    net = bearing_network(c.bearing, ml.state, in, &warnings);
    const SteadyResult s = solve_steady(net);
    out.energy_imbalance_relative = s.energy_imbalance_relative;
    double change = 0.0;
    std::vector<double> r(s.T_K.size(), 0.0);
    if (!x.empty())
      for (std::size_t i = 0; i < x.size(); ++i) {
        r[i] = s.T_K[i] - x[i];
        change = std::max(change, std::abs(r[i]));
      }
    out.coupling.push_back({static_cast<double>(it), ml.losses.total_W, x.empty() ? 0.0 : change,
                            c.bearing.radial_clearance_m, c.operating.lubricant_temperature_K - 273.15});
    const bool converged = !x.empty() && change < t.coupling_tolerance_K;
    if (x.empty() || !t.aitken || r_prev.empty()) {
      x = s.T_K;
    } else {
      double num = 0.0, den = 0.0;
      for (std::size_t i = 0; i < r.size(); ++i) {
        num += r_prev[i] * (r[i] - r_prev[i]);
        den += (r[i] - r_prev[i]) * (r[i] - r_prev[i]);
      }
      if (den > 0.0) omega = std::clamp(-omega * num / den, 0.05, 1.5);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += omega * r[i];
    }
    if (!x.empty() && change > 0.0) r_prev = r;
    if (!t.coupling || converged) {
      x = s.T_K;
      break;
    }
    if (it == t.coupling_max_iterations)
      throw SolverError("thermo-mechanical coupling did not converge in " + std::to_string(it) +
                        " iterations (last temperature change " + std::to_string(change) + " K)");
    const double T_mean = (x[N::inner_ring] + x[N::elements] + x[N::outer_ring]) / 3.0;
    const Case hot = case_at_temperatures(c, x[N::inner_ring], x[N::elements], x[N::outer_ring], T_mean, t.initial_K);
    ml = heat_source(hot);
    out.coupling.back().clearance_m = hot.bearing.radial_clearance_m;
  }
  for (const ThermalNode& node : net.nodes()) out.names.push_back(node.name);
  out.times_s.push_back(0.0);
  std::vector<double> row;
  for (double T : x) row.push_back(T - 273.15);
  out.T_degC.push_back(row);
  out.oil_heat_W.push_back(0.0);
  out.inner_heat_W = 2.0 * net.nodes()[N::inner_ring].source_W;
  out.outer_heat_W = 2.0 * net.nodes()[N::outer_ring].source_W;
  std::sort(warnings.begin(), warnings.end());
  warnings.erase(std::unique(warnings.begin(), warnings.end()), warnings.end());
  out.warnings = std::move(warnings);
  return out;
}
} // namespace

ThermalRunResult run_thermal(const Case& c, const LossReport& losses) {
  const ThermalOptions& t = c.thermal;
  if (t.network == "bearing") return run_bearing_network(c, losses);
  ThermalRunResult out;
  P1Resistances used;
  ThermalNetwork net = build_p1_network(c, losses, &out.penetration_rate, &used, &out.warnings);
  out.p1_resistances = used;
  out.transient = t.transient;
  for (const ThermalNode& node : net.nodes()) out.names.push_back(node.name);
  out.names.push_back("oil_outlet");
  const double capacity_rate =
      c.lubricant.density_kg_per_m3(t.initial_K) * c.lubricant.specific_heat_J_per_kgK * t.oil_flow_m3_per_s;
  using N = P1Nodes;
  // Coupling: mechanics and losses at the current ring, ball and oil-inlet temperatures.
  const auto recouple = [&](double time, const std::vector<double>& T, ThermalNetwork& network, double change) {
    const Case hot = case_at_temperatures(c, T[N::inner_ring], T[N::balls], T[N::outer_ring], T[N::tank], t.initial_K);
    const MechanicsAndLosses ml = heat_source(hot);
    double Hi = 0.0, He = 0.0;
    raceway_heat(ml.losses, &Hi, &He);
    set_p1_heat(network, Hi, He);
    out.coupling.push_back({time, ml.losses.total_W, change, hot.bearing.radial_clearance_m, T[N::tank] - 273.15});
  };
  const auto record = [&](double time, const std::vector<double>& T) {
    out.times_s.push_back(time);
    std::vector<double> row;
    for (double T_K : T) row.push_back(T_K - 273.15);
    row.push_back(p1_oil_outlet_K(net, T, capacity_rate) - 273.15);
    out.T_degC.push_back(std::move(row));
    out.oil_heat_W.push_back(p1_oil_heat_W(net, T));
    out.inner_heat_W = 2.0 * net.nodes()[N::inner_ring].source_W;
    out.outer_heat_W = 2.0 * net.nodes()[N::outer_ring].source_W;
  };
  if (!t.transient) {
    SteadyResult s = solve_steady(net);
    if (t.coupling) {
      // Fixed point with Irons-Tuck (Aitken) relaxation on the node temperatures.
      std::vector<double> x = s.T_K, r_prev;
      double omega = 1.0;
      for (int it = 1; it <= t.coupling_max_iterations; ++it) {
        recouple(it, x, net, 0.0);
        s = solve_steady(net);
        std::vector<double> r(x.size());
        double change = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) {
          r[i] = s.T_K[i] - x[i];
          change = std::max(change, std::abs(r[i]));
        }
        out.coupling.back().max_change_K = change;
        if (change < t.coupling_tolerance_K) {
          x = s.T_K;
          break;
        }
        if (it == t.coupling_max_iterations)
          throw SolverError("thermo-mechanical coupling did not converge in " + std::to_string(it) +
                            " iterations (last temperature change " + std::to_string(change) + " K)");
        if (!r_prev.empty()) {
          double num = 0.0, den = 0.0;
          for (std::size_t i = 0; i < r.size(); ++i) {
            const double dr = r[i] - r_prev[i];
            num += r_prev[i] * dr;
            den += dr * dr;
          }
          if (den > 0.0 && t.aitken) omega = std::clamp(-omega * num / den, 0.05, 1.5);
        }
        for (std::size_t i = 0; i < x.size(); ++i) x[i] += omega * r[i];
        r_prev = std::move(r);
      }
      s.T_K = x;
      s.energy_imbalance_relative = solve_steady(net).energy_imbalance_relative;
    }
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
  if (t.coupling)
    o.update = [&](double time, const std::vector<double>& T, ThermalNetwork& network) {
      recouple(time, T, network, 0.0);
    };
  std::vector<double> T0(net.size(), t.initial_K);
  T0[N::ambient] = t.ambient_K;
  // The integrator works on its own copy of the network; `net` mirrors its heat for the oil-outlet report.
  TransientOptions recorded = o;
  std::vector<double> inner_heat, outer_heat;
  if (o.update)
    recorded.update = [&](double time, const std::vector<double>& T, ThermalNetwork& network) {
      o.update(time, T, network);
      inner_heat.push_back(network.nodes()[N::inner_ring].source_W);
      outer_heat.push_back(network.nodes()[N::outer_ring].source_W);
    };
  const TransientResult tr = solve_transient(net, T0, times, recorded);
  out.steps = tr.steps;
  for (std::size_t k = 0; k < tr.times_s.size(); ++k) {
    if (k < inner_heat.size()) {
      net.nodes()[N::inner_ring].source_W = inner_heat[k];
      net.nodes()[N::outer_ring].source_W = outer_heat[k];
      net.nodes()[N::balls].source_W = inner_heat[k] + outer_heat[k];
    }
    record(tr.times_s[k], tr.T_K[k]);
  }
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
