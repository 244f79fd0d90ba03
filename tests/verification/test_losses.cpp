#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/losses/local_models.hpp"
#include "rbsim/losses/losses.hpp"
#include "rbsim/losses/static_capacity.hpp"
#include "rbsim/losses/whole_bearing.hpp"

using namespace rbsim;

namespace {
double surface_sum(const LossReport& r) {
  double s = 0.0;
  for (const auto& [k, v] : r.by_surface_W) s += v;
  return s;
}
double source_sum(const LossReport& r) {
  double s = 0.0;
  for (const auto& [k, v] : r.by_source_W) s += v;
  return s;
}
} // namespace

// Energy: the per-surface and per-source breakdowns each sum to the total (1e-9 relative), for every model on
// every example it applies to.
TEST(Losses, BreakdownsSumToTheTotal) {
  for (const char* name :
       {"deep_groove_209", "p0_needle_bearing", "p1_split_inner_ring", "p2_spindle_pair", "p3_nu232", "skf_6206"}) {
    const Case c = test::example_case(name);
    for (const LossReport& r : compare_losses(c)) {
      EXPECT_GT(r.total_W, 0.0) << name << " " << r.model;
      EXPECT_NEAR(surface_sum(r) / r.total_W, 1.0, 1e-9) << name << " " << r.model;
      EXPECT_NEAR(source_sum(r) / r.total_W, 1.0, 1e-9) << name << " " << r.model;
      const double w = std::abs(c.operating.inner_speed_rad_s - c.operating.outer_speed_rad_s);
      EXPECT_NEAR(r.torque_Nm * w, r.total_W, 1e-9 * r.total_W);
    }
  }
}

// Palmgren's low-speed branch continues the high-speed one at nu n = 2000 (the rounded 160 is replaced by
// 2000^(2/3) = 158.74, docs/theory/losses.md).
TEST(Losses, PalmgrenViscousMomentIsContinuousAt2000) {
  const double below = palmgren_viscous_moment_Nm(2.0, 20.0, 99.9999, 0.05);
  const double above = palmgren_viscous_moment_Nm(2.0, 20.0, 100.0001, 0.05);
  EXPECT_NEAR(below / above, 1.0, 1e-6);
  // The high-speed branch: M0 = 1e-7 f0 (nu n)^(2/3) dm^3 in N mm.
  EXPECT_NEAR(palmgren_viscous_moment_Nm(2.0, 20.0, 3000.0, 0.05),
              1e-7 * 2.0 * std::pow(60000.0, 2.0 / 3.0) * 125000.0 * 1e-3, 1e-15);
}

// SKF reduction factors lie in (0, 1] and fall with speed and viscosity.
TEST(Losses, SkfFactorsWithinBounds) {
  Case c = test::example_case("skf_6206");
  double previous_total = 0.0;
  for (double rpm : {100.0, 1000.0, 3000.0, 10000.0}) {
    c.operating.inner_speed_rad_s = rpm * constants::rpm_to_rad_per_s;
    const Results r = run_case(c);
    const LossReport& skf = r.losses.front();
    const double M_rr_full = 3.9e-7 * std::pow(46.0, 1.96) * std::pow(3000.0, 0.54) * std::pow(20.0 * rpm, 0.6) * 1e-3;
    const double product = skf.by_source_W.at("rolling") / (M_rr_full * rpm * constants::rpm_to_rad_per_s);
    EXPECT_GT(product, 0.0);
    EXPECT_LE(product, 1.0);
    EXPECT_GT(skf.total_W, previous_total);
    previous_total = skf.total_W;
  }
}

TEST(Losses, StaticLoadRatingMatchesIsoRollerFormula) {
  const Case c = test::example_case("p3_nu232");
  const double D = 32.0, L = 30.0, dm = 227.0;
  EXPECT_NEAR(static_load_rating_N(c.bearing), 44.0 * (1.0 - D / dm) * 19 * L * D, 1e-6);
  // Ball bearing: the load at which the most loaded contact reaches 4.2 GPa under Q_max = 5 F / Z.
  const Case b = test::example_case("skf_6206");
  const double C0 = static_load_rating_N(b.bearing);
  EXPECT_GT(C0, 8e3); // catalogue C0 of a 6206 is 11.2 kN; the ISO f0 factors assume 0.52/0.53 osculations too
  EXPECT_LT(C0, 14e3);
}

TEST(Losses, HysteresisAndDragClosedForms) {
  EXPECT_NEAR(hysteresis_rolling_resistance_line(0.01, 100.0, 3e-5, 1e-3), 2.0 / (3.0 * M_PI) * 0.01 * 100.0 * 0.03,
              1e-15);
  EXPECT_NEAR(hysteresis_rolling_resistance_point(0.01, 100.0, 3e-4, 5e-3), 3.0 / 16.0 * 0.01 * 100.0 * 0.06, 1e-15);
  EXPECT_NEAR(cylinder_drag_coefficient(1000.0), 1.1, 1e-12);
  EXPECT_EQ(cylinder_drag_coefficient(0.0), 0.0);
}

// Zero speed: no loss anywhere (every model is a power, proportional to a speed).
TEST(Losses, NoSpeedNoLoss) {
  Case c = test::example_case("p0_needle_bearing");
  c.operating.outer_speed_rad_s = 0.0;
  for (const LossReport& r : compare_losses(c)) EXPECT_EQ(r.total_W, 0.0) << r.model;
}
