#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"

using namespace rbsim;

namespace {
double relative_residual(const QuasiStaticResult& q, double load_scale, double arm) {
  double worst = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double s = k < 3 ? load_scale : load_scale * arm;
    worst = std::max(worst, std::abs(q.applied[k] + q.reaction[k]) / s);
  }
  return worst;
}
} // namespace

// Every example's equilibrium residual, recomputed from the reported reactions, is below 1e-9 of the load.
TEST(Equilibrium, ResidualBelowOneBillionthOfTheLoad) {
  for (const char* name : {"deep_groove_209", "p0_needle_bearing", "p1_split_inner_ring", "p3_nu232"}) {
    const Case c = test::example_case(name);
    const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    const double scale = std::max(std::hypot(c.operating.radial_load_N, c.operating.axial_load_N), 1.0);
    EXPECT_LT(relative_residual(q, scale, 0.5 * c.bearing.pitch_diameter_m), 1e-9) << name;
  }
}

// Sum of the element forces equals the applied load (independent of the solver's own residual).
TEST(Equilibrium, RollerLoadsSumToTheAppliedLoad) {
  const Case c = test::example_case("p0_needle_bearing");
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  double fy = 0.0;
  for (const ElementReport& e : q.elements) fy += e.inner.load_N * std::cos(e.azimuth_rad);
  EXPECT_NEAR(fy / c.operating.radial_load_N, 1.0, 1e-9);
}

// Rotating the load direction by one element pitch moves the load distribution by one element.
TEST(Equilibrium, RotatingTheLoadRotatesTheDistribution) {
  for (const char* name : {"deep_groove_209", "p0_needle_bearing", "p1_split_inner_ring"}) {
    Case c = test::example_case(name);
    const QuasiStaticResult a = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    const int Z = c.bearing.element_count;
    c.operating.radial_load_angle_rad = 2.0 * constants::pi / Z;
    const QuasiStaticResult b = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    for (int j = 0; j < Z; ++j) {
      const double qa = a.elements[j].inner.load_N, qb = b.elements[(j + 1) % Z].inner.load_N;
      EXPECT_NEAR(qb, qa, 1e-7 * std::max(1.0, a.max_inner_load_N)) << name << " element " << j;
    }
    EXPECT_NEAR(a.radial_displacement_m, b.radial_displacement_m, 1e-9 * a.radial_displacement_m + 1e-15) << name;
  }
}

// A load along the azimuth of element 0 gives mirror-symmetric loads: element j equals element Z - j.
TEST(Equilibrium, SymmetricLoadGivesSymmetricResults) {
  for (const char* name : {"deep_groove_209", "p0_needle_bearing", "p3_nu232", "p2_spindle_pair"}) {
    const Case c = test::example_case(name);
    const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    const int Z = c.bearing.element_count;
    for (int j = 1; j < Z; ++j) {
      EXPECT_NEAR(q.elements[j].inner.load_N, q.elements[Z - j].inner.load_N, 1e-7 * std::max(1.0, q.max_inner_load_N))
          << name << " element " << j;
    }
    EXPECT_LT(std::abs(q.radial_displacement_z_m), 1e-12) << name;
  }
}

// Pure axial load on a deep-groove bearing loads every ball equally at the same contact angle.
TEST(Equilibrium, PureAxialLoadIsUniform) {
  Case c = test::example_case("deep_groove_209");
  c.operating.radial_load_N = 0.0;
  c.operating.axial_load_N = 2000.0;
  c.operating.inner_speed_rad_s = 0.0;
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  for (const ElementReport& e : q.elements) {
    EXPECT_NEAR(e.inner.load_N, q.elements[0].inner.load_N, 1e-8 * q.elements[0].inner.load_N);
    EXPECT_NEAR(e.inner.load_N * std::sin(e.inner.contact_angle_rad) * c.bearing.element_count, 2000.0, 1e-6);
  }
  EXPECT_GT(q.elements[0].inner.contact_angle_rad, c.bearing.free_contact_angle_rad());
}

// Mirror image: a negative axial load on a deep-groove bearing gives the same loads.
TEST(Equilibrium, AxialLoadDirectionIsMirrored) {
  Case c = test::example_case("deep_groove_209");
  c.operating.axial_load_N = 1500.0;
  const QuasiStaticResult a = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  c.operating.axial_load_N = -1500.0;
  const QuasiStaticResult b = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  EXPECT_NEAR(a.max_inner_load_N, b.max_inner_load_N, 1e-7 * a.max_inner_load_N);
  EXPECT_NEAR(a.axial_displacement_m, -b.axial_displacement_m, 1e-6 * std::abs(a.axial_displacement_m));
}

// Centrifugal force at speed: outer contact carries more than inner by about F_c at a radial contact.
TEST(Equilibrium, CentrifugalForceLoadsTheOuterRaceway) {
  const Case c = test::example_case("p3_nu232");
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  const ElementReport& top = q.elements[0];
  EXPECT_NEAR(top.outer.load_N - top.inner.load_N, top.centrifugal_force_N, 1e-6 * top.outer.load_N);
  const double omega_c = q.cage_speed_rad_s;
  EXPECT_NEAR(top.centrifugal_force_N,
              c.bearing.element_mass_kg() * omega_c * omega_c * 0.5 * c.bearing.pitch_diameter_m, 1e-9);
}

TEST(Equilibrium, NonAssemblableInterferenceIsAnInputError) {
  Case c = test::example_case("deep_groove_209");
  c.bearing.radial_clearance_m = -300e-6;
  try {
    solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    FAIL();
  } catch (const InputError& e) { EXPECT_EQ(e.key(), "bearing.radial_clearance"); }
  c.bearing.radial_clearance_m = -2e-6; // mild preload: fine
  EXPECT_NO_THROW(solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options));
}

TEST(Equilibrium, SpringPreloadKeepsItsForceAtSpeed) {
  Case c = test::example_case("p2_spindle_pair");
  c.bearing.preload.kind = PreloadKind::spring_force;
  c.bearing.preload.force_N = 360.0;
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  double axial_row1 = 0.0;
  for (const ElementReport& e : q.elements)
    if (e.row == 1) axial_row1 += e.inner.load_N * std::sin(e.inner.contact_angle_rad);
  // The gyroscopic friction also has an axial component, so the balance is on the normal forces within 2 %.
  EXPECT_NEAR(axial_row1 / 360.0, 1.0, 0.02);
}

TEST(Equilibrium, HamrockBreweGivesNearlyTheSameLoads) {
  Case c = test::example_case("deep_groove_209");
  const QuasiStaticResult exact = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  c.options.hertz = HertzMethod::hamrock_brewe;
  const QuasiStaticResult hb = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  EXPECT_NEAR(hb.max_inner_load_N / exact.max_inner_load_N, 1.0, 0.01);
  EXPECT_NEAR(hb.max_inner_pressure_Pa / exact.max_inner_pressure_Pa, 1.0, 0.02);
}

// At rest no force but the contacts' acts on a rolling element, so none can carry load on one raceway alone: an
// element outside the load zone is free and carries exactly nothing (its reported load was 1e-11 to 1e-9 N on one
// raceway, and its contact angle counted in the extremes, until 2026-12-18). A deep-groove bearing with clearance, a
// split inner ring without axial load, an angular-contact pair, needles and crowned rollers with a moment; light
// and heavy loads.
TEST(Equilibrium, AtRestNoElementIsLoadedOnOneRacewayAlone) {
  struct Variant {
    const char* example;
    double radial_N, axial_N, moment_Nm;
    double clearance_m; ///< < 0: the example's own geometry (an angular-contact pair has no radial clearance key)
  };
  const Variant variants[] = {
      {"deep_groove_209", 300.0, 0.0, 0.0, 30e-6},      {"deep_groove_209", 8900.0, 0.0, 2.0, 15e-6},
      {"p1_split_inner_ring", 7171.0, 0.0, 0.0, 45e-6}, {"p1_split_inner_ring", 100.0, 0.0, 0.0, 45e-6},
      {"p2_spindle_pair", 1286.0, 0.0, 0.0, -1.0},      {"p0_needle_bearing", 1909.0, 0.0, 1.25, 13e-6},
      {"p3_nu232", 8000.0, 0.0, 300.0, 40e-6},
  };
  for (const Variant& v : variants) {
    Case c = test::example_case(v.example);
    c.operating.inner_speed_rad_s = c.operating.outer_speed_rad_s = 0.0;
    c.operating.radial_load_N = v.radial_N;
    c.operating.axial_load_N = v.axial_N;
    c.operating.tilt_moment_Nm = v.moment_Nm;
    if (v.clearance_m >= 0.0) c.bearing.radial_clearance_m = v.clearance_m;
    const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    int free = 0;
    for (const ElementReport& e : q.elements) {
      const int loaded = int(e.inner.load_N > 0.0) + int(e.inner_second.load_N > 0.0) + int(e.outer.load_N > 0.0);
      EXPECT_NE(loaded, 1) << v.example << " " << v.radial_N << " N at " << e.azimuth_rad << ": inner "
                           << e.inner.load_N << ", second " << e.inner_second.load_N << ", outer " << e.outer.load_N;
      if (loaded == 0) ++free;
    }
    EXPECT_GT(free, 0) << v.example << " " << v.radial_N << " N: the case should have free elements";
  }
}

// Loads far below the elements' centrifugal forces at speed, where Newton, the spring homotopy and the speed
// continuation all fail (operating map map-3): a deep-groove 209 with 50 um clearance between counter-rotating rings
// under 846 N radial and 7.4 uN axial (the ring tilts among balls seated by 1.6 kN of centrifugal force each), and the
// P3 NU 232 under a pure moment of 0.5 mN m. The load continuation finds an equilibrium to 1e-9 of the load.
TEST(Equilibrium, LoadContinuationSolvesTinyLoadsAtSpeed) {
  Case ball = test::example_case("deep_groove_209");
  ball.bearing.inner_ring_bore_m = 45e-3;
  ball.bearing.outer_ring_diameter_m = 85e-3;
  ball.bearing.radial_clearance_m = 50e-6;
  ball.operating.inner_speed_rad_s = 4478.52 * constants::rpm_to_rad_per_s;
  ball.operating.outer_speed_rad_s = -41676.4 * constants::rpm_to_rad_per_s;
  ball.operating.radial_load_N = 846.440516;
  ball.operating.radial_load_angle_rad = 0.641308504;
  ball.operating.axial_load_N = 7.43883381e-06;
  Case roller = test::example_case("p3_nu232");
  roller.operating.inner_speed_rad_s = 6937.98 * constants::rpm_to_rad_per_s;
  roller.operating.outer_speed_rad_s = -4224.39 * constants::rpm_to_rad_per_s;
  roller.operating.radial_load_N = 0.0;
  roller.operating.tilt_moment_Nm = 0.00050057697;
  roller.operating.tilt_moment_angle_rad = 3.50710838;
  for (const Case* c : {&ball, &roller}) {
    const QuasiStaticResult q = solve_quasi_static(c->bearing, c->lubricant, c->operating, c->options);
    EXPECT_EQ(q.solution_path, "load continuation") << c->name;
    const double scale =
        std::max({c->operating.radial_load_N, c->operating.tilt_moment_Nm / c->bearing.element_length_m, 1.0});
    EXPECT_LT(relative_residual(q, scale, 0.5 * c->bearing.pitch_diameter_m), 1e-9) << c->name;
  }
}
