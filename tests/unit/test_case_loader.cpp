#include <gtest/gtest.h>

#include <string>

#include "../test_support.hpp"
#include "rbsim/core/errors.hpp"

using namespace rbsim;

namespace {
const char* base_case = R"(
[case]
name = "t"
analyses = ["quasi_static"]
[bearing]
type = "deep_groove_ball"
element_count = 9
element_diameter = "12.7 mm"
pitch_diameter = "65 mm"
inner_groove_radius = "6.604 mm"
outer_groove_radius = "6.604 mm"
material = "GCr15"
[lubricant]
name = "ISO_VG_68"
temperature = "40 degC"
[operating]
inner_ring_speed = "3000 rpm"
outer_ring_speed = "0 rpm"
radial_load = "8.9 kN"
axial_load = "0 N"
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = base_case;
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  s.replace(p, from.size(), to);
  return s;
}

std::string error_key(const std::string& text) {
  try {
    load_case_string(text);
  } catch (const InputError& e) { return e.key(); }
  return "(no error)";
}
} // namespace

TEST(CaseLoader, LoadsTheBaseCaseInSI) {
  const Case c = load_case_string(base_case);
  EXPECT_EQ(c.bearing.element_count, 9);
  EXPECT_DOUBLE_EQ(c.bearing.element_diameter_m, 0.0127);
  EXPECT_DOUBLE_EQ(c.operating.radial_load_N, 8900.0);
  EXPECT_NEAR(c.operating.lubricant_temperature_K, 313.15, 1e-12);
  EXPECT_DOUBLE_EQ(c.bearing.radial_clearance_m, 0.0);
}

TEST(CaseLoader, ErrorsNameTheKey) {
  EXPECT_EQ(error_key(replaced("\"12.7 mm\"", "12.7")), "bearing.element_diameter");
  EXPECT_EQ(error_key(replaced("\"12.7 mm\"", "\"12.7 mmm\"")), "bearing.element_diameter");
  EXPECT_EQ(error_key(replaced("\"12.7 mm\"", "\"12.7 N\"")), "bearing.element_diameter");
  EXPECT_EQ(error_key(replaced("pitch_diameter", "pitch_diamter")),
            "bearing.pitch_diameter"); // names the misspelling too
  EXPECT_EQ(error_key(replaced("axial_load = \"0 N\"", "")), "operating.axial_load");
  EXPECT_EQ(error_key(replaced("\"ISO_VG_68\"", "\"ISO_VG_69\"")), "lubricant.name");
  EXPECT_EQ(error_key(replaced("\"deep_groove_ball\"", "\"deep_grove_ball\"")), "bearing.type");
  EXPECT_EQ(error_key(replaced("[\"quasi_static\"]", "[\"quasi_statik\"]")), "case.analyses");
  EXPECT_EQ(error_key(replaced("\"6.604 mm\"", "\"6.35 mm\"")), "bearing.inner_groove_radius");
  EXPECT_EQ(error_key(replaced("element_count = 9", "element_count = 20")), "bearing.element_count");
  EXPECT_EQ(error_key(replaced("\"65 mm\"", "\"-65 mm\"")), "bearing.pitch_diameter");
  EXPECT_EQ(error_key(replaced("\"40 degC\"", "\"inf degC\"")), "lubricant.temperature");
}

TEST(CaseLoader, MisspelledKeySuggestsTheRightOne) {
  try {
    load_case_string(replaced("radial_load", "radial_lod"));
    FAIL();
  } catch (const InputError& e) {
    // The first complaint may be the missing required key or the unknown one; both name operating.*.
    EXPECT_NE(std::string(e.what()).find("operating.radial_lo"), std::string::npos) << e.what();
  }
  try {
    load_case_string(replaced("axial_load = \"0 N\"", "axial_load = \"0 N\"\ntilt_momnet = \"1 N*m\""));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "operating.tilt_momnet");
    EXPECT_NE(std::string(e.what()).find("operating.tilt_moment"), std::string::npos) << e.what();
  }
}

TEST(CaseLoader, InlineMaterialAndLubricant) {
  std::string s = replaced("material = \"GCr15\"", "material = { youngs_modulus = \"200 GPa\", poisson_ratio = 0.3 }");
  s.replace(s.find("name = \"ISO_VG_68\""), 18,
            "kinematic_viscosity_40 = \"68 mm^2/s\"\nkinematic_viscosity_100 = \"8.8 mm^2/s\"\n"
            "density_15 = \"875 kg/m^3\"\npressure_viscosity = \"2e-8 1/Pa\"");
  const Case c = load_case_string(s);
  EXPECT_DOUBLE_EQ(c.bearing.ring_material.youngs_modulus_Pa, 200e9);
  EXPECT_NEAR(c.lubricant.kinematic_viscosity_m2_per_s(313.15), 68e-6, 1e-12);
  EXPECT_DOUBLE_EQ(c.lubricant.pressure_viscosity_per_Pa(350.0), 2e-8);
}

TEST(CaseLoader, EveryExampleLoads) {
  for (const char* name :
       {"deep_groove_209", "p0_needle_bearing", "p1_split_inner_ring", "p2_spindle_pair", "p3_nu232"})
    EXPECT_NO_THROW(test::example_case(name)) << name;
}
