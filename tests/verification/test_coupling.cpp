#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/coupling/coupling.hpp"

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
