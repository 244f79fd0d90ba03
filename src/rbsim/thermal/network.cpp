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
  for (const ThermalConductance& c : net.conductances()) {
    const double G = frozen_conductance(c, T);
    const bool fa = net.nodes()[c.a].fixed_T_K.has_value(), fb = net.nodes()[c.b].fixed_T_K.has_value();
    if (fa && !fb) removed += G * (T[c.b] - T[c.a]);
    if (fb && !fa) removed += G * (T[c.a] - T[c.b]);
  }
  for (const AdvectiveLink& l : net.advective_links()) {
    const bool ff = net.nodes()[l.from].fixed_T_K.has_value(), ft = net.nodes()[l.to].fixed_T_K.has_value();
    if (ft && !ff) removed += l.capacity_rate_W_per_K * T[l.from];
    if (ff && !ft) removed -= l.capacity_rate_W_per_K * T[l.from];
  }
  return scale > 0.0 ? std::abs(sources - removed) / scale : std::abs(sources - removed);
}

} // namespace

NetworkHeatFlows heat_flows(const ThermalNetwork& net, const std::vector<double>& T) {
  NetworkHeatFlows f;
  const auto fixed = [&](int i) { return net.nodes()[i].fixed_T_K.has_value(); };
  for (const ThermalNode& node : net.nodes())
    if (!node.fixed_T_K && node.source_W != 0.0) {
      f.sources_W += node.source_W;
      f.source_by_node_W[node.name] += node.source_W;
    }
  const auto out = [&](const std::string& label, int node, double W) {
    f.to_fixed_by_link_W[label] += W;
    f.to_fixed_by_node_W[net.nodes()[node].name] += W;
    f.to_fixed_W += W;
  };
  for (const ThermalConductance& c : net.conductances()) {
    const double G = frozen_conductance(c, T);
    if (fixed(c.a) && !fixed(c.b)) out(c.label, c.a, G * (T[c.b] - T[c.a]));
    if (fixed(c.b) && !fixed(c.a)) out(c.label, c.b, G * (T[c.a] - T[c.b]));
  }
  // Streams: the enthalpy carried out into fixed nodes less that brought in from them (mass is conserved through the
  // free nodes, so the reference temperature cancels).
  for (const AdvectiveLink& l : net.advective_links()) {
    if (fixed(l.to) && !fixed(l.from)) out(l.label, l.to, l.capacity_rate_W_per_K * T[l.from]);
    if (fixed(l.from) && !fixed(l.to)) out(l.label, l.from, -l.capacity_rate_W_per_K * T[l.from]);
  }
  return f;
}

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
  Eigen::SparseMatrix<double> A(n, n);
  Eigen::VectorXd b(n), x(n);
  std::vector<Eigen::Triplet<double>> entries;
  for (int it = 0; it < options.max_iterations; ++it) {
    entries.clear();
    b.setZero();
    const auto add = [&](int node_i, int node_j, double G) {
      // Contribution G (T_j - T_i) to the balance of node i.
      const int ui = s.unknown_of_node[node_i];
      if (ui < 0) return;
      entries.emplace_back(ui, ui, -G);
      const int uj = s.unknown_of_node[node_j];
      if (uj >= 0)
        entries.emplace_back(ui, uj, G);
      else
        b[ui] -= G * r.T_K[node_j];
    };
    for (int u = 0; u < n; ++u) b[u] -= net.nodes()[s.node_of_unknown[u]].source_W;
    for (const ThermalConductance& c : net.conductances()) {
      const double G = frozen_conductance(c, r.T_K);
      add(c.a, c.b, G);
      add(c.b, c.a, G);
    }
    for (const AdvectiveLink& l : net.advective_links()) add(l.to, l.from, l.capacity_rate_W_per_K);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) throw SolverError("steady thermal network: the conductance matrix is singular");
    x = lu.solve(b);
    double change = 0.0;
    for (int u = 0; u < n; ++u) {
      change = std::max(change, std::abs(x[u] - r.T_K[s.node_of_unknown[u]]));
      r.T_K[s.node_of_unknown[u]] = x[u];
    }
    r.iterations = it + 1;
    bool nonlinear = false;
    for (const ThermalConductance& c : net.conductances())
      nonlinear = nonlinear || static_cast<bool>(c.depends_on_temperature);
    if (!nonlinear || change < options.tolerance_K) break;
    if (it + 1 == options.max_iterations) {
      std::ostringstream os;
      os << "steady thermal network: temperature-dependent conductances did not converge in " << options.max_iterations
         << " iterations (last change " << change << " K)";
      throw SolverError(os.str());
    }
  }
  for (double T : r.T_K)
    if (!std::isfinite(T)) throw SolverError("steady thermal network produced a non-finite temperature");
  r.energy_imbalance_relative = energy_imbalance(net, r.T_K);
  return r;
}

} // namespace rbsim
