// Operating map of the ball-bearing dynamics (P1's split inner ring bearing, examples/p1_ball_dynamics.toml): inner
// ring speed 1000-30 000 rpm x axial load 0-20 kN x radial load 0-10 kN (pure radial and pure axial included), one
// revolution from the quasi-static start each. Every run must finish without a restart of the integrator, with the
// cage within 10 % of the quasi-static race-control speed and a finite positive heat. Below ~1000 rpm the runs stall
// (docs/validation.md, "P1 ball-bearing dynamics"): not in this map.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "../test_support.hpp"
#include "rbsim/app/ball_dynamics_run.hpp"
#include "rbsim/core/constants.hpp"

using namespace rbsim;

TEST(BallDynamicsMap, EveryOperatingPointRunsWithoutRestart) {
  const Case base = test::example_case("p1_ball_dynamics");
  int runs = 0, failures = 0, off_speed = 0, bad_heat = 0;
  long recoveries = 0, steps = 0;
  const auto start = std::chrono::steady_clock::now();
  for (double rpm : {1000.0, 4000.0, 16000.0, 30000.0})
    for (double axial : {0.0, 1000.0, 4000.0, 20000.0})
      for (double radial : {0.0, 1500.0, 10000.0}) {
        if (axial == 0.0 && radial == 0.0) continue;
        Case c = base;
        c.operating.inner_speed_rad_s = rpm * 2.0 * constants::pi / 60.0;
        c.operating.axial_load_N = axial;
        c.operating.radial_load_N = radial;
        c.dynamics.settle = false;
        c.dynamics.revolutions = 1.0;
        c.dynamics.average_revolutions = 0.5;
        c.dynamics.outputs_per_revolution = 40;
        const std::string at =
            std::to_string(rpm) + " rpm, Fa " + std::to_string(axial) + " N, Fr " + std::to_string(radial) + " N";
        ++runs;
        try {
          const BallDynamicsRun r = run_ball_dynamics(c);
          recoveries += r.stats.recoveries;
          steps += r.stats.steps;
          const double speed_ratio = r.average.cage_speed_rad_s / r.quasi_static_cage_speed_rad_s;
          if (!(std::abs(speed_ratio - 1.0) < 0.1)) {
            ++off_speed;
            ADD_FAILURE() << at << ": cage / quasi-static cage speed " << speed_ratio;
          }
          if (!(std::isfinite(r.average.heat.total_W) && r.average.heat.total_W > 0.0)) {
            ++bad_heat;
            ADD_FAILURE() << at << ": heat " << r.average.heat.total_W << " W";
          }
          EXPECT_EQ(r.stats.recoveries, 0) << at;
        } catch (const std::exception& e) {
          ++failures;
          ADD_FAILURE() << at << ": " << e.what();
        }
      }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("ball dynamics map: %d runs, converged fraction %.6f, %ld restarts, %d off speed, %d bad heat, "
              "%.0f steps per run, %.2f s per run\n",
              runs, 1.0 - static_cast<double>(failures) / runs, recoveries, off_speed, bad_heat,
              static_cast<double>(steps) / runs, seconds / runs);
  EXPECT_EQ(runs, 44);
  EXPECT_EQ(failures, 0);
}
