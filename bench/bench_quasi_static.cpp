// Benchmarks of the quasi-static solvers (docs/performance.md). Run through bench/run_benchmarks.sh, which also
// times the same equations solved with SciPy on the same cases.
#include <benchmark/benchmark.h>

#include <string>

#include "rbsim/app/pipeline.hpp"
#include "rbsim/contact/hertz_point.hpp"
#include "rbsim/io/case_loader.hpp"

namespace {

rbsim::Case load(const std::string& relative) {
  return rbsim::load_case_file(std::string(RBSIM_SOURCE_DIR) + "/" + relative);
}

void BM_AngularContact20BallsAtSpeed(benchmark::State& state) {
  const rbsim::Case c = load("bench/cases/acbb_20_balls_at_speed.toml");
  for (auto _ : state) {
    auto r = rbsim::solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    benchmark::DoNotOptimize(r.max_inner_load_N);
  }
}
BENCHMARK(BM_AngularContact20BallsAtSpeed)->Unit(benchmark::kMicrosecond);

void BM_Needle26Sliced20(benchmark::State& state) {
  rbsim::Case c = load("examples/p0_needle_bearing.toml");
  c.operating.radial_load_N = 3000.0;
  for (auto _ : state) {
    auto r = rbsim::solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    benchmark::DoNotOptimize(r.max_inner_load_N);
  }
}
BENCHMARK(BM_Needle26Sliced20)->Unit(benchmark::kMicrosecond);

void BM_SpindlePairRigidPreload(benchmark::State& state) {
  const rbsim::Case c = load("examples/p2_spindle_pair.toml");
  for (auto _ : state) {
    auto r = rbsim::solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    benchmark::DoNotOptimize(r.max_outer_load_N);
  }
}
BENCHMARK(BM_SpindlePairRigidPreload)->Unit(benchmark::kMicrosecond);

void BM_HertzPointExact(benchmark::State& state) {
  double ratio = 10.0;
  for (auto _ : state) {
    auto h = rbsim::hertz_point(1000.0, 0.005, 0.005 * ratio, 2.3e11, rbsim::HertzMethod::exact);
    benchmark::DoNotOptimize(h.max_pressure_Pa);
    ratio = ratio < 30.0 ? ratio + 0.01 : 10.0;
  }
}
BENCHMARK(BM_HertzPointExact)->Unit(benchmark::kNanosecond);

} // namespace

BENCHMARK_MAIN();
