#include "rbsim/app/slip_run.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <thread>

#include "rbsim/core/adaptive_table.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/core/progress.hpp"
#include "rbsim/core/workers.hpp"
#include "rbsim/mechanics/quasi_static.hpp"

namespace rbsim {

namespace {

SlipBearingData bearing_data(const Case& c) {
  SlipBearingData b = slip_bearing_data(c.bearing);
  if (c.slip.roller_mass_kg > 0.0) b.roller_mass_kg = c.slip.roller_mass_kg;
  if (c.slip.roller_inertia_kg_m2 > 0.0) b.roller_inertia_kg_m2 = c.slip.roller_inertia_kg_m2;
  return b;
}

BearingRadialLoad load_of(const Case& c, const SlipSample& s) {
  if (s.has_torque) {
    ShaftGeometry shaft = c.slip.shaft;
    shaft.brake_disk_weight_N += s.disk_force_N;
    return shaft_bearing_load(shaft, c.slip.shaft_bearing, s.torque_Nm, s.bending_y_Nm, s.bending_z_Nm);
  }
  return direct_radial_load(s.radial_load_N, s.load_azimuth_rad);
}

SlipConditions conditions(const Case& c, const SlipSample& s, const BearingRadialLoad& load) {
  SlipConditions at;
  at.inner_speed_rad_s = s.inner_speed_rad_s;
  at.viscosity_Pa_s = c.lubricant.dynamic_viscosity_Pa_s(s.oil_temperature_K);
  at.pressure_viscosity_per_Pa = c.lubricant.pressure_viscosity_per_Pa(s.oil_temperature_K);
  at.load = load;
  return at;
}

/// Inner-raceway loads over the orbit from rbsim's sliced model: four solves with the roller set shifted by a
/// quarter of the roller pitch, merged on the load-zone-centred azimuth.
OrbitLoadTable sliced_loads(const Case& c, const SlipSample& s, const BearingRadialLoad& load) {
  OrbitLoadTable t;
  OperatingPoint op = c.operating;
  op.inner_speed_rad_s = s.inner_speed_rad_s;
  op.outer_speed_rad_s = 0.0;
  op.radial_load_N = load.magnitude_N;
  op.axial_load_N = 0.0;
  op.lubricant_temperature_K = s.oil_temperature_K;
  const int positions = 4, Z = c.bearing.element_count;
  std::vector<std::pair<double, double>> points;
  for (int k = 0; k < positions; ++k) {
    op.radial_load_angle_rad = -2.0 * constants::pi * k / (Z * positions);
    const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, op, c.options);
    t.half_angle_rad = std::max(t.half_angle_rad, q.load_zone_half_angle_rad);
    for (const ElementReport& e : q.elements)
      points.emplace_back(std::remainder(e.azimuth_rad - op.radial_load_angle_rad, 2.0 * constants::pi),
                          e.inner.loaded ? e.inner.load_N : 0.0);
  }
  std::sort(points.begin(), points.end());
  for (const auto& [psi, Q] : points) {
    t.azimuth_rad.push_back(psi);
    t.load_N.push_back(Q);
  }
  return t;
}

SlipSample case_sample(const Case& c) {
  SlipSample s;
  s.inner_speed_rad_s = c.operating.inner_speed_rad_s;
  s.oil_temperature_K = c.operating.lubricant_temperature_K;
  s.has_torque = c.slip.from_shaft;
  s.torque_Nm = c.slip.torque_Nm;
  s.bending_y_Nm = c.slip.bending_y_Nm;
  s.bending_z_Nm = c.slip.bending_z_Nm;
  s.radial_load_N = c.operating.radial_load_N;
  s.load_azimuth_rad = c.slip.load_azimuth_rad;
  return s;
}

} // namespace

SlipRun run_slip(const Case& c) {
  if (std::abs(c.operating.outer_speed_rad_s) > 0.0)
    throw InputError("operating.outer_ring_speed", "the slip model has a fixed outer ring (P3): give 0 rpm");
  if (c.operating.inner_speed_rad_s < 0.0)
    throw InputError("operating.inner_ring_speed", "must not be negative for the slip model (turn the load azimuth "
                                                   "instead of the rotation)");
  const SlipSample sample = case_sample(c);
  SlipRun run;
  run.load = load_of(c, sample);
  run.oil_temperature_K = sample.oil_temperature_K;
  const SlipConditions at = conditions(c, sample, run.load);
  run.viscosity_Pa_s = at.viscosity_Pa_s;
  run.pressure_viscosity_per_Pa = at.pressure_viscosity_per_Pa;
  const SlipBearingData b = bearing_data(c);
  std::optional<OrbitLoadTable> table;
  if (c.slip.options.load_distribution == SlipLoadDistribution::sliced && run.load.magnitude_N > 0.0)
    table = sliced_loads(c, sample, run.load);
  CrbSlipModel model(b, c.slip.options);
  model.solve(at, run.result, table ? &*table : nullptr);
  if (c.slip.options.model == SlipModel::combined && c.slip.compare_harris) {
    SlipOptions h = c.slip.options;
    h.model = SlipModel::harris;
    CrbSlipModel harris(b, h);
    run.harris.emplace();
    harris.solve(at, *run.harris, table ? &*table : nullptr);
  }
  return run;
}

namespace {

/// One worker's exact solver of series samples (its own model: the cage solution warm-starts the next sample).
class SeriesSampleSolver {
public:
  SeriesSampleSolver(const Case& c, const SlipBearingData& b, const SlipOptions& o) : c_(c), o_(o), model_(b, o) {}

  /// The sample's load and slip; throws where the model has no solution.
  const SlipResult& solve(const SlipSample& s, BearingRadialLoad& load) {
    load = load_of(c_, s);
    const SlipConditions at = conditions(c_, s, load);
    std::optional<OrbitLoadTable> table;
    if (o_.load_distribution == SlipLoadDistribution::sliced && load.magnitude_N > 0.0 && s.inner_speed_rad_s > 0.0)
      table = sliced_loads(c_, s, load);
    model_.solve(at, r_, table ? &*table : nullptr);
    return r_;
  }

private:
  const Case& c_;
  SlipOptions o_;
  CrbSlipModel model_;
  SlipResult r_; // reused: no allocation per sample once sized
};

void store(const SlipResult& r, SlipSeriesRow& row) {
  row.ok = true;
  row.stationary = r.stationary;
  row.cage_slip = r.cage_slip;
  row.roller_slip_min = r.roller_slip_min;
  row.roller_slip_max = r.roller_slip_max;
  row.load_zone_half_angle_rad = r.load_zone_half_angle_rad;
}

/// The table's coordinates of a sample: of speed, oil temperature and what the load is made from, those that vary
/// over the series; the torque or radial load on a log scale when it is positive throughout (slip falls steeply with
/// light loads: a linear axis would refine the light end to the deepest level).
class TableCoordinates {
public:
  TableCoordinates(bool shaft, const std::vector<SlipSeriesRow>& rows, const std::vector<std::uint32_t>& moving)
      : shaft_(shaft), candidates_(shaft ? 6 : 4) {
    log_load_ = std::all_of(moving.begin(), moving.end(), [&](std::uint32_t i) {
      return (shaft ? rows[i].sample.torque_Nm : rows[i].sample.radial_load_N) > 0.0;
    });
    if (moving.empty()) return;
    all(rows[moving.front()].sample, fixed_.data());
    std::array<bool, 6> varies{};
    std::array<double, 6> x{};
    for (std::uint32_t i : moving) {
      all(rows[i].sample, x.data());
      for (std::size_t k = 0; k < candidates_; ++k) varies[k] = varies[k] || x[k] != fixed_[k];
    }
    for (std::size_t k = 0; k < candidates_; ++k)
      if (varies[k]) varying_.push_back(k);
  }

  std::size_t dims() const { return varying_.size(); }

  void of(const SlipSample& s, double* x) const {
    std::array<double, 6> a{};
    all(s, a.data());
    for (std::size_t k = 0; k < varying_.size(); ++k) x[k] = a[varying_[k]];
  }

  SlipSample sample(const double* x) const {
    std::array<double, 6> a = fixed_;
    for (std::size_t k = 0; k < varying_.size(); ++k) a[varying_[k]] = x[k];
    SlipSample s;
    s.inner_speed_rad_s = a[0];
    s.oil_temperature_K = a[1];
    s.has_torque = shaft_;
    const double load = log_load_ ? std::exp(a[2]) : a[2];
    if (shaft_) {
      s.torque_Nm = load;
      s.bending_y_Nm = a[3];
      s.bending_z_Nm = a[4];
      s.disk_force_N = a[5];
    } else {
      s.radial_load_N = load;
      s.load_azimuth_rad = a[3];
    }
    return s;
  }

private:
  void all(const SlipSample& s, double* a) const {
    a[0] = s.inner_speed_rad_s;
    a[1] = s.oil_temperature_K;
    const double load = shaft_ ? s.torque_Nm : s.radial_load_N;
    a[2] = log_load_ ? std::log(load) : load;
    if (shaft_) {
      a[3] = s.bending_y_Nm;
      a[4] = s.bending_z_Nm;
      a[5] = s.disk_force_N;
    } else {
      a[3] = s.load_azimuth_rad;
    }
  }

  bool shaft_ = false, log_load_ = false;
  std::size_t candidates_ = 4;
  std::array<double, 6> fixed_{};
  std::vector<std::size_t> varying_;
};
constexpr std::size_t table_outputs = 4;

/// Solves rows[indices] exactly, each worker a contiguous run of them (so warm starts follow the series).
void solve_exactly(const Case& c, const SlipBearingData& b, const SlipOptions& o, std::vector<SlipSeriesRow>& rows,
                   const std::vector<std::size_t>& indices, unsigned threads, const char* stage, std::size_t total,
                   std::atomic<std::size_t>& finished) {
  const std::shared_ptr<ProgressSink> progress = current_progress_sink();
  const unsigned n = std::max(1u, std::min<unsigned>(threads == 0 ? std::thread::hardware_concurrency() : threads,
                                                     static_cast<unsigned>(std::max<std::size_t>(1, indices.size()))));
  const std::size_t chunk = (indices.size() + n - 1) / n;
  std::atomic<unsigned> next_chunk{0};
  run_workers(n, n, [&] {
    for (unsigned t = next_chunk++; t < n; t = next_chunk++) {
      SeriesSampleSolver solver(c, b, o);
      const std::size_t begin = t * chunk, end = std::min(indices.size(), begin + chunk);
      for (std::size_t k = begin; k < end; ++k) {
        SlipSeriesRow& row = rows[indices[k]];
        try {
          store(solver.solve(row.sample, row.load), row);
        } catch (const std::exception& e) {
          row.ok = false;
          row.error = e.what();
        }
        if (progress) report_progress(progress, stage, ++finished, total);
      }
    }
  });
}

bool use_table(const Case& c, std::size_t samples) {
  if (samples > std::numeric_limits<std::uint32_t>::max()) return false; // the table indexes its points in 32 bits
  switch (c.slip.series_method) {
  case SlipSeriesMethod::exact:
    return false;
  case SlipSeriesMethod::table:
    return true;
  case SlipSeriesMethod::automatic:
    break;
  }
  return samples >= slip_series_table_min_samples;
}

/// Interpolates the moving samples from an adaptive table (the others go to `exact`), then solves a random subset
/// of the tabulated ones exactly, records the differences and keeps the exact values.
void tabulate_series(const Case& c, const SlipBearingData& b, const SlipOptions& o, std::vector<SlipSeriesRow>& rows,
                     unsigned threads, std::vector<std::size_t>& exact, SlipSeriesMethodReport& report) {
  std::vector<std::uint32_t> moving; // rows are indexed in 32 bits here: a series file holds fewer samples
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].sample.inner_speed_rad_s > 0.0)
      moving.push_back(static_cast<std::uint32_t>(i));
    else
      exact.push_back(i);
  }
  const TableCoordinates coordinates(c.slip.from_shaft, rows, moving);
  const std::size_t dims = coordinates.dims();
  std::vector<double> points(moving.size() * dims);
  for (std::size_t k = 0; k < moving.size(); ++k) coordinates.of(rows[moving[k]].sample, points.data() + k * dims);
  AdaptiveTableOptions to;
  const double angle_tolerance = 1e-3; // rad (0.06 deg) on the load-zone half angle
  to.tolerance = {c.slip.series_table_tolerance, c.slip.series_table_tolerance, c.slip.series_table_tolerance,
                  angle_tolerance};
  to.threads = threads;
  // Cells down to 1/1024 of the series' range: kinks of the roller slips (the extreme moving between azimuth nodes,
  // rollers stopping) keep failing the test to the end; their samples, a few per cent, are solved exactly.
  to.max_level = 10;
  // Chosen automatically, the table must not cost more than it saves: at most one node per two moving samples.
  if (c.slip.series_method == SlipSeriesMethod::automatic) to.max_evaluations = moving.size() / 2;
  const TableEvaluatorFactory factory = [&]() -> TableEvaluator {
    auto solver = std::make_shared<SeriesSampleSolver>(c, b, o);
    return [solver, coordinates](const double* x, double* y) {
      BearingRadialLoad load;
      const SlipResult& r = solver->solve(coordinates.sample(x), load);
      if (r.stationary) return false;
      y[0] = r.cage_slip;
      y[1] = r.roller_slip_min;
      y[2] = r.roller_slip_max;
      y[3] = r.load_zone_half_angle_rad;
      return true;
    };
  };
  std::vector<char> tabulated(moving.size(), 0);
  const AdaptiveTableStats stats =
      tabulate_adaptively(dims, table_outputs, points, factory, to, [&](std::size_t k, const double* y) {
        SlipSeriesRow& row = rows[moving[k]];
        row.load = load_of(c, row.sample);
        row.ok = true;
        row.stationary = false;
        row.cage_slip = y[0];
        row.roller_slip_min = y[1];
        row.roller_slip_max = y[2];
        row.load_zone_half_angle_rad = y[3];
        tabulated[k] = 1;
      });
  points = {};
  std::vector<std::uint32_t> from_table;
  for (std::size_t k = 0; k < moving.size(); ++k)
    if (tabulated[k])
      from_table.push_back(moving[k]);
    else
      exact.push_back(moving[k]);
  std::sort(exact.begin(), exact.end());
  report.method = "table";
  report.tabulated = from_table.size();
  report.table_nodes = stats.evaluations;
  report.failed_nodes = stats.failed_evaluations;
  report.accepted_cells = stats.accepted_cells;
  report.unresolved_cells = stats.unresolved_cells;
  report.deepest_level = stats.deepest_level;
  report.budget_reached = stats.budget_reached;
  report.active_dims = stats.active_dims;
  report.tolerance = c.slip.series_table_tolerance;

  // The check: a reproducible random subset of the tabulated samples, solved exactly.
  std::vector<std::uint32_t> drawn;
  std::mt19937_64 rng(20261217);
  std::sample(from_table.begin(), from_table.end(), std::back_inserter(drawn),
              std::min<std::size_t>(from_table.size(), static_cast<std::size_t>(c.slip.series_check_samples)), rng);
  const std::vector<std::size_t> check(drawn.begin(), drawn.end());
  std::vector<SlipSeriesRow> table_rows;
  for (std::size_t i : check) table_rows.push_back(rows[i]);
  std::atomic<std::size_t> checked{0};
  solve_exactly(c, b, o, rows, check, threads, "slip series table check", check.size(), checked);
  report.check_samples = check.size();
  for (std::size_t k = 0; k < check.size(); ++k) {
    const SlipSeriesRow &t = table_rows[k], &e = rows[check[k]];
    if (!e.ok) { // the exact solve fails where the table gave a value: keep the exact verdict, count it as over
      ++report.check_over_bound;
      continue;
    }
    const double dc = std::abs(t.cage_slip - e.cage_slip), dmin = std::abs(t.roller_slip_min - e.roller_slip_min),
                 dmax = std::abs(t.roller_slip_max - e.roller_slip_max);
    report.max_error_cage_slip = std::max(report.max_error_cage_slip, dc);
    report.max_error_roller_slip_min = std::max(report.max_error_roller_slip_min, dmin);
    report.max_error_roller_slip_max = std::max(report.max_error_roller_slip_max, dmax);
    report.max_error_half_angle_rad =
        std::max(report.max_error_half_angle_rad, std::abs(t.load_zone_half_angle_rad - e.load_zone_half_angle_rad));
    if (std::max({dc, dmin, dmax}) > report.check_bound) ++report.check_over_bound;
  }
}

} // namespace

std::vector<SlipSeriesRow> run_slip_series(const Case& c, const std::vector<SlipSample>& samples, unsigned threads,
                                           SlipSeriesMethodReport* report) {
  std::vector<SlipSeriesRow> rows(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) rows[i].sample = samples[i];
  const SlipBearingData b = bearing_data(c);
  SlipOptions options = c.slip.options;
  options.azimuth_steps = c.slip.series_azimuth_steps;
  SlipSeriesMethodReport method;
  std::vector<std::size_t> exact;
  if (use_table(c, samples.size())) {
    tabulate_series(c, b, options, rows, threads, exact, method);
  } else {
    exact.resize(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) exact[i] = i;
  }
  std::atomic<std::size_t> finished{method.tabulated};
  solve_exactly(c, b, options, rows, exact, threads, "slip series", samples.size(), finished);
  method.solved_exactly = exact.size();
  if (report) *report = method;
  return rows;
}

} // namespace rbsim
