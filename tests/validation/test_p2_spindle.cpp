// Validation rows from P2 (002_4fad206ea55eacca), section 2 (shared/reference/p2_spindle_rig.toml).
// B7007-E-T-P4S internal geometry is estimated (examples/p2_spindle_pair.toml, docs/validation.md).
#include <gtest/gtest.h>

#include "../test_support.hpp"

using namespace rbsim;

// P2 sec. 2: contact forces Q_i and Q_o "about 59 N for a nonrotating bearing" at the 360 N preload, tol 5 %.
TEST(ValidationP2, ContactForceAtRest) {
  Case c = test::example_case("p2_spindle_pair");
  c.operating.inner_speed_rad_s = 0.0;
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  EXPECT_NEAR(q.max_inner_load_N / 59.0, 1.0, 0.05) << q.max_inner_load_N;
  EXPECT_NEAR(q.max_outer_load_N / 59.0, 1.0, 0.05) << q.max_outer_load_N;
}

// P2 sec. 2: "the force on the outer raceway ... reaching over 68 N at 10000 rpm" (a lower bound).
TEST(ValidationP2, OuterContactForceAt10000rpm) {
  const Case c = test::example_case("p2_spindle_pair");
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  EXPECT_GT(q.max_outer_load_N, 68.0);
}

// P2 sec. 3: the 360 N preload "corresponds to a displacement of about 8.4 um" (per bearing). Check 10 %.
TEST(ValidationP2, PreloadDisplacement) {
  Case c = test::example_case("p2_spindle_pair");
  c.operating.inner_speed_rad_s = 0.0;
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  EXPECT_NEAR(0.5 * q.preload_displacement_m / 8.4e-6, 1.0, 0.10) << q.preload_displacement_m;
}
