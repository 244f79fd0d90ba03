#include <gtest/gtest.h>

#include <cmath>

#include "rbsim/thermal/correlations.hpp"

using namespace rbsim;

TEST(Correlations, ClosedForms) {
  EXPECT_NEAR(ring_conduction_resistance(0.185, 0.1646, 25.9, 0.035),
              std::log(0.185 / 0.1646) / (2 * M_PI * 25.9 * 0.035), 1e-15);
  EXPECT_NEAR(parallel_resistance(0.2, 0.3), 0.12, 1e-15);
  EXPECT_NEAR(tank_resistance(100.0, 0.002, 50.0, 10.0, 2.0), (0.01 + 4e-5 + 0.1) / 2.0, 1e-15);
  const double Rp = pipe_resistance(0.02, 0.016, 50.0, 3.0, 500.0, 10.0);
  EXPECT_NEAR(Rp, std::log(1.25) / (2 * M_PI * 150.0) + 1 / (500 * M_PI * 0.016 * 3) + 1 / (10 * M_PI * 0.02 * 3),
              1e-15);
  EXPECT_NEAR(radiation_coefficient(1.0, 300.0, 300.0), 4 * 5.670374419e-8 * 300 * 300 * 300, 1e-12);
}

TEST(Correlations, BearingOilConvectionInnerVersusOuterRotation) {
  const auto inner = bearing_oil_convection(16000, 1.4e-5, 0.023225, 30 * M_PI / 180, 0.1414, 0.145, 200.0, true);
  const auto outer = bearing_oil_convection(16000, 1.4e-5, 0.023225, 30 * M_PI / 180, 0.1414, 0.145, 200.0, false);
  EXPECT_GT(inner.value, outer.value);
  EXPECT_TRUE(inner.warning.empty());
  const double g = 0.023225 * std::cos(30 * M_PI / 180) / 0.1414;
  EXPECT_NEAR(inner.value / outer.value, std::sqrt((1 + g) / (1 - g)), 1e-12);
}

TEST(Correlations, NaturalConvectionAndValidityWarnings) {
  const AirProperties air = air_properties(300.0);
  EXPECT_NEAR(air.kinematic_viscosity, 1.57e-5, 0.05e-5); // handbook value at 300 K
  EXPECT_NEAR(air.conductivity, 0.0263, 0.001);
  EXPECT_NEAR(air.prandtl, 0.707, 0.02);
  const double Gr = grashof(air.expansion, 20.0, 0.2, air.kinematic_viscosity);
  const double Ra = Gr * air.prandtl;
  const auto v = vertical_plate(Ra, air.prandtl);
  EXPECT_TRUE(v.warning.empty());
  EXPECT_GT(v.value, 10.0);
  EXPECT_LT(v.value, 50.0);
  EXPECT_NEAR(horizontal_plate_hot_up(Ra).value / horizontal_plate_hot_down(Ra).value, 2.0, 1e-12);
  EXPECT_FALSE(vertical_plate(1e12, 0.7).warning.empty());
  EXPECT_FALSE(flat_plate_laminar(100.0, 1.0, 0.03, 1.5e-5, 0.7).warning.empty()); // Re = 6.7e6: turbulent
  EXPECT_NEAR(rotating_ball(1e4, 1.0).value, 33.0, 1e-12);
  EXPECT_NEAR(rotating_cylinder(1e4).value, 33.0, 1e-12);
  EXPECT_NEAR(rotating_cylinder_mixed(100.0, 0.0, 1.0).value, 0.11 * std::pow(5000.0, 0.35), 1e-12);
}
