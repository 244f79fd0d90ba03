// Operating map of the needle dynamics (P0's full-complement needle bearing, examples/p0_needle_dynamics.toml), half
// a revolution from the quasi-static start per point: outer ring 4000-20 000 rpm x radial load 0-8 kN x oil -10 to
// 140 degC (27 points). Every run must finish without a restart of the integrator, with the needles' mean orbit
// within 1 % of the epicyclic speed, a finite positive heat that rises with the speed at every load and oil
// temperature, and a minimum film that is either a loaded contact's or, with a warning, none. The converged
// fraction and the time per run are printed.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "../test_support.hpp"
#include "rbsim/app/dynamics_run.hpp"
#include "rbsim/core/constants.hpp"

using namespace rbsim;

TEST(NeedleDynamicsMap, EveryOperatingPointRunsAndStaysPhysical) {
  const Case base = test::example_case("p0_needle_dynamics");
  const auto start = std::chrono::steady_clock::now();
  int runs = 0, failures = 0;
  for (double load : {0.0, 4000.0, 8000.0})
    for (double oil : {-10.0, 40.0, 140.0}) {
      double last_heat = 0.0;
      for (double rpm : {4000.0, 12000.0, 20000.0}) {
        Case c = base;
        c.operating.outer_speed_rad_s = rpm * constants::rpm_to_rad_per_s;
        c.operating.radial_load_N = load;
        c.operating.lubricant_temperature_K = oil + 273.15;
        const std::string at =
            std::to_string(rpm) + " rpm, " + std::to_string(load) + " N, oil " + std::to_string(oil) + " degC";
        ++runs;
        try {
          const DynamicsRun r = run_dynamics(c);
          const double heat = r.average.heat.total_W;
          EXPECT_TRUE(std::isfinite(heat) && heat > 0.0) << at << ": heat " << heat << " W";
          EXPECT_GT(heat, last_heat) << at << ": the heat falls with the speed";
          last_heat = heat;
          EXPECT_LT(std::abs(r.average.mean_orbit_speed_rad_s / r.epicyclic_orbit_speed_rad_s - 1.0), 0.01) << at;
          EXPECT_EQ(r.stats.recoveries, 0) << at;
          EXPECT_GT(r.average.min_outer_film_m, 0.0) << at;
          bool warned = false;
          for (const std::string& w : r.warnings)
            warned = warned || w.find("touched the inner raceway") != std::string::npos;
          EXPECT_EQ(warned, !(r.average.min_inner_film_m > 0.0)) << at;
          if (load > 0.0) { EXPECT_GT(r.average.min_inner_film_m, 0.0) << at; }
        } catch (const std::exception& e) {
          ++failures;
          ADD_FAILURE() << at << ": " << e.what();
        }
      }
    }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("needle dynamics map: %d runs, converged fraction %.6f, %.2f s per run\n", runs,
              1.0 - static_cast<double>(failures) / runs, seconds / runs);
  EXPECT_EQ(failures, 0);
}
