#pragma once
// Adaptive multilinear tabulation of an expensive vector function at many points (docs/theory/slip.md, "Series by
// table"): the points' bounding box is split into cells where the points are; a cell is accepted when the function at
// its 3^d half-step nodes agrees with the multilinear interpolation of its 2^d corners within a tolerance per output,
// and its points are then interpolated from those finer nodes (each of its 2^d half cells on its own corners). A
// failing cell is halved along the axes its failing nodes lie half way on (anisotropic: a smooth direction is not
// refined with a steep one). A cell still failing at the deepest level, or next to a node where the function has no
// value at that level, is left to the caller: its points are marked untabulated.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace rbsim {

inline constexpr std::size_t adaptive_table_max_dims = 6; ///< 3^6 = 729 nodes per cell test

struct AdaptiveTableOptions {
  std::vector<double> tolerance; ///< absolute, one per output
  int min_level = 2;             ///< cells are split this many times before any test (5 nodes per axis at least)
  int max_level = 10;            ///< per axis: a cell 2^-max_level of the range wide that still fails is left
  unsigned threads = 1;          ///< 0: all cores
  /// Most distinct nodes to evaluate (0: no limit): a level that would pass it is not evaluated, and the cells
  /// still open are left to the caller (a table that would cost more than solving the points themselves).
  std::size_t max_evaluations = 0;
};

struct AdaptiveTableStats {
  std::size_t active_dims = 0;        ///< dimensions along which the points vary (the others are one value)
  std::size_t evaluations = 0;        ///< distinct nodes evaluated
  std::size_t failed_evaluations = 0; ///< nodes where the function had no value
  std::size_t accepted_cells = 0, unresolved_cells = 0;
  std::size_t tabulated_points = 0; ///< points whose values came from the table
  int deepest_level = 0;            ///< the finest level reached along any axis
  bool budget_reached = false;      ///< max_evaluations stopped the refinement
};

/// One evaluator per worker thread: writes the outputs for input x; false where the function has no value.
using TableEvaluator = std::function<bool(const double* x, double* y)>;
using TableEvaluatorFactory = std::function<TableEvaluator()>;

/// Receives the interpolated outputs of a tabulated point (called once per such point, from any worker thread).
using TableValueSink = std::function<void(std::size_t point, const double* y)>;

/// `points` is n x dims row-major; each tabulated point's outputs go to `sink`, the others are the caller's to solve.
/// At most adaptive_table_max_dims dimensions may vary; n must fit 32 bits; a non-finite coordinate tabulates nothing.
AdaptiveTableStats tabulate_adaptively(std::size_t dims, std::size_t outputs, std::span<const double> points,
                                       const TableEvaluatorFactory& make_evaluator, const AdaptiveTableOptions& options,
                                       const TableValueSink& sink);

} // namespace rbsim
