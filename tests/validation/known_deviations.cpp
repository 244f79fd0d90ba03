// Validation rows that rbsim does not meet yet: known deviations, documented in docs/validation.md with the reason.
// Each has two CTests (issue 14): KnownDeviation* keeps the paper's expectation and runs with WILL_FAIL, so the day a
// row starts to hold the run fails and the deviation must be struck from the report; DeviationBound* is a normal test
// that today's distance from the paper does not grow, so the documented numbers cannot regress unnoticed. Both take
// their numbers from the same measurement function.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "../test_support.hpp"
#include "rbsim/app/dynamics_run.hpp"
#include "rbsim/app/pipeline.hpp"
#include "rbsim/core/constants.hpp"

using namespace rbsim;

namespace {

/// A bound on a known deviation: the distance of `value` from the paper may not exceed today's documented distance
/// (docs/validation.md) by more than `slack`.
void expect_no_further(double value, double paper, double today, double slack, const std::string& what) {
  EXPECT_LE(std::abs(value - paper), std::abs(today - paper) + slack)
      << what << ": " << value << " (paper " << paper << ", documented today " << today << ")";
}

// Today's values (measured 2026-12-16 on this code, release build; docs/validation.md).
constexpr double kNeedleNeedleForce_N = 0.0417;
constexpr double kNeedleNeedleOverHysteresis = 0.0144;
constexpr double kInnerFilmRatio = 0.847;
constexpr double kOuterFilmRatio = 0.820;
constexpr double kDynamicsNetworkMax_degC = 41.50; // 2026-12-18: the needles' strip constriction (41.75 before)
constexpr double kRacewayOverOutside_K = 0.0;
constexpr double kOutsideOverNeedle_K = -4.30;
constexpr double kNeedleOverShaft_K = 0.0;
constexpr double kFig14At2000N_degC = 79.92;
constexpr double kFig14At4500N_degC = 104.48;
constexpr double kFig15At9000rpm_degC = 101.96;
// kSolidOuterRaceway_degC 2026-12-18: the ring's overhang strips in air and oil, not end faces.
constexpr double kSolidOuterRaceway_degC = 72.74;
constexpr double kSectionOuterRaceway_degC = 85.62;
constexpr double kHousing1000_degC = 22.08;
constexpr double kContact1000_degC = 26.01;
constexpr double kContact10000_degC = 80.07;
constexpr double kPlainSteps500 = 4.0;
constexpr double kSecondStepDrop500 = 0.0812;
constexpr double kGuidanceEffect = 0.0718;
constexpr double kCageSlipRise30To51 = 0.216;
constexpr double kCaseCMaxSlip = 0.750;
constexpr double kNU2232OverNU232 = 1.016;
// kShaftOverOuterRing_K 2026-12-18: the needles' strip constriction (6.0 before).
constexpr double kShaftOverOuterRing_K = 2.41, kNetworkHousing10000_degC = 70.7, kNetworkDrop500 = 0.129,
                 kNetworkDrop10000 = 0.933;
constexpr double kCageSlipA30 = 0.2107, kMinRollerSlipA30 = 0.0257, kMaxRollerSlipA30 = 1.0002,
                 kMinRollerSlipNU2232B = -0.0038;

double outer_raceway_degC(const Case& c) { return run_case(c).fem->surfaces.at("outer_raceway").max_K - 273.15; }

/// P2's plain iteration (no Aitken) of the rig FEM at 500 rpm (rows 48-49).
FemRun p2_plain_iteration_at_500rpm() {
  Case c = test::example_case("p2_spindle_rig_fem");
  c.operating.inner_speed_rad_s = 500.0 * constants::rpm_to_rad_per_s;
  c.thermal.aitken = false;
  c.fem.vtu = false;
  return *run_case(c).fem;
}

/// The largest difference of roller slip over the orbit between the outer- and inner-ring guided NU 2232, case A.
double p3_guidance_effect_at_case_a() {
  const Case base = test::p3_case(0.6, 0.05, 51.0);
  const SlipResult outer = run_slip(test::p3_nu2232(base, false)).result;
  const SlipResult inner = run_slip(test::p3_nu2232(base, true)).result;
  double diff = 0.0;
  for (std::size_t k = 0; k < outer.roller_slip.size(); ++k)
    diff = std::max(diff, std::abs(outer.roller_slip[k] - inner.roller_slip[k]));
  return diff;
}

Case p0_fem_case() {
  Case c = test::example_case("p0_needle_fem");
  c.fem.vtu = false;
  return c;
}

/// The section's outer raceway maximum at a load (N) and outer-ring speed (rpm), degC.
double p0_fem_outer_raceway_degC(double load_N, double rpm) {
  Case k = p0_fem_case();
  k.operating.radial_load_N = load_N;
  k.operating.outer_speed_rad_s = rpm * constants::rpm_to_rad_per_s;
  return outer_raceway_degC(k);
}

} // namespace

// P0 Table 2 (row 29): needle-needle forces of 0.64-2.54 N; at 7000 rpm / 3000 N 1.42 N. Deviation: the
// dynamics' needles barely touch (0.04-0.07 N over four revolutions); reasons open (docs/validation.md).
TEST(KnownDeviationP0Dynamics, NeedleNeedleForceWithinHalfOfTable2) {
  const DynamicsRun r = run_dynamics(test::p0_dynamics_case(7000, 3000));
  EXPECT_NEAR(r.average.max_needle_needle_force_N / 1.42, 1.0, 0.5);
}

// P0 sec. 4.1 (row 30) on the dynamic state: drag > needle-needle sliding > hysteresis ~ differential sliding.
// Deviation: with the needle-needle forces of row 29 the needle-needle heat stays far below hysteresis and drag.
TEST(KnownDeviationP0Dynamics, HeatSourceOrderingAt7000rpm3000N) {
  const DynamicsSample a = run_dynamics(test::p0_dynamics_case(7000, 3000)).average;
  EXPECT_GT(a.oil_drag_W, a.needle_needle_power_W);
  EXPECT_GT(a.needle_needle_power_W, a.hysteresis_W);
  EXPECT_GT(a.needle_needle_power_W, a.raceway_sliding_power_W);
}

// P0 Table 2 (row 28): minimum films within 10 % at 7000 rpm / 3000 N (0.34 / 0.39 um). Deviation: 15-18 % thinner,
// as in the quasi-static model; the oil (10W-30 for P0's undefined FVA-M) sets the film.
TEST(KnownDeviationP0Dynamics, MinimumFilmsWithinTenPercentOfTable2) {
  const DynamicsSample a = run_dynamics(test::p0_dynamics_case(7000, 3000)).average;
  EXPECT_NEAR(a.min_inner_film_m / 0.34e-6, 1.0, 0.10);
  EXPECT_NEAR(a.min_outer_film_m / 0.39e-6, 1.0, 0.10);
}

// P0 sec. 4.3 (row 37) with the heat from the dynamics ([thermal] heat_model = "dynamics"): 65.9 degC at the test
// condition. Deviation: the dynamics' heat is that of nearly pure rolling (rows 29-30), 1.8 W, so the network stays
// within ~2 K of the 40 degC oil and ambient.
TEST(KnownDeviationP0Dynamics, NetworkOnDynamicsHeatReachesTheTestTemperature) {
  const Results r = run_case(test::example_case("p0_needle_dynamics_thermal"));
  const std::vector<double>& T = r.thermal->T_degC.front();
  EXPECT_NEAR(*std::max_element(T.begin(), T.end()), 65.9, 5.0);
}

// P0 sec. 5 (row 39): outer raceway > outer ring surface > needle > shaft. Deviation: on the cross-section the needles
// (66.6 degC) are hotter than the outer raceway (65.7) and the outer ring's outside is the coolest surface (63.2):
// with the heat generated in the contact films, the needles, oil-cooled only, collect it; P0 imposes a 1:1 split at
// the contacts and has axial heat paths the section lacks.
TEST(KnownDeviationP0Fem, TemperatureOrderingOfSection5) {
  Case c = test::example_case("p0_needle_fem");
  c.fem.vtu = false;
  const FemRun f = *run_case(c).fem;
  const double raceway = f.surfaces.at("outer_raceway").max_K, outside = f.surfaces.at("outer_surface").max_K;
  const double needle = f.bodies.at("needles").max_K, shaft = f.surfaces.at("shaft_surface").max_K;
  EXPECT_GT(raceway, outside);
  EXPECT_GT(outside, needle);
  EXPECT_GT(needle, shaft);
}

// P0 Figures 14-15 (rows 41-42): 65-70 degC at the outer raceway over 2000-4500 N at 7000 rpm, 85 degC at 9000 rpm and
// 3000 N. Deviation: with Palmgren's heat (load term f1 P1 d_m dominant) the FEM gives 60.0-84.5 degC over the loads
// and 75.1 degC at 9000 rpm; P0's own heat (drag-dominated, sec. 4.1) grows with speed and hardly with load.
TEST(KnownDeviationP0Fem, LoadSweepOfFigure14) {
  for (double load : {2000.0, 4500.0}) {
    const double T = p0_fem_outer_raceway_degC(load, 7000.0);
    EXPECT_GE(T, 65.0) << load;
    EXPECT_LE(T, 70.0) << load;
  }
}
TEST(KnownDeviationP0Fem, SpeedOfFigure15) { EXPECT_NEAR(p0_fem_outer_raceway_degC(3000.0, 9000.0), 85.0, 5.0); }

// P0 sec. 5 on the full 3D model (row 43): 65.9 degC at the outer raceway within 10 % of the rise, as row 38 on the
// section. Deviation: with P0's shaft (17.3 mm) and ring (6.9 mm) in 3D the raceway reaches 59.1 degC: the shaft's
// ends and the ring's and needles' end faces, in oil at 40 degC, carry heat the section cannot; P0 gives no end-face
// coefficients. Two needle-length layers (the maximum moves by < 0.05 K from 4 to 11 layers).
TEST(KnownDeviationP0Fem, OuterRacewayMaximumOnTheFull3DModel) {
  Case c = test::example_case("p0_needle_fem");
  c.fem.model = "solid";
  c.fem.layers = 2;
  c.fem.ring_width_m = 6.9e-3;
  c.fem.shaft_length_m = 17.3e-3;
  c.fem.vtu = false;
  const double T = run_case(c).fem->surfaces.at("outer_raceway").max_K - 273.15;
  EXPECT_NEAR((T - 40.0) / (65.9 - 40.0), 1.0, 0.10) << T;
}

// P2 Fig. 12 text (rows 44, 45): housing 22.6 degC and contact point 27.9 degC at 1000 rpm, within 15 % of the rise
// above ambient. Deviation: the estimated rig runs cool at 1000 rpm (housing 22.1, contact point 26.0 degC): the base
// plate, modelled as a flange of the plate's area all round the housing, and the open housing faces take more heat
// than P2's rig loses, and at low speed the losses (P2's fitted coefficients on the assumed base oil) are below what
// the measured rise needs. (Row 47, the housing at 10 000 rpm, holds since issue 14: 39.2 degC against 41.5.)
TEST(KnownDeviationP2Fem, HousingAt1000Rpm) { test::expect_p2_rise(test::p2_rig_at(1000.0), "housing", 22.6); }
TEST(KnownDeviationP2Fem, ContactPointAt1000Rpm) {
  test::expect_p2_rise(test::p2_rig_at(1000.0), "contact_point", 27.9);
}

// P2 sec. 2.3 (rows 48-49): the plain iteration at 500 rpm takes 3 steps and the power drops 2.4 % from the first to
// the second. Deviation: 4 steps and 8.1 % — the first, 20 degC step with the assumed base oil is too viscous (row 16).
TEST(KnownDeviationP2Fem, PlainIterationStepsAt500Rpm) {
  EXPECT_EQ(p2_plain_iteration_at_500rpm().iterations.size(), 3u);
}
TEST(KnownDeviationP2Fem, SecondStepPowerDropAt500Rpm) {
  const FemRun f = p2_plain_iteration_at_500rpm();
  ASSERT_GE(f.iterations.size(), 2u);
  EXPECT_NEAR(1.0 - f.iterations[1].power_W / f.iterations[0].power_W, 0.024, 0.012);
}

// P3 sec. 4.2.1, Fig. 12 (right): outer- vs inner-ring guided NU 2232 differ by less than 0.7 % roller slip at case A.
// Deviation: rbsim's difference is several percent. The cage-land friction (P3 eq. 34 with Petrov's pi) scales with
// w_c d_cl^2 / delta, and P3 gives none of the land width, diameter or clearance; with the estimated rails (12 mm,
// 0.25 mm radial clearance) the land drag is a large part of the cage's load at case A.
TEST(KnownDeviationP3, CageGuidanceEffectBelowOnePercentAtCaseA) {
  const double diff = p3_guidance_effect_at_case_a();
  EXPECT_LT(diff, 0.01);
}

// P3 sec. 4.1, Fig. 7 and sec. 4.2.2, Fig. 13: slip falls as the oil warms. Deviation: at case A rbsim's cage slip
// rises from 30 to 51 degC. Dowson's traction integral (eq. 24) grows like exp(alpha p), and Table 3's alpha falls
// from 15.6 to 9.5 /GPa between 30 and 60 degC; that loss of traction outweighs the lower drag (eta^0.7). With
// alpha held fixed the trend follows P3 (tests/verification/test_slip.cpp).
TEST(KnownDeviationP3, CageSlipFallsWithOilTemperatureAtCaseA) {
  const SlipResult cold = run_slip(test::p3_case(0.6, 0.05, 30.0)).result;
  const SlipResult warm = run_slip(test::p3_case(0.6, 0.05, 51.0)).result;
  EXPECT_LT(warm.cage_slip, cold.cage_slip);
}

// P3 sec. 4.1, Fig. 9: at high wind speed and warm oil "the maximum roller slip decreases to approximately 30%".
// Deviation: at case C rbsim's maximum is ~75 %. The cage-pocket friction of Bercea's eq. 42 as read (its grouping is
// garbled in P3) is ~0.4, so the unloaded rollers lose most of their speed; with mu_cg = 0.1 the maximum is 22 %
// (docs/validation.md, sensitivity table).
TEST(KnownDeviationP3, CaseCMaximumRollerSlipAbout30Percent) {
  const SlipResult r = run_slip(test::p3_case(1.0, 1.0, 51.0)).result;
  EXPECT_GT(r.roller_slip_max, 0.15);
  EXPECT_LT(r.roller_slip_max, 0.45);
}

// P3 sec. 4.2.1, Fig. 12 (left): for the highest load case C the wider NU 2232's "maximum roller slip is actually
// reduced by half" (P3 attributes the bearing-size effects to the larger roller inertia). Deviation: rbsim's maximum
// at case C is about the same for both bearings (~75 %): with Bercea's mu_cg as read, the unloaded rollers of both
// lose most of their speed, so the inertia barely matters.
TEST(KnownDeviationP3, NU2232HalvesMaximumRollerSlipAtCaseC) {
  const Case base = test::p3_case(1.0, 1.0, 51.0);
  const SlipResult nu232 = run_slip(base).result, wide = run_slip(test::p3_nu2232(base, false)).result;
  EXPECT_LT(wide.roller_slip_max, 0.7 * nu232.roller_slip_max);
}

// P0 sec. 4.3-5 by FEM (row 38): 65.9 degC at the outer raceway of the test condition on the cross-section, the rise
// within 10 %. Deviation since issue 14: with all of Palmgren's heat in the field (40.8 W at the 40 degC oil; before,
// its viscous M0 was dropped and 15.7 W reached the contacts) the raceway reaches 85.6 degC. rbsim's heat at the test
// condition is uncertain by more than a factor 20: P0's own four sources give 1.7 W (quasi-static) to 1.8 W
// (dynamics), Palmgren 40.8 W (docs/validation.md).
TEST(KnownDeviationP0Fem, OuterRacewayMaximumOnTheSection) {
  const double T = outer_raceway_degC(p0_fem_case());
  EXPECT_NEAR((T - 40.0) / (65.9 - 40.0), 1.0, 0.10) << T;
}

// P2 Fig. 12 text (row 46): contact point 60.2 degC at 10 000 rpm within 15 % of the rise. Deviation since issue 14:
// P2's viscous heat is now placed half on each raceway as P2 states (before, 87 % went to the inner one), so the
// outer contact band — where the sensor is — runs hotter: 80.1 degC.
TEST(KnownDeviationP2Fem, ContactPointAt10000Rpm) {
  test::expect_p2_rise(test::p2_rig_at(10000.0), "contact_point", 60.2);
}

// ---- Bounds: today's values (docs/validation.md) may not move further from the paper. ----

TEST(DeviationBoundP0Dynamics, NeedleNeedleForce) {
  const DynamicsRun r = run_dynamics(test::p0_dynamics_case(7000, 3000));
  expect_no_further(r.average.max_needle_needle_force_N, 1.42, kNeedleNeedleForce_N, 0.02, "max needle-needle force");
}

TEST(DeviationBoundP0Dynamics, HeatSourceOrdering) {
  const DynamicsSample a = run_dynamics(test::p0_dynamics_case(7000, 3000)).average;
  // P0: needle-needle sliding above hysteresis (ratio > 1).
  expect_no_further(a.needle_needle_power_W / a.hysteresis_W, 1.0, kNeedleNeedleOverHysteresis, 0.02,
                    "needle-needle / hysteresis power");
}

TEST(DeviationBoundP0Dynamics, MinimumFilms) {
  const DynamicsSample a = run_dynamics(test::p0_dynamics_case(7000, 3000)).average;
  expect_no_further(a.min_inner_film_m / 0.34e-6, 1.0, kInnerFilmRatio, 0.02, "inner film / Table 2");
  expect_no_further(a.min_outer_film_m / 0.39e-6, 1.0, kOuterFilmRatio, 0.02, "outer film / Table 2");
}

TEST(DeviationBoundP0Dynamics, NetworkOnDynamicsHeat) {
  const Results r = run_case(test::example_case("p0_needle_dynamics_thermal"));
  const std::vector<double>& T = r.thermal->T_degC.front();
  expect_no_further(*std::max_element(T.begin(), T.end()), 65.9, kDynamicsNetworkMax_degC, 0.5, "hottest node");
}

TEST(DeviationBoundP0Fem, TemperatureOrderingOfSection5) {
  const FemRun f = *run_case(p0_fem_case()).fem;
  const double raceway = f.surfaces.at("outer_raceway").max_K, outside = f.surfaces.at("outer_surface").max_K;
  const double needle = f.bodies.at("needles").max_K, shaft = f.surfaces.at("shaft_surface").max_K;
  // P0's order raceway > outside > needle > shaft; each step's shortfall (K) may not grow.
  expect_no_further(std::min(raceway - outside, 0.0), 0.0, kRacewayOverOutside_K, 0.2, "raceway - outside");
  expect_no_further(std::min(outside - needle, 0.0), 0.0, kOutsideOverNeedle_K, 0.2, "outside - needle");
  expect_no_further(std::min(needle - shaft, 0.0), 0.0, kNeedleOverShaft_K, 0.2, "needle - shaft");
}

TEST(DeviationBoundP0Fem, LoadAndSpeedSweepsOfFigures14And15) {
  expect_no_further(p0_fem_outer_raceway_degC(2000.0, 7000.0), 67.5, kFig14At2000N_degC, 0.5, "2000 N (P0: 65-70)");
  expect_no_further(p0_fem_outer_raceway_degC(4500.0, 7000.0), 67.5, kFig14At4500N_degC, 0.5, "4500 N (P0: 65-70)");
  expect_no_further(p0_fem_outer_raceway_degC(3000.0, 9000.0), 85.0, kFig15At9000rpm_degC, 0.5, "9000 rpm (P0: 85)");
}

TEST(DeviationBoundP0Fem, OuterRacewayMaximumOnTheFull3DModel) {
  Case c = p0_fem_case();
  c.fem.model = "solid";
  c.fem.layers = 2;
  c.fem.ring_width_m = 6.9e-3;
  c.fem.shaft_length_m = 17.3e-3;
  expect_no_further(outer_raceway_degC(c), 65.9, kSolidOuterRaceway_degC, 0.5, "3D outer raceway");
}

TEST(DeviationBoundP0Fem, OuterRacewayMaximumOnTheSection) {
  expect_no_further(outer_raceway_degC(p0_fem_case()), 65.9, kSectionOuterRaceway_degC, 0.5, "section outer raceway");
}

TEST(DeviationBoundP2Fem, HousingAndContactPoint) {
  const FemRun slow = test::p2_rig_at(1000.0), fast = test::p2_rig_at(10000.0);
  expect_no_further(test::fem_probe_degC(slow, "housing"), 22.6, kHousing1000_degC, 0.3, "housing 1000 rpm");
  expect_no_further(test::fem_probe_degC(slow, "contact_point"), 27.9, kContact1000_degC, 0.3, "contact 1000 rpm");
  expect_no_further(test::fem_probe_degC(fast, "contact_point"), 60.2, kContact10000_degC, 0.5, "contact 10 000 rpm");
}

TEST(DeviationBoundP2Fem, PlainIterationAt500Rpm) {
  const FemRun f = p2_plain_iteration_at_500rpm();
  ASSERT_GE(f.iterations.size(), 2u);
  expect_no_further(static_cast<double>(f.iterations.size()), 3.0, kPlainSteps500, 0.0, "plain steps at 500 rpm");
  expect_no_further(1.0 - f.iterations[1].power_W / f.iterations[0].power_W, 0.024, kSecondStepDrop500, 0.005,
                    "second-step power drop at 500 rpm");
}

TEST(DeviationBoundP3, CageGuidanceEffectAtCaseA) {
  const double diff = p3_guidance_effect_at_case_a();
  expect_no_further(diff, 0.0, kGuidanceEffect, 0.005, "outer- vs inner-guided roller slip");
}

TEST(DeviationBoundP3, CageSlipWithOilTemperatureAtCaseA) {
  const SlipResult cold = run_slip(test::p3_case(0.6, 0.05, 30.0)).result;
  const SlipResult warm = run_slip(test::p3_case(0.6, 0.05, 51.0)).result;
  // P3: warm below cold (difference < 0); today's rise may not grow.
  expect_no_further(std::max(warm.cage_slip - cold.cage_slip, 0.0), 0.0, kCageSlipRise30To51, 0.01,
                    "cage slip rise from 30 to 51 degC");
}

TEST(DeviationBoundP3, CaseCMaximumRollerSlip) {
  expect_no_further(run_slip(test::p3_case(1.0, 1.0, 51.0)).result.roller_slip_max, 0.30, kCaseCMaxSlip, 0.02,
                    "case C maximum roller slip");
}

TEST(DeviationBoundP3, NU2232MaximumRollerSlipAtCaseC) {
  const Case base = test::p3_case(1.0, 1.0, 51.0);
  const SlipResult nu232 = run_slip(base).result, wide = run_slip(test::p3_nu2232(base, false)).result;
  expect_no_further(wide.roller_slip_max / nu232.roller_slip_max, 0.5, kNU2232OverNU232, 0.02,
                    "NU 2232 / NU 232 maximum roller slip at case C");
}

// P3's measured slips (issue 14), tolerances stated before the first run: 15 percentage points, P3's numbers being
// read from its figures. Case A with cold oil (30 degC): cage slip "nearly 60 %" (sec. 4.1, Fig. 7), minimum roller
// slip ~60 % (Fig. 9), maximum roller slip up to ~80 % (Fig. 9); NU 2232 at case B: ~50 % (sec. 4.2.1, Fig. 12).
// Deviation: rbsim's cage slip at case A is 21 %, the rollers in the load zone nearly roll (minimum 2.6 %) and the
// unloaded ones stop (100 %): the cage is driven by the few loaded rollers, and Bercea's pocket friction as read
// (~0.4) stops the rest (docs/validation.md, P3 section).
struct P3MeasuredSlips {
  double cage_A, min_A, max_A, min_NU2232_B;
};
P3MeasuredSlips p3_measured_slips() {
  const SlipResult a = run_slip(test::p3_case(0.6, 0.05, 30.0)).result;
  const SlipResult b = run_slip(test::p3_nu2232(test::p3_case(0.73, 0.22, 30.0), false)).result;
  return {a.cage_slip, a.roller_slip_min, a.roller_slip_max, b.roller_slip_min};
}
TEST(KnownDeviationP3, MeasuredSlipsAtCaseAWithColdOil) {
  const P3MeasuredSlips s = p3_measured_slips();
  EXPECT_NEAR(s.cage_A, 0.60, 0.15);
  EXPECT_NEAR(s.min_A, 0.60, 0.15);
  EXPECT_NEAR(s.max_A, 0.80, 0.15);
}
TEST(KnownDeviationP3, NU2232MinimumRollerSlipAtCaseB) { EXPECT_NEAR(p3_measured_slips().min_NU2232_B, 0.50, 0.15); }
TEST(DeviationBoundP3, MeasuredSlips) {
  const P3MeasuredSlips s = p3_measured_slips();
  expect_no_further(s.cage_A, 0.60, kCageSlipA30, 0.01, "cage slip, case A, 30 degC");
  expect_no_further(s.min_A, 0.60, kMinRollerSlipA30, 0.01, "minimum roller slip, case A, 30 degC");
  expect_no_further(s.max_A, 0.80, kMaxRollerSlipA30, 0.01, "maximum roller slip, case A, 30 degC");
  expect_no_further(s.min_NU2232_B, 0.50, kMinRollerSlipNU2232B, 0.01, "NU 2232 minimum roller slip, case B");
}

// ---- Network rows the issue-14 review found without a test. ----

namespace {

/// A named node of a steady network run, degC.
double node_degC(const ThermalRunResult& t, const std::string& name) {
  for (std::size_t k = 0; k < t.names.size(); ++k)
    if (t.names[k] == name) return t.T_degC.back()[k];
  throw std::out_of_range("no node " + name);
}

/// The P2 rig network (examples/p2_spindle_rig.toml) at an inner-ring speed, plain iteration as P2.
ThermalRunResult p2_network_at(double rpm, bool aitken) {
  Case c = test::example_case("p2_spindle_rig");
  c.operating.inner_speed_rad_s = rpm * constants::rpm_to_rad_per_s;
  c.thermal.aitken = aitken;
  c.thermal.coupling_max_iterations = 200;
  return *run_case(c).thermal;
}

double second_step_drop(const ThermalRunResult& t) { return 1.0 - t.coupling[1].power_W / t.coupling[0].power_W; }

} // namespace

// P0 sec. 5: the maximum at the outer raceway. Deviation (P0 network section of docs/validation.md): the network
// estimate's hottest node is the fixed shaft's raceway (67.5 degC), 6.0 K above the outer ring.
TEST(KnownDeviationP0Network, HottestNodeIsTheOuterRing) {
  const ThermalRunResult t = *run_case(test::example_case("p0_needle_bearing")).thermal;
  EXPECT_GE(node_degC(t, "outer_ring"), node_degC(t, "shaft_raceway"));
}
TEST(DeviationBoundP0Network, ShaftRacewayAboveTheOuterRing) {
  const ThermalRunResult t = *run_case(test::example_case("p0_needle_bearing")).thermal;
  expect_no_further(node_degC(t, "shaft_raceway") - node_degC(t, "outer_ring"), 0.0, kShaftOverOuterRing_K, 0.3,
                    "shaft raceway - outer ring");
}

// P2 Fig. 12 text with the generic network (the rig estimated): housing 41.5 degC at 10 000 rpm within 15 % of the
// rise; sec. 2.3 (row 16): second-step power drop 2.4 % at 500 rpm and 46.1 % at 10 000 rpm. Deviation: housing
// surface 70.7 degC (+136 %), drops 12.9 % and 93.3 %: the lumped housing ring and the 5 K/W shaft path replace P2's
// base plate and drive, and the first, 20 degC iteration with the assumed VG 32 base oil is far too viscous.
TEST(KnownDeviationP2Network, HousingAt10000Rpm) {
  const double T = node_degC(p2_network_at(10000.0, true), "housing_surface");
  EXPECT_NEAR((T - 20.0) / (41.5 - 20.0), 1.0, 0.15) << T;
}
TEST(KnownDeviationP2Network, SecondStepPowerDrop) {
  EXPECT_NEAR(second_step_drop(p2_network_at(500.0, false)), 0.024, 0.012);
  EXPECT_NEAR(second_step_drop(p2_network_at(10000.0, false)), 0.461, 0.1);
}
TEST(DeviationBoundP2Network, HousingAndSecondStepPowerDrop) {
  expect_no_further(node_degC(p2_network_at(10000.0, true), "housing_surface"), 41.5, kNetworkHousing10000_degC, 0.3,
                    "network housing surface at 10 000 rpm");
  expect_no_further(second_step_drop(p2_network_at(500.0, false)), 0.024, kNetworkDrop500, 0.005,
                    "network second-step drop at 500 rpm");
  expect_no_further(second_step_drop(p2_network_at(10000.0, false)), 0.461, kNetworkDrop10000, 0.005,
                    "network second-step drop at 10 000 rpm");
}
