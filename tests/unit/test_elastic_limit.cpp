#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <tuple>

#include "rbsim/traction/elastic_limit.hpp"
#include "rbsim/traction/traction.hpp"

using namespace rbsim;

namespace {
/// A ball-raceway contact of P1's bearing at 500 rpm (mixed lubrication, Lambda ~ 1): 3 kN, 2 x 0.3 mm ellipse.
TractionState low_speed_contact(double sliding) {
  return TractionState{.sliding_speed_m_s = sliding,
                       .entrainment_speed_m_s = 1.8,
                       .max_pressure_Pa = 2.4e9,
                       .mean_pressure_Pa = 1.6e9,
                       .film_m = 0.1e-6,
                       .lambda = 0.9,
                       .viscosity_Pa_s = 0.01,
                       .pressure_viscosity_per_Pa = 1.5e-8,
                       .reduced_modulus_Pa = 2.3e11,
                       .Rx_m = 5e-3,
                       .load_N = 3000.0};
}

constexpr double load = 3000.0;
const double area = 3.14159265358979 * 2e-3 * 0.3e-3;
const double stiffness = film_shear_stiffness(1e9, area, 0.3e-3, 0.1e-6, 1.8);

double force(const TractionModel& law, double v) {
  return elastic_limited_traction_N(law, low_speed_contact(v), load, stiffness);
}
double law_force(const TractionModel& law, double v) { return law.coefficient(low_speed_contact(v)) * load; }

/// The sliding speed at which the elastic stress reaches half the law's force (F_L / 2 = k_e v), by bisection.
double transition_speed(const TractionModel& law) {
  double lo = 1e-12, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    (stiffness * mid < 0.5 * law_force(law, mid) ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}
} // namespace

TEST(ElasticLimit, FilmShearStiffnessIsShearModulusTimesAreaTimesTransitOverFilm) {
  EXPECT_DOUBLE_EQ(film_shear_stiffness(1e9, 2e-6, 3e-4, 1e-7, 2.0), 1e9 * 2e-6 * 3e-4 / (1e-7 * 2.0));
  EXPECT_DOUBLE_EQ(film_shear_stiffness(1e9, 2e-6, 3e-4, 1e-7, 0.0), 1e9 * 2e-6 * 3e-4 / (1e-7 * 1e-3));
  EXPECT_EQ(film_shear_stiffness(0.0, 2e-6, 3e-4, 1e-7, 2.0), 0.0);
  EXPECT_EQ(film_shear_stiffness(1e9, 2e-6, 3e-4, 0.0, 2.0), 0.0);
}

// Small slip: the film shears elastically, F = k_e v; large slip: the law; without an elastic limit: the law alone.
TEST(ElasticLimit, IsElasticAtSmallSlipAndTheLawAtLargeSlip) {
  const MixedLubricationTraction mixed(std::make_unique<EyringLimitingShearTraction>(5e6, 0.08), 0.1);
  const double vt = transition_speed(mixed);
  ASSERT_GT(vt, 1e-7);
  ASSERT_LT(vt, 1e-3);
  for (double v : {1e-3 * vt, 0.1 * vt, 0.99 * vt}) {
    EXPECT_NEAR(force(mixed, v), stiffness * v, 1e-12 * stiffness * v) << v;
    EXPECT_NEAR(force(mixed, -v), -stiffness * v, 1e-12 * stiffness * v) << v;
  }
  for (double v : {1e3 * vt, 1e4 * vt}) {
    const double FL = law_force(mixed, v), deficit = 1.0 - force(mixed, v) / FL;
    EXPECT_NEAR(deficit, FL / (4.0 * stiffness * v), 1e-9) << v; // the averaged build-up, 1 - F_L / (4 k_e v)
    EXPECT_LT(deficit, vt / v) << v;                             // tends to the law
  }
  EXPECT_DOUBLE_EQ(elastic_limited_traction_N(mixed, low_speed_contact(0.2), load, 0.0), law_force(mixed, 0.2));
  EXPECT_EQ(force(mixed, 0.0), 0.0);
  EXPECT_EQ(elastic_limited_traction_N(mixed, low_speed_contact(0.2), 0.0, stiffness), 0.0);
}

// Never above the elastic force nor the law's, odd in the sliding speed, non-decreasing for a non-decreasing law.
TEST(ElasticLimit, IsBoundedOddAndMonotone) {
  const MixedLubricationTraction mixed(std::make_unique<EyringLimitingShearTraction>(5e6, 0.08), 0.1);
  const ConstantTraction coulomb(0.1);
  for (const TractionModel* law : std::initializer_list<const TractionModel*>{&mixed, &coulomb}) {
    double previous = 0.0;
    for (double v = 1e-9; v < 3.0; v *= 1.07) {
      const double F = force(*law, v);
      EXPECT_LE(F, std::min(stiffness * v, law_force(*law, v)) * (1.0 + 1e-14)) << law->name() << " " << v;
      EXPECT_GE(F, 0.5 * std::min(stiffness * v, law_force(*law, v)) * (1.0 - 1e-14)) << law->name() << " " << v;
      EXPECT_EQ(force(*law, -v), -F) << law->name() << " " << v;
      EXPECT_GE(F, previous) << law->name() << " " << v;
      previous = F;
    }
  }
}

// Through the stick-slip transition the force and its slope are continuous, for a Coulomb law over the whole range
// and for P1's mixed law around the transition (a lumped elastic element in series with the law has a kink where
// k_e v reaches the law's force: slope k_e below, ~0 above; this test fails for it). Slopes over steps of 0.1 % in
// v, compared with their neighbours'.
TEST(ElasticLimit, SlopeIsContinuousThroughTheStickSlipTransition) {
  const MixedLubricationTraction mixed(std::make_unique<EyringLimitingShearTraction>(5e6, 0.08), 0.1);
  const ConstantTraction coulomb(0.1);
  for (const auto& [law, from, to] : {std::tuple<const TractionModel*, double, double>{&coulomb, 1e-3, 1e3},
                                      std::tuple<const TractionModel*, double, double>{&mixed, 0.2, 5.0}}) {
    const double vt = transition_speed(*law);
    double previous_slope = 0.0, largest_jump = 0.0;
    for (double v = from * vt; v < to * vt; v *= 1.001) {
      const double slope = (force(*law, 1.001 * v) - force(*law, v)) / (0.001 * v);
      if (previous_slope > 0.0) largest_jump = std::max(largest_jump, std::abs(slope / previous_slope - 1.0));
      previous_slope = slope;
    }
    EXPECT_LT(largest_jump, 0.01) << law->name();
  }
}
