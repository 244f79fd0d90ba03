#pragma once
// Helpers shared by the tests: load a shipped example and run its quasi-static analysis.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "rbsim/app/pipeline.hpp"
#include "rbsim/io/case_loader.hpp"

namespace rbsim::test {

inline Case example_case(const std::string& name) {
  return load_case_file(std::string(RBSIM_SOURCE_DIR) + "/examples/" + name + ".toml");
}

/// The P0 dynamics example at a Table 2 point (outer ring speed in rpm, radial load in N): one revolution from the
/// quasi-static equilibrium, averaged over its second half (fixed window, short for the test suite).
inline Case p0_dynamics_case(double rpm, double load_N) {
  Case c = example_case("p0_needle_dynamics");
  c.operating.outer_speed_rad_s = rpm * 2.0 * 3.14159265358979323846 / 60.0;
  c.operating.radial_load_N = load_N;
  c.dynamics.settle = false;
  c.dynamics.revolutions = 1.0;
  c.dynamics.average_revolutions = 0.5;
  return c;
}

/// The P2 rig by FEM (examples/p2_spindle_rig_fem.toml) at an inner-ring speed (rpm), without the VTU.
inline FemRun p2_rig_at(double rpm) {
  Case c = example_case("p2_spindle_rig_fem");
  c.operating.inner_speed_rad_s = rpm * 2.0 * 3.14159265358979323846 / 60.0;
  c.fem.vtu = false;
  return *run_case(c).fem;
}

/// A named [fem.probes] temperature of a run, degC.
inline double fem_probe_degC(const FemRun& f, const std::string& name) {
  for (std::size_t k = 0; k < f.probe_names.size(); ++k)
    if (f.probe_names[k] == name) return f.probes_K[k] - 273.15;
  throw std::out_of_range("no probe " + name);
}

/// The rise of a probe above P2's 20 degC ambient against a measured one: 15 % of the rise (the contact sensor is good
/// to 0.5 K, the pyrometer to 1.5 %; docs/validation.md "P2 rig by FEM").
inline void expect_p2_rise(const FemRun& f, const char* where, double measured_degC) {
  const double T = fem_probe_degC(f, where);
  EXPECT_NEAR((T - 20.0) / (measured_degC - 20.0), 1.0, 0.15) << where << ": " << T << " degC";
}

/// P3's GS-in NU 232 (examples/p3_nu232.toml) at an operating case of P3 sec. 4.1: shaft speed and electrical power
/// as fractions of rated (1440 r/min, 1500 kW), the torque being power / speed; oil supply temperature in degC.
inline Case p3_case(double speed_fraction, double power_fraction, double oil_degC) {
  Case c = example_case("p3_nu232");
  c.analyses = {"slip"};
  const double omega = 1440.0 * speed_fraction * 2.0 * 3.14159265358979323846 / 60.0;
  c.operating.inner_speed_rad_s = omega;
  c.slip.torque_Nm = 1.5e6 * power_fraction / omega;
  c.operating.lubricant_temperature_K = oil_degC + 273.15;
  return c;
}

/// NU 2232 ECML/C3 of P3 Table 2 on a P3 case, outer-ring guided, or N 2232 (inner-ring guided) for P3's
/// guidance study. Rib lands estimated like the NU 232's: the outer ribs' bore 252 mm, the inner ribs' diameter 202 mm.
inline Case p3_nu2232(Case c, bool inner_guided) {
  c.bearing.element_count = 18;
  c.bearing.element_diameter_m = 0.034;
  c.bearing.element_length_m = 0.056;
  c.slip.roller_mass_kg = 0.38;
  c.slip.roller_inertia_kg_m2 = 47e-6;
  c.bearing.cage.guidance = inner_guided ? CageGuidance::inner_ring : CageGuidance::outer_ring;
  c.bearing.cage.land_diameter_m = inner_guided ? 0.202 : 0.252;
  return c;
}

/// The text of a shipped example, for tests that edit it.
inline std::string example_text(const std::string& name) {
  std::ifstream in(std::string(RBSIM_SOURCE_DIR) + "/examples/" + name + ".toml");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Cage-land power by hand from Petrov's short-journal law with a case's numbers (issue 14's hand calculation):
/// P = F (d_l/2) |dw|, F = pi eta w d_l^2 |dw| / (2 delta), delta the radial land clearance (half the case file's
/// diametral value), eta at the case temperature, dw the cage speed relative to its outer-ring land.
inline double petrov_cage_land_power_W(const Case& c, double cage_speed_rad_s) {
  const double eta = c.lubricant.dynamic_viscosity_Pa_s(c.operating.lubricant_temperature_K);
  const double dw = std::abs(cage_speed_rad_s - c.operating.outer_speed_rad_s);
  const double d = c.bearing.cage.land_diameter_m, w = c.bearing.cage.land_width_m;
  const double F = 3.14159265358979323846 * eta * w * d * d * dw / (2.0 * 0.5 * c.bearing.cage.land_clearance_m);
  return F * 0.5 * d * dw;
}

} // namespace rbsim::test
