#include "rbsim/app/slip_run.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <thread>

#include "rbsim/core/progress.hpp"

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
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

std::vector<SlipSeriesRow> run_slip_series(const Case& c, const std::vector<SlipSample>& samples, unsigned threads) {
  std::vector<SlipSeriesRow> rows(samples.size());
  const SlipBearingData b = bearing_data(c);
  const unsigned n = std::max(1u, std::min<unsigned>(threads == 0 ? std::thread::hardware_concurrency() : threads,
                                                     static_cast<unsigned>(std::max<std::size_t>(1, samples.size()))));
  SlipOptions options = c.slip.options;
  options.azimuth_steps = c.slip.series_azimuth_steps;
  const std::shared_ptr<ProgressSink> progress = current_progress_sink();
  std::atomic<std::size_t> finished{0};
  const auto work = [&](std::size_t begin, std::size_t end) {
    CrbSlipModel model(b, options);
    SlipResult r; // reused: no allocation per sample once sized
    for (std::size_t i = begin; i < end; ++i) {
      SlipSeriesRow& row = rows[i];
      row.sample = samples[i];
      try {
        row.load = load_of(c, samples[i]);
        const SlipConditions at = conditions(c, samples[i], row.load);
        std::optional<OrbitLoadTable> table;
        if (options.load_distribution == SlipLoadDistribution::sliced && row.load.magnitude_N > 0.0 &&
            samples[i].inner_speed_rad_s > 0.0)
          table = sliced_loads(c, samples[i], row.load);
        model.solve(at, r, table ? &*table : nullptr);
        row.ok = true;
        row.stationary = r.stationary;
        row.cage_slip = r.cage_slip;
        row.roller_slip_min = r.roller_slip_min;
        row.roller_slip_max = r.roller_slip_max;
        row.load_zone_half_angle_rad = r.load_zone_half_angle_rad;
      } catch (const std::exception& e) {
        row.ok = false;
        row.error = e.what();
      }
      if (progress) report_progress(progress, "slip series", ++finished, samples.size());
    }
  };
  std::vector<std::thread> pool;
  const std::size_t chunk = (samples.size() + n - 1) / n;
  for (unsigned t = 0; t < n; ++t) {
    const std::size_t begin = t * chunk, end = std::min(samples.size(), begin + chunk);
    if (begin < end) pool.emplace_back(work, begin, end);
  }
  for (std::thread& t : pool) t.join();
  return rows;
}

} // namespace rbsim
