#include "rbsim/core/adaptive_table.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

#include <unordered_map>
#include <unordered_set>

#include "rbsim/core/workers.hpp"

namespace rbsim {

namespace {

using Key = std::array<std::uint32_t, adaptive_table_max_dims>;

struct KeyHash {
  std::size_t operator()(const Key& k) const noexcept {
    std::uint64_t h = 1469598103934665603ull; // FNV-1a over the lattice coordinates
    for (std::uint32_t v : k) {
      h ^= v;
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

struct Cell {
  Key level{}; ///< per axis: the cell spans 2^-level of the range
  Key index{};
  std::uint32_t begin = 0, end = 0; ///< the cell's points: perm[begin, end)
};

/// Coarse interpolation of one half-step node from the cell's corners: (corner node, weight) pairs, and the axes
/// along which the node lies half way (those a failing node asks to split).
struct NodeStencil {
  std::size_t node = 0;
  std::uint32_t half_axes = 0;
  std::vector<std::pair<std::size_t, double>> corners;
};

class Tabulation {
public:
  Tabulation(std::size_t dims, std::size_t outputs, std::span<const double> points, const AdaptiveTableOptions& o)
      : dims_(dims), outputs_(outputs), points_(points), o_(o), n_(points.size() / dims) {
    lo_.assign(dims, 0.0);
    inv_span_.assign(dims, 0.0);
    span_.assign(dims, 0.0);
    for (std::size_t j = 0; j < dims; ++j) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t i = 0; i < n_; ++i) {
        lo = std::min(lo, points[i * dims + j]);
        hi = std::max(hi, points[i * dims + j]);
      }
      lo_[j] = lo;
      if (hi - lo > 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
        active_.push_back(j);
        span_[j] = hi - lo;
        inv_span_[j] = 1.0 / (hi - lo);
      }
    }
    a_ = active_.size();
    if (a_ > adaptive_table_max_dims) return; // the caller solves every point exactly
    nodes_per_cell_ = 1;
    for (std::size_t k = 0; k < a_; ++k) nodes_per_cell_ *= 3;
    max_level_ = static_cast<std::uint32_t>(std::clamp(o.max_level, 1, 24));
    finest_ = static_cast<int>(max_level_) + 1;
    for (std::size_t m = 0; m < nodes_per_cell_; ++m) {
      NodeStencil s;
      s.node = m;
      for (std::size_t k = 0, mm = m; k < a_; ++k, mm /= 3)
        if (mm % 3 == 1) s.half_axes |= 1u << k;
      if (s.half_axes == 0) continue; // a corner
      for (std::size_t b = 0; b < (std::size_t{1} << a_); ++b) {
        double w = 1.0;
        std::size_t c = 0, mm = m, scale = 1;
        for (std::size_t k = 0; k < a_; ++k, mm /= 3, scale *= 3) {
          const double t = 0.5 * static_cast<double>(mm % 3);
          w *= ((b >> k) & 1u) ? t : 1.0 - t;
          c += ((b >> k) & 1u) ? 2 * scale : 0;
        }
        if (w != 0.0) s.corners.emplace_back(c, w);
      }
      stencils_.push_back(std::move(s));
    }
  }

  std::size_t active_dims() const { return a_; }

  AdaptiveTableStats run(const TableEvaluatorFactory& make_evaluator, const TableValueSink& sink) {
    AdaptiveTableStats stats;
    stats.active_dims = a_;
    perm_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) perm_[i] = static_cast<std::uint32_t>(i);
    const std::uint32_t every_axis = (1u << a_) - 1u;
    std::vector<Cell> cells{Cell{Key{}, Key{}, 0, static_cast<std::uint32_t>(n_)}};
    const auto min_level = static_cast<std::uint32_t>(std::clamp(o_.min_level, 0, static_cast<int>(max_level_)));
    for (std::uint32_t l = 0; l < min_level && a_ > 0; ++l)
      cells = split(cells, std::vector<std::uint32_t>(cells.size(), every_axis));
    while (!cells.empty()) {
      if (!evaluate_nodes(cells, make_evaluator)) {
        stats.budget_reached = true;
        stats.unresolved_cells += cells.size();
        break;
      }
      std::vector<std::uint32_t> verdict(cells.size()); // 0: accepted, else the axes to split
      parallel(cells.size(), [&](std::size_t c) { verdict[c] = judge(cells[c]); });
      std::vector<Cell> to_split, accepted;
      std::vector<std::uint32_t> axes;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        for (std::size_t k = 0; k < a_; ++k)
          stats.deepest_level = std::max(stats.deepest_level, static_cast<int>(cells[c].level[k]));
        if (verdict[c] == 0) {
          accepted.push_back(cells[c]);
          continue;
        }
        std::uint32_t splittable = 0;
        for (std::size_t k = 0; k < a_; ++k)
          if (((verdict[c] >> k) & 1u) && cells[c].level[k] < max_level_) splittable |= 1u << k;
        if (splittable == 0) {
          ++stats.unresolved_cells; // too small to split where it fails: the caller's
          continue;
        }
        to_split.push_back(cells[c]);
        axes.push_back(splittable);
      }
      stats.accepted_cells += accepted.size();
      parallel(accepted.size(), [&](std::size_t c) { interpolate(accepted[c], sink); });
      for (const Cell& c : accepted) stats.tabulated_points += c.end - c.begin;
      cells = split(to_split, axes);
    }
    stats.evaluations = node_ok_.size();
    stats.failed_evaluations = static_cast<std::size_t>(std::count(node_ok_.begin(), node_ok_.end(), 0));
    return stats;
  }

private:
  double u(std::size_t point, std::size_t k) const {
    const std::size_t j = active_[k];
    return std::clamp((points_[point * dims_ + j] - lo_[j]) * inv_span_[j], 0.0, 1.0);
  }

  std::uint32_t cell_index(std::size_t point, std::size_t k, std::uint32_t level) const {
    const double cells = std::ldexp(1.0, static_cast<int>(level));
    return std::min(static_cast<std::uint32_t>(u(point, k) * cells), static_cast<std::uint32_t>(cells) - 1u);
  }

  /// The lattice key (finest level) of half-step node m of a cell.
  Key node_key(const Cell& c, std::size_t m) const {
    Key key{};
    for (std::size_t k = 0; k < a_; ++k, m /= 3)
      key[k] = (2u * c.index[k] + static_cast<std::uint32_t>(m % 3)) << (finest_ - static_cast<int>(c.level[k]) - 1);
    return key;
  }

  void parallel(std::size_t items, const std::function<void(std::size_t)>& body) const {
    std::atomic<std::size_t> next{0};
    run_workers(o_.threads, items, [&] {
      for (std::size_t i = next++; i < items; i = next++) body(i);
    });
  }

  /// Evaluates the cells' nodes not yet known; false (nothing evaluated) when that would pass max_evaluations.
  bool evaluate_nodes(const std::vector<Cell>& cells, const TableEvaluatorFactory& make_evaluator) {
    std::vector<Key> new_keys;
    std::unordered_set<Key, KeyHash> seen;
    for (const Cell& c : cells)
      for (std::size_t m = 0; m < nodes_per_cell_; ++m) {
        const Key key = node_key(c, m);
        if (!slot_.count(key) && seen.insert(key).second) new_keys.push_back(key);
      }
    if (o_.max_evaluations > 0 && node_ok_.size() + new_keys.size() > o_.max_evaluations) return false;
    std::vector<std::pair<Key, std::uint32_t>> missing;
    missing.reserve(new_keys.size());
    for (const Key& key : new_keys) {
      const auto slot = static_cast<std::uint32_t>(node_ok_.size());
      slot_.emplace(key, slot);
      node_ok_.push_back(0);
      missing.emplace_back(key, slot);
    }
    node_values_.resize(node_ok_.size() * outputs_);
    std::atomic<std::size_t> next{0};
    run_workers(o_.threads, missing.size(), [&] {
      const TableEvaluator f = make_evaluator();
      std::vector<double> x(dims_);
      for (std::size_t i = next++; i < missing.size(); i = next++) {
        const auto& [key, slot] = missing[i];
        for (std::size_t j = 0; j < dims_; ++j) x[j] = lo_[j];
        for (std::size_t k = 0; k < a_; ++k)
          x[active_[k]] = lo_[active_[k]] + std::ldexp(static_cast<double>(key[k]), -finest_) * span_[active_[k]];
        double* y = node_values_.data() + static_cast<std::size_t>(slot) * outputs_;
        bool ok = false;
        try {
          ok = f(x.data(), y);
        } catch (...) {
          ok = false; // no value here: the cells around it go to the caller's exact path
        }
        for (std::size_t o = 0; o < outputs_ && ok; ++o) ok = std::isfinite(y[o]);
        node_ok_[slot] = ok ? 1 : 0;
      }
    });
    return true;
  }

  /// The cell's half-step node slots (all evaluated).
  void gather(const Cell& c, std::vector<std::uint32_t>& slots) const {
    slots.resize(nodes_per_cell_);
    for (std::size_t m = 0; m < nodes_per_cell_; ++m) slots[m] = slot_.at(node_key(c, m));
  }

  /// 0 when the cell is accepted; else the axes to split: those along which a failing half-step node lies half way
  /// (an edge midpoint asks for its own axis only, a face or the centre for each of its), every axis next to a node
  /// without value.
  std::uint32_t judge(const Cell& c) const {
    thread_local std::vector<std::uint32_t> slots;
    gather(c, slots);
    for (std::uint32_t s : slots)
      if (!node_ok_[s]) return (1u << a_) - 1u;
    std::uint32_t axes = 0;
    for (const NodeStencil& s : stencils_) {
      const double* exact = node_values_.data() + static_cast<std::size_t>(slots[s.node]) * outputs_;
      for (std::size_t o = 0; o < outputs_; ++o) {
        double coarse = 0.0;
        for (const auto& [corner, w] : s.corners)
          coarse += w * node_values_[static_cast<std::size_t>(slots[corner]) * outputs_ + o];
        if (!(std::abs(coarse - exact[o]) <= o_.tolerance[o])) {
          axes |= s.half_axes;
          break;
        }
      }
    }
    return axes;
  }

  /// Each point from the half cell it lies in, on that half cell's own corners (the accepted cell's finer nodes).
  void interpolate(const Cell& c, const TableValueSink& sink) const {
    thread_local std::vector<std::uint32_t> slots;
    thread_local std::vector<double> y;
    gather(c, slots);
    y.resize(outputs_);
    std::array<double, adaptive_table_max_dims> cells{};
    for (std::size_t k = 0; k < a_; ++k) cells[k] = std::ldexp(1.0, static_cast<int>(c.level[k]) + 1);
    std::array<std::size_t, adaptive_table_max_dims> half{};
    std::array<double, adaptive_table_max_dims> s{};
    const std::size_t corners = std::size_t{1} << a_;
    for (std::uint32_t p = c.begin; p < c.end; ++p) {
      const std::uint32_t i = perm_[p];
      for (std::size_t k = 0; k < a_; ++k) {
        const double t = std::clamp(u(i, k) * cells[k] - 2.0 * c.index[k], 0.0, 2.0);
        half[k] = t < 1.0 ? 0 : 1;
        s[k] = t - static_cast<double>(half[k]);
      }
      std::fill(y.begin(), y.end(), 0.0);
      for (std::size_t b = 0; b < corners; ++b) {
        double w = 1.0;
        std::size_t m = 0, scale = 1;
        for (std::size_t k = 0; k < a_; ++k, scale *= 3) {
          const bool up = (b >> k) & 1u;
          w *= up ? s[k] : 1.0 - s[k];
          m += (half[k] + (up ? 1 : 0)) * scale;
        }
        const double* v = node_values_.data() + static_cast<std::size_t>(slots[m]) * outputs_;
        for (std::size_t o = 0; o < outputs_; ++o) y[o] += w * v[o];
      }
      sink(i, y.data());
    }
  }

  /// The children of `cells` (each split in two along its `axes`) that hold points; their points regrouped in place.
  std::vector<Cell> split(const std::vector<Cell>& cells, const std::vector<std::uint32_t>& axes) {
    std::vector<std::vector<Cell>> children(cells.size());
    parallel(cells.size(), [&](std::size_t ci) {
      const Cell& c = cells[ci];
      const std::uint32_t along = axes[ci];
      thread_local std::vector<std::uint32_t> buffer, child_of;
      const std::size_t count = c.end - c.begin, kinds = std::size_t{1} << a_;
      buffer.resize(count);
      child_of.resize(count);
      std::vector<std::uint32_t> start(kinds + 1, 0);
      for (std::size_t p = 0; p < count; ++p) {
        std::uint32_t b = 0;
        for (std::size_t k = 0; k < a_; ++k)
          if ((along >> k) & 1u) b |= (cell_index(perm_[c.begin + p], k, c.level[k] + 1) - 2u * c.index[k]) << k;
        child_of[p] = b;
        ++start[b + 1];
      }
      for (std::size_t b = 0; b < kinds; ++b) start[b + 1] += start[b];
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t p = 0; p < count; ++p) buffer[fill[child_of[p]]++] = perm_[c.begin + p];
      std::copy(buffer.begin(), buffer.end(), perm_.begin() + c.begin);
      for (std::size_t b = 0; b < kinds; ++b) {
        if (start[b] == start[b + 1]) continue;
        Cell child = c;
        for (std::size_t k = 0; k < a_; ++k)
          if ((along >> k) & 1u) {
            child.level[k] = c.level[k] + 1;
            child.index[k] = 2u * c.index[k] + ((b >> k) & 1u);
          }
        child.begin = c.begin + start[b];
        child.end = c.begin + start[b + 1];
        children[ci].push_back(child);
      }
    });
    std::vector<Cell> next;
    for (auto& group : children) next.insert(next.end(), group.begin(), group.end());
    return next;
  }

  std::size_t dims_, outputs_;
  std::span<const double> points_;
  AdaptiveTableOptions o_;
  std::size_t n_;
  std::vector<double> lo_, span_, inv_span_;
  std::vector<std::size_t> active_;
  std::size_t a_ = 0, nodes_per_cell_ = 1;
  std::uint32_t max_level_ = 10;
  int finest_ = 11;
  std::vector<NodeStencil> stencils_;
  std::vector<std::uint32_t> perm_;
  std::unordered_map<Key, std::uint32_t, KeyHash> slot_;
  std::vector<double> node_values_;
  std::vector<char> node_ok_;
};

} // namespace

AdaptiveTableStats tabulate_adaptively(std::size_t dims, std::size_t outputs, std::span<const double> points,
                                       const TableEvaluatorFactory& make_evaluator, const AdaptiveTableOptions& options,
                                       const TableValueSink& sink) {
  const std::size_t n = dims == 0 ? 0 : points.size() / dims;
  if (n == 0 || n > std::numeric_limits<std::uint32_t>::max() || options.tolerance.size() != outputs) return {};
  for (double x : points)
    if (!std::isfinite(x)) return {};
  Tabulation t(dims, outputs, points, options);
  if (t.active_dims() > adaptive_table_max_dims) return AdaptiveTableStats{t.active_dims()};
  return t.run(make_evaluator, sink);
}

} // namespace rbsim
