#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/units.hpp"

using namespace rbsim::units;

TEST(Units, ParsesTheIssueExamples) {
  struct Row {
    const char* text;
    double si;
    Dimension dim;
  };
  const Row rows[] = {
      {"24 mm", 0.024, dim::length},
      {"7000 rpm", 7000 * 2 * M_PI / 60, dim::angular_speed},
      {"2.58 kN", 2580, dim::force},
      {"40 degC", 313.15, dim::temperature},
      {"210 GPa", 210e9, dim::pressure},
      {"9.3 L/min", 9.3e-3 / 60, dim::volume_flow},
      {"10 um", 1e-5, dim::length},
      {"25 deg", 25 * M_PI / 180, dim::angle},
      {"1 N*m", 1.0, dim::moment},
      {"68 mm^2/s", 68e-6, dim::kinematic_viscosity},
      {"0.04 Pa*s", 0.04, dim::dynamic_viscosity},
      {"46.6 W/(m*K)", 46.6, dim::thermal_conductivity},
      {"475 J/(kg*K)", 475, dim::specific_heat},
      {"1.5e-8 1/Pa", 1.5e-8, dim::inverse_pressure},
      {"15.6 GPa^-1", 15.6e-9, dim::inverse_pressure},
      {"7830 kg/m^3", 7830, dim::density},
      {"1440 r/min", 1440 * 2 * M_PI / 60, dim::angular_speed},
      {"-5e-1 mm", -5e-4, dim::length},
  };
  for (const Row& r : rows) {
    const Quantity q = parse_quantity(r.text);
    EXPECT_NEAR(q.value_si, r.si, 1e-12 * std::abs(r.si)) << r.text;
    EXPECT_EQ(q.dimension, r.dim) << r.text << " gave " << q.dimension.to_string();
  }
}

TEST(Units, TemperatureDifferencesInCompoundUnitsHaveNoOffset) {
  EXPECT_DOUBLE_EQ(parse_quantity("12 1/degC").value_si, 12.0);
  EXPECT_DOUBLE_EQ(parse_quantity("10 K").value_si, 10.0);
}

TEST(Units, RejectsMalformedText) {
  EXPECT_THROW(parse_quantity("24 furlongs"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("mm"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("1.2.3 mm"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("inf mm"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("nan mm"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("3 W/(m*K"), std::invalid_argument);
  // A bare number parses as dimensionless; the case reader rejects it for dimensional keys.
  EXPECT_EQ(parse_quantity("24").dimension, dim::none);
}
