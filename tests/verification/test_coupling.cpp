#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rbsim/contact/hertz_point.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/coupling/coupling.hpp"
#include "rbsim/materials/material.hpp"

using namespace rbsim;

// P1 eq. 7-10 reading: dI = sigma_i dT_i D_i + 2 sigma_b dT_b D - sigma_e dT_e D_e.
TEST(Coupling, ThermalClearanceReduction) {
  const Case c = test::example_case("deep_groove_209");
  const BearingGeometry& g = c.bearing;
  const double s = g.ring_material.thermal_expansion_per_K;
  EXPECT_NEAR(thermal_clearance_reduction_m(g, 10.0, 0.0, 0.0), s * 10.0 * g.inner_raceway_diameter_m(), 1e-15);
  EXPECT_NEAR(thermal_clearance_reduction_m(g, 0.0, 10.0, 0.0), 2.0 * s * 10.0 * g.element_diameter_m, 1e-15);
  EXPECT_NEAR(thermal_clearance_reduction_m(g, 0.0, 0.0, 10.0), -s * 10.0 * g.outer_raceway_diameter_m(), 1e-15);
  // Uniform heating of a bearing of one material: d_o - d_i - 2D = P_d, so the clearance grows by s dT P_d.
  const double uniform = thermal_clearance_reduction_m(g, 10.0, 10.0, 10.0);
  EXPECT_NEAR(uniform,
              s * 10.0 * (g.inner_raceway_diameter_m() + 2.0 * g.element_diameter_m - g.outer_raceway_diameter_m()),
              1e-15);
}

TEST(Coupling, ClosingClearanceIsAClearError) {
  const Case c = test::example_case("deep_groove_209");
  const double T = 293.15;
  EXPECT_NO_THROW(case_at_temperatures(c, T + 20.0, T, T, T, T));
  try {
    case_at_temperatures(c, T + 600.0, T, T, T, T);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("coupling diverged"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inner ring"), std::string::npos) << e.what();
  }
}

// Steady fixed point on P1's network: converges below 0.01 K with the energy balance closed.
TEST(Coupling, SteadyFixedPointConverges) {
  Case c = test::example_case("p1_split_inner_ring");
  c.thermal.transient = false;
  c.thermal.coupling = true;
  const Results r = run_case(c);
  ASSERT_TRUE(r.thermal);
  ASSERT_GE(r.thermal->coupling.size(), 2u);
  EXPECT_LT(r.thermal->coupling.back().max_change_K, 0.01);
  EXPECT_LT(r.thermal->energy_imbalance_relative, 1e-9);
  EXPECT_LE(r.thermal->coupling.size(), 20u);
}

// Transient coupling: as the oil warms its viscosity falls and so does the power.
TEST(Coupling, TransientPowerFallsAsTheOilWarms) {
  Case c = test::example_case("p1_split_inner_ring");
  c.thermal.coupling = true;
  c.thermal.duration_s = 3600.0;
  const Results r = run_case(c);
  const auto& its = r.thermal->coupling;
  ASSERT_GT(its.size(), 10u);
  EXPECT_LT(its.back().power_W, 0.8 * its.front().power_W);
  EXPECT_GT(its.back().oil_temperature_degC, its.front().oil_temperature_degC);
}

// Issue 14: thermally induced preload of the rigidly preloaded P2 pair. With the inner ring 10 K warmer than the
// outer ring and the balls (at rest, no centrifugal force), the radial interference grows by u = dI/2, dI =
// sigma dT D_i (P1 eq. 7-10), and the rows keep their axial interference s. Hand calculation on the groove-centre
// geometry (Jones): A = r_i + r_o - D; L = sqrt((A sin a0 + s)^2 + (A cos a0 + u)^2); approach L - A; Q = K (L - A)^1.5
// with the two Hertz contacts in series at the nominal angle; row preload Z Q sin(alpha), tan(alpha) =
// (A sin a0 + s) / (A cos a0 + u); s from the 360 N at assembly. The solver's rise must agree within 5 %.
TEST(Coupling, ThermalPreloadOfTheRigidSpindlePairMatchesTheGrooveGeometry) {
  Case c = test::example_case("p2_spindle_pair");
  c.operating.inner_speed_rad_s = c.operating.outer_speed_rad_s = 0.0;
  const double T0 = 293.15;
  const Case hot = case_at_temperatures(c, T0 + 10.0, T0, T0, T0, T0);
  const QuasiStaticResult cold_state = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  const QuasiStaticResult hot_state = solve_quasi_static(hot.bearing, hot.lubricant, hot.operating, hot.options);
  ASSERT_EQ(cold_state.row_axial_load_N.size(), 2u);
  const double F0 = cold_state.row_axial_load_N[0], F1 = hot_state.row_axial_load_N[0];
  EXPECT_NEAR(F0, 360.0, 0.5);
  EXPECT_NEAR(hot_state.row_axial_load_N[1], F1, 1e-6 * F1);

  const BearingGeometry& g = c.bearing;
  const double D = g.element_diameter_m, a0 = g.contact_angle_rad, Z = g.element_count;
  const double u = 0.5 * g.ring_material.thermal_expansion_per_K * 10.0 * g.inner_raceway_diameter_m();
  const double A = g.inner_groove_radius_m + g.outer_groove_radius_m - D;
  const double gamma = D * std::cos(a0) / g.pitch_diameter_m;
  const double Ep = reduced_modulus(g.ring_material, g.element_material);
  const double Ki =
      hertz_point_stiffness(0.5 * D * (1.0 - gamma), g.inner_groove_radius_m * D / (2.0 * g.inner_groove_radius_m - D),
                            Ep, HertzMethod::exact);
  const double Ko =
      hertz_point_stiffness(0.5 * D * (1.0 + gamma), g.outer_groove_radius_m * D / (2.0 * g.outer_groove_radius_m - D),
                            Ep, HertzMethod::exact);
  const double K = std::pow(std::pow(Ki, -2.0 / 3.0) + std::pow(Ko, -2.0 / 3.0), -1.5);
  const auto row_force = [&](double s, double du) {
    const double ax = A * std::sin(a0) + s, rad = A * std::cos(a0) + du;
    const double L = std::hypot(ax, rad);
    return L > A ? Z * K * std::pow(L - A, 1.5) * ax / L : 0.0;
  };
  double lo = 0.0, hi = 1e-4; // bisection for the assembly's axial interference of one row
  for (int k = 0; k < 200; ++k) (row_force(0.5 * (lo + hi), 0.0) < F0 ? lo : hi) = 0.5 * (lo + hi);
  const double s = 0.5 * (lo + hi);
  const double rise_hand = row_force(s, u) - F0;
  EXPECT_GT(F1 - F0, 0.0);
  EXPECT_NEAR((F1 - F0) / rise_hand, 1.0, 0.05) << "solver " << F1 - F0 << " N, hand " << rise_hand << " N";
}
