// Operating maps of the quasi-static solvers (issue 13): every bearing family over speed (0 to d_m n = 3e6 mm/min)
// x radial load x axial load x moment (0 to the loads that give 4.2 GPa / 4.0 GPa at rest) x rotating ring, with
// and without clearance. Zero failures and every equilibrium residual, recomputed from the reported applied loads
// and element reactions, below 1e-9 of the load. The converged fraction, iterations and time per solve are printed
// (docs/performance.md records them).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"

using namespace rbsim;

namespace {

struct MapCase {
  std::string label;
  Case c;
  bool axial = true;        ///< carries axial load
  bool needs_axial = false; ///< single angular-contact row or tandem pair: radial load and moment need axial load
};

/// Relative equilibrium residual on the free DOFs from the reported arrays (load scale: the largest applied load,
/// moments over the pitch radius, the preload force, 1 N).
double residual_of(const QuasiStaticResult& q, const Case& c) {
  const double Rc = 0.5 * c.bearing.pitch_diameter_m;
  double scale = std::max({std::abs(q.applied[0]), std::hypot(q.applied[1], q.applied[2]),
                           std::hypot(q.applied[3], q.applied[4]) / Rc, 1.0});
  if (c.bearing.preload.kind != PreloadKind::none) scale = std::max(scale, c.bearing.preload.force_N);
  double worst = 0.0;
  for (int k = 0; k < 5; ++k) {
    if (q.held[k]) continue;
    worst = std::max(worst, std::abs(q.applied[k] + q.reaction[k]) / (k < 3 ? scale : scale * Rc));
  }
  return worst;
}

/// The radial (or, axial = true, axial) load that gives `pressure` at rest: p0 ~ Q^(1/3) (points), ~ q^(1/2) (lines).
double load_for_pressure(Case c, bool axial, double pressure) {
  c.operating.inner_speed_rad_s = c.operating.outer_speed_rad_s = 0.0;
  c.operating.tilt_moment_Nm = 0.0;
  const double F = 1000.0;
  c.operating.radial_load_N = axial ? 0.0 : F;
  c.operating.axial_load_N = axial ? F : (c.bearing.type == BearingType::angular_contact_ball ? 0.1 * F : 0.0);
  if (!axial && c.bearing.type == BearingType::angular_contact_ball && c.bearing.rows() == 1)
    c.operating.axial_load_N = F;
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  const double p = std::max(q.max_inner_pressure_Pa, q.max_outer_pressure_Pa);
  const double exponent = is_ball(c.bearing.type) ? 3.0 : 2.0;
  return F * std::pow(pressure / p, exponent);
}

std::vector<MapCase> map_cases() {
  std::vector<MapCase> out;
  const auto add = [&](const std::string& label, Case c, bool axial, bool needs_axial) {
    c.options.max_iterations = 200;
    out.push_back({label, std::move(c), axial, needs_axial});
  };
  Case dg = test::example_case("deep_groove_209");
  dg.bearing.inner_ring_bore_m = 45e-3;
  dg.bearing.outer_ring_diameter_m = 85e-3;
  add("deep groove, 15 um clearance", dg, true, false);
  Case dg0 = dg;
  dg0.bearing.radial_clearance_m = 0.0;
  add("deep groove, no clearance", dg0, true, false);
  Case dgi = dg;
  dgi.bearing.radial_clearance_m = -3e-6;
  add("deep groove, 3 um interference", dgi, true, false);
  Case ac = load_case_file(std::string(RBSIM_SOURCE_DIR) + "/bench/cases/acbb_20_balls_at_speed.toml");
  ac.options.ring_expansion = true;
  ac.bearing.inner_ring_bore_m = 95e-3;
  ac.bearing.outer_ring_diameter_m = 155e-3;
  add("angular contact, single row", ac, true, true);
  Case pair = test::example_case("p2_spindle_pair");
  add("angular contact O pair, rigid preload", pair, true, false);
  Case x = pair;
  x.bearing.arrangement = Arrangement::face_to_face;
  add("angular contact X pair, rigid preload", x, true, false);
  Case spring = pair;
  spring.bearing.preload.kind = PreloadKind::spring_force;
  add("angular contact O pair, spring preload", spring, true, false);
  Case tandem = pair;
  tandem.bearing.arrangement = Arrangement::tandem;
  tandem.bearing.preload = Preload{};
  add("angular contact tandem pair", tandem, true, true);
  Case split = test::example_case("p1_split_inner_ring");
  add("split inner ring", split, true, false);
  Case crb = test::example_case("p3_nu232");
  add("cylindrical roller, 20 um clearance", crb, false, false);
  Case crb0 = crb;
  crb0.bearing.radial_clearance_m = 0.0;
  crb0.bearing.crowning.kind = CrowningKind::logarithmic;
  crb0.bearing.crowning.design_load_N = 50e3;
  add("cylindrical roller, no clearance, crowned", crb0, false, false);
  Case needle = test::example_case("p0_needle_bearing");
  add("needle full complement", needle, false, false);
  return out;
}

struct MapStatistics {
  int solves = 0, failures = 0, above_tolerance = 0;
  std::vector<int> iterations;
  double seconds = 0.0;
  std::string first_failure;
};

MapStatistics run_map(MapCase& m) {
  MapStatistics st;
  Case& c = m.c;
  const bool ball = is_ball(c.bearing.type);
  const double limit = ball ? 4.2e9 : 4.0e9;
  const double Fr_max = load_for_pressure(c, false, limit);
  const double Fa_max = m.axial ? load_for_pressure(c, true, limit) : 0.0;
  const double dm_mm = c.bearing.pitch_diameter_m * 1e3;
  const double n_limit = 3e6 / dm_mm * constants::rpm_to_rad_per_s; // d_m n = 3e6 mm/min
  const double fractions[] = {0.0, 0.003, 0.05, 0.3, 1.0};
  const double speeds[] = {0.0, 0.05, 0.15, 0.3, 0.7, 1.0};
  // Rollers have no axial axis in the map: more moment levels instead.
  const std::vector<double> moments =
      m.axial ? std::vector<double>{0.0, 0.1} : std::vector<double>{0.0, 0.03, 0.1, 0.3};
  for (int ring = 0; ring < 2; ++ring)
    for (double s : speeds)
      for (double fr : fractions)
        for (double fa : (m.axial ? std::vector<double>{0.0, 0.003, 0.05, 0.3, 1.0} : std::vector<double>{0.0}))
          for (double fm : moments) {
            if (m.needs_axial && fa == 0.0 && (fr > 0.0 || fm > 0.0)) continue;
            c.operating.inner_speed_rad_s = ring == 0 ? s * n_limit : 0.0;
            c.operating.outer_speed_rad_s = ring == 1 ? s * n_limit : 0.0;
            c.operating.radial_load_N = fr * Fr_max;
            c.operating.axial_load_N = fa * Fa_max;
            // The moment that the radial load limit gives over a quarter of the pitch diameter.
            c.operating.tilt_moment_Nm = fm * Fr_max * 0.25 * c.bearing.pitch_diameter_m;
            c.operating.tilt_moment_angle_rad = 0.7; // not the load plane
            ++st.solves;
            const auto t0 = std::chrono::steady_clock::now();
            try {
              const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
              const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
              st.seconds += dt;
              st.iterations.push_back(q.iterations);
              if (!(residual_of(q, c) < 1e-9)) {
                ++st.above_tolerance;
                if (st.first_failure.empty()) st.first_failure = "residual " + std::to_string(residual_of(q, c));
              }
            } catch (const std::exception& e) {
              st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
              ++st.failures;
              if (st.first_failure.empty())
                st.first_failure = std::string(ring == 0 ? "inner" : "outer") + " ring at " + std::to_string(s) +
                                   " of the speed limit, Fr " + std::to_string(fr) + ", Fa " + std::to_string(fa) +
                                   ", M " + std::to_string(fm) + ": " + e.what();
            }
          }
  return st;
}

} // namespace

namespace {

struct MapTotals {
  int solves = 0, failed = 0;
  std::vector<std::string> failures;
};

MapTotals run_every_map() {
  MapTotals t;
  std::vector<int> all_iterations;
  double seconds = 0.0;
  for (MapCase& m : map_cases()) {
    const MapStatistics st = run_map(m);
    t.solves += st.solves;
    t.failed += st.failures + st.above_tolerance;
    seconds += st.seconds;
    all_iterations.insert(all_iterations.end(), st.iterations.begin(), st.iterations.end());
    std::vector<int> it = st.iterations;
    std::sort(it.begin(), it.end());
    std::printf("map %-42s %5d solves, %d failed, %d above 1e-9, median %d iterations, %.1f us per solve\n",
                m.label.c_str(), st.solves, st.failures, st.above_tolerance, it.empty() ? 0 : it[it.size() / 2],
                1e6 * st.seconds / st.solves);
    if (!st.first_failure.empty()) t.failures.push_back(m.label + ": " + st.first_failure);
  }
  std::sort(all_iterations.begin(), all_iterations.end());
  std::printf("map total: %d solves, converged fraction %.6f, median %d iterations, %.1f us per solve\n", t.solves,
              1.0 - static_cast<double>(t.failed) / t.solves, all_iterations[all_iterations.size() / 2],
              1e6 * seconds / t.solves);
  return t;
}

} // namespace

// The target (issue 13): zero failures over the whole map. A known deviation today (docs/validation.md): the
// angular-contact pairs fail at a few corners (outer ring at d_m n = 3e6 mm/min with the 4.2 GPa loads).
TEST(QuasiStaticMap, ZeroFailuresOverEveryOperatingMap) {
  const MapTotals t = run_every_map();
  EXPECT_GE(t.solves, 5000);
  EXPECT_EQ(t.failed, 0);
  for (const std::string& f : t.failures) ADD_FAILURE() << f;
}

// Today's bound, so that the converged fraction cannot get worse unnoticed: at most 18 of the 5 5xx points fail
// (measured 2026-12-16), every one a pair at the map's extreme corners; every other family converges everywhere.
TEST(QuasiStaticMap, FailuresBoundedAndOnlyInPairs) {
  const MapTotals t = run_every_map();
  EXPECT_GE(t.solves, 5000);
  EXPECT_LE(t.failed, 18);
  for (const std::string& f : t.failures) EXPECT_NE(f.find("pair"), std::string::npos) << f;
}
