// P0 section 4.1 (heat generation), evaluated on the quasi-static state (the paper time-averages its dynamics):
// the trends "total rises strongly with speed, weakly with load" over Table 2's grid. The source ordering
// (drag > needle-needle sliding > hysteresis ~ differential sliding) needs the dynamics: see docs/validation.md.
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include <cmath>

#include "rbsim/core/constants.hpp"

using namespace rbsim;

namespace {
LossReport p0_losses(double load_N, double rpm) {
  Case c = test::example_case("p0_needle_bearing");
  c.operating.radial_load_N = load_N;
  c.operating.outer_speed_rad_s = rpm * constants::rpm_to_rad_per_s;
  return run_case(c).losses.front();
}
} // namespace

// "Strongly with speed, weakly with load" read as: the power grows more than proportionally with speed and less
// than proportionally with load, over Table 2's ranges (4000-9000 rpm at 3000 N; 2000-4500 N at 7000 rpm).
TEST(ValidationP0Losses, TotalRisesStronglyWithSpeedWeaklyWithLoad) {
  const double speed_exponent =
      std::log(p0_losses(3000.0, 9000.0).total_W / p0_losses(3000.0, 4000.0).total_W) / std::log(9000.0 / 4000.0);
  const double load_exponent =
      std::log(p0_losses(4500.0, 7000.0).total_W / p0_losses(2000.0, 7000.0).total_W) / std::log(4500.0 / 2000.0);
  EXPECT_GT(speed_exponent, 1.0);
  EXPECT_GT(load_exponent, 0.0);
  EXPECT_LT(load_exponent, 1.0);
  // Monotonic along both of Table 2's lines.
  double previous = 0.0;
  for (double rpm : {4000.0, 5000.0, 6000.0, 7000.0, 8000.0, 9000.0}) {
    const double p = p0_losses(3000.0, rpm).total_W;
    EXPECT_GT(p, previous);
    previous = p;
  }
  previous = 0.0;
  for (double F : {2000.0, 2500.0, 3000.0, 3500.0, 4000.0, 4500.0}) {
    const double p = p0_losses(F, 7000.0).total_W;
    EXPECT_GT(p, previous);
    previous = p;
  }
}
