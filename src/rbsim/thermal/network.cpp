#include "rbsim/thermal/network.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>

#include <Eigen/Dense>
#include <Eigen/SparseLU>

#include "rbsim/core/errors.hpp"

namespace rbsim {

int ThermalNetwork::add_node(ThermalNode node) {
  nodes_.push_back(std::move(node));
  return size() - 1;
}

void ThermalNetwork::add_conductance(int a, int b, double G, std::string label) {
  conductances_.push_back(ThermalConductance{a, b, G, std::move(label), {}});
}

void ThermalNetwork::add_resistance(int a, int b, double R, std::string label) {
  if (!(R > 0.0) || !std::isfinite(R)) {
    std::ostringstream os;
    os << "thermal resistance '" << label << "' between " << nodes_.at(a).name << " and " << nodes_.at(b).name << " is "
       << R << " K/W; it must be positive and finite";
    throw ModelError(os.str());
  }
  add_conductance(a, b, 1.0 / R, std::move(label));
}

void ThermalNetwork::add_temperature_dependent(int a, int b, std::function<double(double, double)> G,
                                               std::string label) {
  conductances_.push_back(ThermalConductance{a, b, 0.0, std::move(label), std::move(G)});
}

void ThermalNetwork::add_advective_link(int from, int to, double C, std::string label) {
  links_.push_back(AdvectiveLink{from, to, C, std::move(label)});
}

int ThermalNetwork::index(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (nodes_[i].name == name) return i;
  throw ModelError("thermal network has no node '" + name + "'");
}

void ThermalNetwork::validate() const {
  const int n = size();
  bool any_fixed = false;
  for (const ThermalNode& node : nodes_) {
    if (!(node.capacity_J_per_K >= 0.0) || !std::isfinite(node.capacity_J_per_K))
      throw ModelError("thermal node '" + node.name + "' has a negative or non-finite heat capacity");
    if (!std::isfinite(node.source_W)) throw ModelError("thermal node '" + node.name + "' has a non-finite source");
    any_fixed = any_fixed || node.fixed_T_K.has_value();
  }
  if (!any_fixed) throw ModelError("thermal network has no fixed-temperature node: its temperature level is undefined");
  std::vector<std::vector<int>> adjacent(n);
  for (const ThermalConductance& c : conductances_) {
    if (c.a < 0 || c.b < 0 || c.a >= n || c.b >= n)
      throw ModelError("thermal conductance '" + c.label + "' names no node");
    if (!c.depends_on_temperature && !(c.conductance_W_per_K >= 0.0 && std::isfinite(c.conductance_W_per_K)))
      throw ModelError("thermal conductance '" + c.label + "' between " + nodes_[c.a].name + " and " +
                       nodes_[c.b].name + " is negative or not finite");
    if (c.depends_on_temperature || c.conductance_W_per_K > 0.0) {
      adjacent[c.a].push_back(c.b);
      adjacent[c.b].push_back(c.a);
    }
  }
  std::vector<double> inflow(n, 0.0), outflow(n, 0.0);
  for (const AdvectiveLink& l : links_) {
    if (l.from < 0 || l.to < 0 || l.from >= n || l.to >= n)
      throw ModelError("advective link '" + l.label + "' names no node");
    if (!(l.capacity_rate_W_per_K > 0.0) || !std::isfinite(l.capacity_rate_W_per_K))
      throw ModelError("advective link '" + l.label + "' from " + nodes_[l.from].name + " to " + nodes_[l.to].name +
                       " has no flow (capacity rate " + std::to_string(l.capacity_rate_W_per_K) +
                       " W/K): a stream needs a positive mass flow");
    adjacent[l.from].push_back(l.to);
    adjacent[l.to].push_back(l.from);
    outflow[l.from] += l.capacity_rate_W_per_K;
    inflow[l.to] += l.capacity_rate_W_per_K;
  }
  for (int i = 0; i < n; ++i) {
    if (nodes_[i].fixed_T_K) continue;
    if (std::abs(inflow[i] - outflow[i]) > 1e-12 * std::max(inflow[i], outflow[i]))
      throw ModelError("thermal node '" + nodes_[i].name +
                       "': stream inflow and outflow differ (mass is not conserved)");
  }
  // Every node needs a path to a fixed temperature.
  std::vector<bool> reached(n, false);
  std::queue<int> q;
  for (int i = 0; i < n; ++i)
    if (nodes_[i].fixed_T_K) {
      reached[i] = true;
      q.push(i);
    }
  while (!q.empty()) {
    const int i = q.front();
    q.pop();
    for (int j : adjacent[i])
      if (!reached[j]) {
        reached[j] = true;
        q.push(j);
      }
  }
  for (int i = 0; i < n; ++i)
    if (!reached[i])
      throw ModelError("thermal node '" + nodes_[i].name +
                       "' has no path to a fixed temperature: it is disconnected and its temperature undefined");
}

void ThermalNetwork::heat_balance(const std::vector<double>& T, std::vector<double>& net) const {
  net.assign(nodes_.size(), 0.0);
  for (std::size_t i = 0; i < nodes_.size(); ++i) net[i] = nodes_[i].source_W;
  for (const ThermalConductance& c : conductances_) {
    const double G = c.depends_on_temperature ? c.depends_on_temperature(T[c.a], T[c.b]) : c.conductance_W_per_K;
    const double q = G * (T[c.b] - T[c.a]);
    net[c.a] += q;
    net[c.b] -= q;
  }
  for (const AdvectiveLink& l : links_) net[l.to] += l.capacity_rate_W_per_K * (T[l.from] - T[l.to]);
}

namespace {

/// Linear system for the non-fixed nodes at conductances frozen at T_eval: A T_u = b.
struct LinearSystem {
  std::vector<int> unknown_of_node; ///< -1 for fixed nodes
  std::vector<int> node_of_unknown;
};

LinearSystem partition(const ThermalNetwork& net) {
  LinearSystem s;
  s.unknown_of_node.assign(net.size(), -1);
  for (int i = 0; i < net.size(); ++i)
    if (!net.nodes()[i].fixed_T_K) {
      s.unknown_of_node[i] = static_cast<int>(s.node_of_unknown.size());
      s.node_of_unknown.push_back(i);
    }
  return s;
}

double frozen_conductance(const ThermalConductance& c, const std::vector<double>& T) {
  return c.depends_on_temperature ? c.depends_on_temperature(T[c.a], T[c.b]) : c.conductance_W_per_K;
}

/// Energy check: sources against heat into fixed nodes and stream enthalpy leaving the network.
double energy_imbalance(const ThermalNetwork& net, const std::vector<double>& T) {
  double sources = 0.0, scale = 0.0, removed = 0.0;
  for (const ThermalNode& node : net.nodes())
    if (!node.fixed_T_K) {
      sources += node.source_W;
      scale += std::abs(node.source_W);
    }
  for_each_flow_to_fixed(net, T, [&](const std::string&, int, double W) { removed += W; });
  return scale > 0.0 ? std::abs(sources - removed) / scale : std::abs(sources - removed);
}

} // namespace

NetworkHeatFlows heat_flows(const ThermalNetwork& net, const std::vector<double>& T) {
  NetworkHeatFlows f;
  for (const ThermalNode& node : net.nodes())
    if (!node.fixed_T_K && node.source_W != 0.0) {
      f.sources_W += node.source_W;
      f.source_by_node_W[node.name] += node.source_W;
    }
  for_each_flow_to_fixed(net, T, [&](const std::string& label, int node, double W) {
    f.to_fixed_by_link_W[label] += W;
    f.to_fixed_by_node_W[net.nodes()[node].name] += W;
    f.to_fixed_W += W;
  });
  return f;
}

namespace {

/// The heat balance of the free nodes (W, into each) at temperatures T.
void free_balances(const ThermalNetwork& net, const LinearSystem& s, const std::vector<double>& T,
                   std::vector<double>& all, Eigen::VectorXd& R) {
  net.heat_balance(T, all);
  for (int u = 0; u < R.size(); ++u) R[u] = all[s.node_of_unknown[u]];
}

/// d(balance)/dT of the free nodes: conductances, their temperature dependence and the streams. A link whose
/// heat flow q = G(T_a, T_b)(T_b - T_a) into a depends on temperature contributes dq/dT_a, dq/dT_b (central
/// differences of G); where one has the sign no heat flow can have (more heat into a node when it gets hotter),
/// the secant G instead.
Eigen::SparseMatrix<double> balance_jacobian(const ThermalNetwork& net, const LinearSystem& s,
                                             const std::vector<double>& T,
                                             std::vector<Eigen::Triplet<double>>& entries) {
  entries.clear();
  const auto add = [&](int node, int wrt, double d) {
    const int ui = s.unknown_of_node[node], uj = s.unknown_of_node[wrt];
    if (ui >= 0 && uj >= 0) entries.emplace_back(ui, uj, d);
  };
  for (const ThermalConductance& c : net.conductances()) {
    double dqa = -c.conductance_W_per_K, dqb = c.conductance_W_per_K; // of the flow into a
    if (c.depends_on_temperature) {
      const double Ta = T[c.a], Tb = T[c.b], G = c.depends_on_temperature(Ta, Tb);
      const double ha = 1e-6 * std::max(1.0, std::abs(Ta)), hb = 1e-6 * std::max(1.0, std::abs(Tb));
      const double dGa = (c.depends_on_temperature(Ta + ha, Tb) - c.depends_on_temperature(Ta - ha, Tb)) / (2.0 * ha);
      const double dGb = (c.depends_on_temperature(Ta, Tb + hb) - c.depends_on_temperature(Ta, Tb - hb)) / (2.0 * hb);
      dqa = dGa * (Tb - Ta) - G;
      dqb = dGb * (Tb - Ta) + G;
      if (!(dqa <= 0.0 && dqb >= 0.0 && std::isfinite(dqa) && std::isfinite(dqb))) {
        dqa = -G;
        dqb = G;
      }
    }
    add(c.a, c.a, dqa);
    add(c.a, c.b, dqb);
    add(c.b, c.a, -dqa);
    add(c.b, c.b, -dqb);
  }
  for (const AdvectiveLink& l : net.advective_links()) {
    add(l.to, l.from, l.capacity_rate_W_per_K);
    add(l.to, l.to, -l.capacity_rate_W_per_K);
  }
  const int n = static_cast<int>(s.node_of_unknown.size());
  Eigen::SparseMatrix<double> J(n, n);
  J.setFromTriplets(entries.begin(), entries.end());
  return J;
}

double largest(const Eigen::VectorXd& v) { return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff(); }

/// The scale of the balances' round-off at T (W): the sources, and each conductance's and stream's G T at both
/// temperatures it joins. A temperature of a few hundred kelvins is known to an ulp of ~6e-14 K, so a balance cannot
/// close better than G times that, however small the flows themselves are: a 6000 at 555 r/min making 7 mW stalled
/// with changes of 3e-14 K and imbalances of 1e-13 W when this scale was the flows (|G dT|) alone.
double roundoff_scale(const ThermalNetwork& net, const std::vector<double>& T) {
  double scale = 0.0;
  for (const ThermalNode& node : net.nodes()) scale += std::abs(node.source_W);
  for (const ThermalConductance& c : net.conductances())
    scale += std::abs(frozen_conductance(c, T)) * (std::abs(T[c.a]) + std::abs(T[c.b]));
  for (const AdvectiveLink& l : net.advective_links())
    scale += std::abs(l.capacity_rate_W_per_K) * (std::abs(T[l.from]) + std::abs(T[l.to]));
  return scale;
}

} // namespace

SteadyResult solve_steady(const ThermalNetwork& net, const SteadyOptions& options) {
  net.validate();
  const LinearSystem s = partition(net);
  const int n = static_cast<int>(s.node_of_unknown.size());
  SteadyResult r;
  r.T_K.assign(net.size(), 0.0);
  double T_ref = 0.0;
  int fixed = 0;
  for (int i = 0; i < net.size(); ++i)
    if (net.nodes()[i].fixed_T_K) {
      r.T_K[i] = *net.nodes()[i].fixed_T_K;
      T_ref += r.T_K[i];
      ++fixed;
    }
  T_ref /= fixed;
  for (int i = 0; i < net.size(); ++i)
    if (!net.nodes()[i].fixed_T_K) r.T_K[i] = T_ref;
  bool nonlinear = false;
  for (const ThermalConductance& c : net.conductances())
    nonlinear = nonlinear || static_cast<bool>(c.depends_on_temperature);
  // Newton on the free nodes' heat balances with a backtracking line search on the largest imbalance (for a
  // linear network one exact step). It replaced Picard iterations on the conductances frozen at the last
  // temperatures, which diverge where radiation carries most of the heat (T_{n+1} ~ Q / (eps sigma A T_n^3) has
  // the slope -3: the P2 rig from 15 000 r/min with its first, cold-oil heat, changes of 600-3000 K after 200
  // iterations) and crept below 1e-4 K per iteration elsewhere (12 500-25 000 r/min with warmer starts).
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> all, trial_T;
  Eigen::VectorXd R(n), R_trial(n), step(n);
  free_balances(net, s, r.T_K, all, R);
  double last_step = 0.0;
  for (int it = 0; it < options.max_iterations; ++it) {
    const Eigen::SparseMatrix<double> J = balance_jacobian(net, s, r.T_K, entries);
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(J);
    if (lu.info() != Eigen::Success) throw SolverError("steady thermal network: the conductance matrix is singular");
    step = lu.solve(-R);
    if (!nonlinear) { // one exact step
      for (int u = 0; u < n; ++u) r.T_K[s.node_of_unknown[u]] += step[u];
      r.iterations = 1;
      break;
    }
    // Temperatures stay above a tenth of their value (the air and radiation laws need positive kelvins).
    double lambda = 1.0;
    for (int u = 0; u < n; ++u) {
      const double T = r.T_K[s.node_of_unknown[u]];
      if (step[u] < -0.9 * T) lambda = std::min(lambda, -0.9 * T / step[u]);
    }
    const double r0 = largest(R), lambda0 = lambda;
    bool decreased = false;
    trial_T = r.T_K;
    for (int halving = 0; halving < 40 && !decreased; ++halving, lambda *= 0.5) {
      for (int u = 0; u < n; ++u) trial_T[s.node_of_unknown[u]] = r.T_K[s.node_of_unknown[u]] + lambda * step[u];
      free_balances(net, s, trial_T, all, R_trial);
      decreased = largest(R_trial) < r0;
      if (decreased) break;
    }
    if (!decreased) {
      // No point along Newton's direction lowers the largest imbalance: at the round-off floor (converged), or
      // else the full step, as Picard would take it (the iteration limit then says whether that got anywhere).
      if (r0 <= 1e-12 * roundoff_scale(net, r.T_K)) {
        r.iterations = it + 1;
        break;
      }
      lambda = lambda0;
      for (int u = 0; u < n; ++u) trial_T[s.node_of_unknown[u]] = r.T_K[s.node_of_unknown[u]] + lambda * step[u];
      free_balances(net, s, trial_T, all, R_trial);
    }
    r.T_K = trial_T;
    R = R_trial;
    r.iterations = it + 1;
    last_step = lambda * largest(step);
    double T_max = 0.0;
    for (double T : r.T_K) T_max = std::max(T_max, std::abs(T));
    // Converged when a full-size step is below the tolerance, or at the round-off floor of temperatures of a few
    // hundred kelvins (1e-12 of the hottest).
    if (decreased && lambda == lambda0 && last_step < options.tolerance_K + 1e-12 * T_max) break;
    if (decreased && largest(R) <= 1e-13 * roundoff_scale(net, r.T_K)) break;
    if (it + 1 == options.max_iterations) {
      std::ostringstream os;
      os << "steady thermal network: temperature-dependent conductances did not converge in " << options.max_iterations
         << " Newton iterations (last change " << last_step << " K, largest heat imbalance " << largest(R) << " W)";
      throw SolverError(os.str());
    }
  }
  for (double T : r.T_K)
    if (!std::isfinite(T)) throw SolverError("steady thermal network produced a non-finite temperature");
  r.energy_imbalance_relative = energy_imbalance(net, r.T_K);
  return r;
}

} // namespace rbsim
