#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/losses/harris_six.hpp"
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

// Heathcote's free-rolling lines for Coulomb friction in a conforming contact: y_r = 0.347 a, from
// y_r - y_r^3/3 = 1/3 (zero net tangential force over q(y) ~ 1 - y^2/a^2).
TEST(HarrisSix, DifferentialSlidingRollingLinesAtHeathcotePosition) {
  const ConstantTraction coulomb(0.05);
  TractionState s;
  s.entrainment_speed_m_s = 10.0;
  double line = 0.0;
  const double P = differential_sliding_power(coulomb, s, 1000.0, 2e-3, 500.0, 6e-3, &line);
  EXPECT_NEAR(line, 0.3473, 5e-4);
  EXPECT_GT(P, 0.0);
  // Closed form for Coulomb: P = mu omega/(2 R_d) int q(y) |y_r^2 - y^2| dy.
  const double a = 2e-3, yr = line * a;
  double ref = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double y = -a + (i + 0.5) * 2.0 * a / n;
    ref += 0.75 * 1000.0 / a * (1 - y * y / (a * a)) * std::abs(yr * yr - y * y) * 2.0 * a / n;
  }
  ref *= 0.05 * 500.0 / (2.0 * 6e-3);
  EXPECT_NEAR(P / ref, 1.0, 1e-3);
  EXPECT_EQ(differential_sliding_power(coulomb, s, 1000.0, 2e-3, 0.0, 6e-3), 0.0); // no rolling, no sliding
}

// P1 eq. 13 as a check: H = 1.05e-4 n M (n in r/min, M in N mm) is the power of the friction torque; the constant
// is 2 pi / 60 x 1e-3 = 1.0472e-4 rounded (0.27 %).
TEST(HarrisSix, TotalHeatIsTorqueTimesSpeed) {
  Case c = test::example_case("p1_split_inner_ring");
  c.analyses = {"losses"};
  const Results r = run_case(c);
  const LossReport& h = r.losses.front();
  ASSERT_EQ(h.model, "harris_six");
  const double n = 16000.0, M_Nmm = h.torque_Nm * 1e3;
  EXPECT_NEAR(h.total_W / (2.0 * M_PI / 60.0 * 1e-3 * n * M_Nmm), 1.0, 1e-12);
  EXPECT_NEAR(h.total_W / (1.05e-4 * n * M_Nmm), 1.0, 0.003);
  for (const char* source :
       {"elastic_hysteresis", "differential_sliding", "spin", "ball_cage", "cage_land", "viscous_drag"})
    EXPECT_GT(h.by_source_W.at(source), 0.0) << source;
}

// Bound of the known deviation KnownDeviationP1.CageLandTermIsPetrovWithTheRadialClearance (issue 14): today
// harris_six's cage-land term is exactly half of Petrov's law with the radial land clearance (the diametral one is
// used); it must not drift further. Hand calculation with the P1 example's numbers.
TEST(HarrisSix, CageLandTermStaysAtHalfOfPetrovUntilIssue14) {
  Case c = test::example_case("p1_split_inner_ring");
  c.analyses = {"quasi_static", "losses"};
  const Results r = run_case(c);
  const LossReport& h = r.losses.front();
  ASSERT_EQ(h.model, "harris_six");
  EXPECT_NEAR(h.by_source_W.at("cage_land") / test::petrov_cage_land_power_W(c, r.quasi_static->cage_speed_rad_s), 0.5,
              1e-9);
}
