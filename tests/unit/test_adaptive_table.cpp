// The adaptive multilinear table (core/adaptive_table.hpp): accuracy on a smooth function, the points it must leave
// to the caller (a step, a region without values), dimensions that do not vary, and thread independence.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "rbsim/core/adaptive_table.hpp"

namespace rbsim {
namespace {

std::vector<double> random_points(std::size_t n, std::size_t dims, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  std::vector<double> p(n * dims);
  for (double& x : p) x = u(rng);
  return p;
}

/// The table into dense arrays: values (n x outputs) and whether each point was tabulated.
AdaptiveTableStats tabulate(std::size_t dims, std::size_t outputs, const std::vector<double>& p,
                            const TableEvaluatorFactory& f, const AdaptiveTableOptions& o, std::vector<double>& v,
                            std::vector<char>& tab) {
  const std::size_t n = p.size() / dims;
  v.assign(n * outputs, 0.0);
  tab.assign(n, 0);
  return tabulate_adaptively(dims, outputs, p, f, o, [&](std::size_t i, const double* y) {
    EXPECT_FALSE(tab[i]) << "point " << i << " tabulated twice";
    tab[i] = 1;
    for (std::size_t k = 0; k < outputs; ++k) v[i * outputs + k] = y[k];
  });
}

double smooth(const double* x) { return std::sin(1.3 * x[0]) * std::exp(0.4 * x[1]) + 0.2 * x[0] * x[1]; }

TableEvaluatorFactory counting(std::atomic<std::size_t>& calls, double (*f)(const double*)) {
  return [&calls, f]() -> TableEvaluator {
    return [&calls, f](const double* x, double* y) {
      ++calls;
      y[0] = f(x);
      return true;
    };
  };
}

TEST(AdaptiveTable, SmoothFunctionWithinTheToleranceEverywhere) {
  const std::size_t n = 20000;
  const std::vector<double> p = random_points(n, 2, 1);
  std::atomic<std::size_t> calls{0};
  AdaptiveTableOptions o;
  o.tolerance = {1e-2};
  o.max_level = 12;
  std::vector<double> v;
  std::vector<char> tab;
  const AdaptiveTableStats s = tabulate(2, 1, p, counting(calls, smooth), o, v, tab);
  EXPECT_EQ(s.active_dims, 2u);
  EXPECT_EQ(s.tabulated_points, n);
  EXPECT_EQ(s.unresolved_cells, 0u);
  EXPECT_EQ(s.evaluations, calls.load());
  EXPECT_LT(s.evaluations, n / 4); // the point of it: fewer solves than points
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_TRUE(tab[i]);
    worst = std::max(worst, std::abs(v[i] - smooth(&p[2 * i])));
  }
  // The accepted cells interpolate on nodes half as far apart as the test's: the error is about a quarter of it.
  EXPECT_LT(worst, 0.5e-2);
  EXPECT_GT(worst, 1e-5); // it is an interpolation, not the function
}

double step(const double* x) { return x[0] + (x[0] + 0.5 * x[1] > 0.3 ? 1.0 : 0.0); }

TEST(AdaptiveTable, StepLeavesOnlyItsNeighbourhoodToTheCaller) {
  const std::size_t n = 20000;
  const std::vector<double> p = random_points(n, 2, 2);
  std::atomic<std::size_t> calls{0};
  AdaptiveTableOptions o;
  o.tolerance = {1e-6};
  o.max_level = 8;
  std::vector<double> v;
  std::vector<char> tab;
  const AdaptiveTableStats s = tabulate(2, 1, p, counting(calls, step), o, v, tab);
  EXPECT_GT(s.unresolved_cells, 0u);
  std::size_t left = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double distance = std::abs(p[2 * i] + 0.5 * p[2 * i + 1] - 0.3) / std::sqrt(1.25);
    if (!tab[i]) {
      ++left;
      EXPECT_LT(distance, 3.0 * 3.0 / 256.0) << "a point far from the step was left untabulated";
    } else {
      EXPECT_NEAR(v[i], step(&p[2 * i]), 1e-9); // linear on both sides: exact where accepted
    }
  }
  EXPECT_GT(left, 0u);
  EXPECT_LT(left, n / 10);
}

TEST(AdaptiveTable, NodesWithoutValueLeaveTheirCellsToTheCaller) {
  const std::size_t n = 5000;
  const std::vector<double> p = random_points(n, 2, 3);
  AdaptiveTableOptions o;
  o.tolerance = {1e-3};
  const TableEvaluatorFactory f = []() -> TableEvaluator {
    return [](const double* x, double* y) {
      if (x[0] < 0.0) return false;                            // no value on the left half
      if (x[1] > 1.5) throw std::runtime_error("no solution"); // nor above: a throwing solver counts the same
      y[0] = x[0] * x[1];
      return true;
    };
  };
  std::vector<double> v;
  std::vector<char> tab;
  const AdaptiveTableStats s = tabulate(2, 1, p, f, o, v, tab);
  EXPECT_GT(s.failed_evaluations, 0u);
  for (std::size_t i = 0; i < n; ++i) {
    if (p[2 * i] < 0.0 || p[2 * i + 1] > 1.5) { EXPECT_FALSE(tab[i]); }
    if (tab[i]) { EXPECT_NEAR(v[i], p[2 * i] * p[2 * i + 1], 1e-12); }
  }
}

TEST(AdaptiveTable, ConstantDimensionsAreNotTabulated) {
  std::vector<double> p = random_points(3000, 3, 4);
  for (std::size_t i = 0; i < 3000; ++i) p[3 * i + 1] = 7.25; // the middle input never changes
  AdaptiveTableOptions o;
  o.tolerance = {1e-5};
  std::atomic<bool> off_plane{false};
  const TableEvaluatorFactory f = [&]() -> TableEvaluator {
    return [&](const double* x, double* y) {
      if (x[1] != 7.25) off_plane = true;
      y[0] = std::cos(x[0]) + x[1] * x[2];
      return true;
    };
  };
  std::vector<double> v;
  std::vector<char> tab;
  const AdaptiveTableStats s = tabulate(3, 1, p, f, o, v, tab);
  EXPECT_EQ(s.active_dims, 2u);
  EXPECT_FALSE(off_plane.load());
  EXPECT_EQ(s.tabulated_points, 3000u);

  std::vector<double> same(10 * 3, 0.5); // every point the same: one evaluation
  std::atomic<std::size_t> calls{0};
  const AdaptiveTableStats one = tabulate(3, 1, same, counting(calls, smooth), o, v, tab);
  EXPECT_EQ(one.active_dims, 0u);
  EXPECT_EQ(one.evaluations, 1u);
  EXPECT_EQ(one.tabulated_points, 10u);
  EXPECT_DOUBLE_EQ(v[9], smooth(same.data()));
}

TEST(AdaptiveTable, ThreadsGiveTheSameTable) {
  const std::vector<double> p = random_points(10000, 3, 5);
  const auto f3 = [](const double* x) { return std::sin(x[0]) * std::cos(x[1]) + std::tanh(x[2]); };
  AdaptiveTableOptions o;
  o.tolerance = {1e-3};
  std::atomic<std::size_t> c1{0}, c2{0};
  std::vector<double> v1, v2;
  std::vector<char> t1, t2;
  o.threads = 1;
  const AdaptiveTableStats s1 = tabulate(3, 1, p, counting(c1, +f3), o, v1, t1);
  o.threads = 2;
  const AdaptiveTableStats s2 = tabulate(3, 1, p, counting(c2, +f3), o, v2, t2);
  EXPECT_EQ(s1.evaluations, s2.evaluations);
  EXPECT_EQ(v1, v2);
  EXPECT_EQ(t1, t2);
}

TEST(AdaptiveTable, NodeBudgetLeavesTheOpenCellsToTheCaller) {
  const std::size_t n = 20000;
  const std::vector<double> p = random_points(n, 2, 9);
  std::atomic<std::size_t> calls{0};
  AdaptiveTableOptions o;
  o.tolerance = {1e-5};
  o.max_evaluations = 2000;
  std::vector<double> v;
  std::vector<char> tab;
  const AdaptiveTableStats s = tabulate(2, 1, p, counting(calls, smooth), o, v, tab);
  EXPECT_TRUE(s.budget_reached);
  EXPECT_LE(calls.load(), 2000u);
  EXPECT_LT(s.tabulated_points, n);
  for (std::size_t i = 0; i < n; ++i)
    if (tab[i]) { EXPECT_NEAR(v[i], smooth(&p[2 * i]), 1e-5); }
}

TEST(AdaptiveTable, RefusesWhatItCannotTabulate) {
  std::atomic<std::size_t> calls{0};
  AdaptiveTableOptions o;
  o.tolerance = {1e-3};
  std::vector<double> v;
  std::vector<char> tab;
  std::vector<double> p = random_points(100, 7, 6); // seven varying inputs: more than the table takes
  EXPECT_EQ(tabulate(7, 1, p, counting(calls, smooth), o, v, tab).tabulated_points, 0u);
  EXPECT_EQ(calls.load(), 0u);
  p = random_points(100, 2, 7);
  p[5] = std::nan("");
  EXPECT_EQ(tabulate(2, 1, p, counting(calls, smooth), o, v, tab).tabulated_points, 0u);
  ASSERT_EQ(tab.size(), 100u);
  EXPECT_EQ(std::count(tab.begin(), tab.end(), 1), 0);
}

} // namespace
} // namespace rbsim
