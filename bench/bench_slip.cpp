// Benchmarks of the P3 slip model (docs/performance.md): one steady evaluation (cage speed + roller orbit) at P3's
// operating cases, and the throughput of a 1 Hz time series on one and two cores, every sample solved or by the
// adaptive table (issue 18's target: a year, 31.5 million samples, in under 2 minutes on a 2-core machine, within
// 0.1 percentage point of the exact solve on the check subset).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "rbsim/app/slip_run.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/io/case_loader.hpp"
#include "rbsim/slip/load_zone.hpp"

namespace {

rbsim::Case p3_case() {
  rbsim::Case c = rbsim::load_case_file(std::string(RBSIM_SOURCE_DIR) + "/examples/p3_nu232.toml");
  c.analyses = {"slip"};
  return c;
}

/// P3 sec. 4.1 operating cases as (speed, power) fractions of 1440 r/min and 1500 kW.
void BM_SlipSteady(benchmark::State& state) {
  const double speeds[3] = {0.60, 0.73, 1.0}, powers[3] = {0.05, 0.22, 1.0};
  const int i = static_cast<int>(state.range(0));
  const rbsim::Case c = p3_case();
  const rbsim::SlipBearingData b = [&] {
    rbsim::SlipBearingData d = rbsim::slip_bearing_data(c.bearing);
    d.roller_mass_kg = c.slip.roller_mass_kg;
    d.roller_inertia_kg_m2 = c.slip.roller_inertia_kg_m2;
    return d;
  }();
  rbsim::SlipOptions o = c.slip.options;
  o.azimuth_steps = static_cast<int>(state.range(1));
  rbsim::CrbSlipModel model(b, o);
  rbsim::SlipConditions at;
  at.inner_speed_rad_s = 1440.0 * speeds[i] * rbsim::constants::rpm_to_rad_per_s;
  at.viscosity_Pa_s = c.lubricant.dynamic_viscosity_Pa_s(324.15);
  at.pressure_viscosity_per_Pa = c.lubricant.pressure_viscosity_per_Pa(324.15);
  at.load =
      rbsim::shaft_bearing_load(c.slip.shaft, c.slip.shaft_bearing, 1.5e6 * powers[i] / at.inner_speed_rad_s, 0.0, 0.0);
  rbsim::SlipResult r;
  for (auto _ : state) {
    model.solve(at, r);
    benchmark::DoNotOptimize(r.roller_slip_max);
  }
  state.counters["cage_slip"] = r.cage_slip;
}
/// The load zone alone: P3's printed form against the balanced one (issue 14, docs/theory/slip.md), NU 232 rollers
/// at case A's and case C's loads with the example's clearance.
void BM_LoadZone(benchmark::State& state) {
  const rbsim::Case c = p3_case();
  const rbsim::SlipBearingData b = rbsim::slip_bearing_data(c.bearing);
  const double load = state.range(1) == 0 ? 7400.0 : 78400.0;
  const bool balanced = state.range(0) == 1;
  double sink = 0.0;
  for (auto _ : state) {
    const rbsim::P3LoadZone z =
        balanced ? rbsim::balanced_load_zone(load, b.rollers, b.roller_length_m, b.diametral_clearance_m)
                 : rbsim::p3_load_zone(load, b.rollers, b.roller_length_m, b.diametral_clearance_m);
    sink += z.max_load_N;
    benchmark::DoNotOptimize(sink);
  }
}
BENCHMARK(BM_LoadZone)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1});

BENCHMARK(BM_SlipSteady)
    ->ArgsProduct({{0, 1, 2}, {72, 360}})
    ->ArgNames({"case", "steps"})
    ->Unit(benchmark::kMicrosecond);

/// A synthetic year-like 1 Hz SCADA series: AR(1) wind around 8 m/s, the turbine's speed and power curves of P3
/// sec. 4.1 (60 % speed at cut-in 3.5 m/s, rated speed from 8 m/s, rated power from 14 m/s, idling below cut-in),
/// oil temperature on a daily cycle between 35 and 60 degC.
std::vector<rbsim::SlipSample> synthetic_series(std::size_t n) {
  std::mt19937_64 rng(20261213);
  std::normal_distribution<double> noise(0.0, 0.35);
  std::vector<rbsim::SlipSample> s(n);
  double wind = 8.0;
  for (std::size_t k = 0; k < n; ++k) {
    wind = std::clamp(8.0 + 0.995 * (wind - 8.0) + noise(rng), 0.0, 24.0);
    const double speed = wind < 3.5 ? 0.10 : std::min(1.0, 0.6 + 0.4 * (wind - 3.5) / 4.5);
    const double power = wind < 3.5 ? 0.0 : std::min(1.0, std::pow((wind - 3.5) / 10.5, 3.0));
    const double omega = 1440.0 * speed * rbsim::constants::rpm_to_rad_per_s;
    s[k].time_s = static_cast<double>(k);
    s[k].inner_speed_rad_s = omega;
    s[k].oil_temperature_K =
        273.15 + 47.5 + 12.5 * std::sin(2.0 * rbsim::constants::pi * static_cast<double>(k) / 86400.0);
    s[k].has_torque = true;
    s[k].torque_Nm = std::max(0.01 * 9947.0, 1.5e6 * power / omega);
  }
  return s;
}

/// A series through run_slip_series: range(0) threads, range(1) 0 exact / 1 adaptive table (with its check of
/// 1000 exact solves, whose largest differences are the counters), range(2) samples.
void BM_SlipSeries(benchmark::State& state) {
  rbsim::Case c = p3_case();
  c.slip.series_method = state.range(1) == 0 ? rbsim::SlipSeriesMethod::exact : rbsim::SlipSeriesMethod::table;
  const std::vector<rbsim::SlipSample> samples = synthetic_series(static_cast<std::size_t>(state.range(2)));
  std::size_t failed = 0;
  rbsim::SlipSeriesMethodReport report;
  for (auto _ : state) {
    const auto rows = rbsim::run_slip_series(c, samples, static_cast<unsigned>(state.range(0)), &report);
    failed = static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const auto& r) { return !r.ok; }));
    benchmark::DoNotOptimize(rows.data());
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(samples.size()) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["failed"] = static_cast<double>(failed);
  if (report.method == "table") {
    state.counters["table_nodes"] = static_cast<double>(report.table_nodes);
    state.counters["solved_exactly"] = static_cast<double>(report.solved_exactly);
    state.counters["unresolved_cells"] = static_cast<double>(report.unresolved_cells);
    state.counters["deepest_level"] = static_cast<double>(report.deepest_level);
    state.counters["check_max_cage_pp"] = 100.0 * report.max_error_cage_slip;
    state.counters["check_max_rmin_pp"] = 100.0 * report.max_error_roller_slip_min;
    state.counters["check_max_rmax_pp"] = 100.0 * report.max_error_roller_slip_max;
    state.counters["check_over"] = static_cast<double>(report.check_over_bound);
  }
}
// A million samples both ways, and a whole year (31 536 000 samples, ~9 GB of rows) by table on two cores.
BENCHMARK(BM_SlipSeries)
    ->Args({2, 1, 100000})
    ->Args({1, 0, 1000000})
    ->Args({2, 0, 1000000})
    ->Args({1, 1, 1000000})
    ->Args({2, 1, 1000000})
    ->Args({2, 1, 31536000})
    ->ArgNames({"threads", "table", "samples"})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

} // namespace

BENCHMARK_MAIN();
