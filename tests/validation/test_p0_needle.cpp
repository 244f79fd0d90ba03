// Validation rows from P0 (000_8a1b4ac96c244f96), Table 2 (shared/reference/p0_needle_bearing.toml).
// Each row: |actual/expected - 1| < tol. The paper's values are its own dynamic simulation results.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rbsim/contact/hertz_line.hpp"
#include "rbsim/core/constants.hpp"

using namespace rbsim;

namespace {
QuasiStaticResult p0_at(double load_N, double speed_rpm) {
  Case c = test::example_case("p0_needle_bearing");
  c.operating.radial_load_N = load_N;
  c.operating.outer_speed_rad_s = speed_rpm * constants::rpm_to_rad_per_s;
  return solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
}
} // namespace

// P0 Table 2, row 7000 rpm / 3000 N: maximum needle contact force 479 N, tolerance 5 %.
TEST(ValidationP0, MaxContactForceAt3000N) {
  const QuasiStaticResult q = p0_at(3000.0, 7000.0);
  EXPECT_NEAR(q.max_outer_load_N / 479.0, 1.0, 0.05) << q.max_outer_load_N;
}

// P0 Table 2, row 7000 rpm / 2000 N: maximum needle contact force 320 N, tolerance 5 %.
TEST(ValidationP0, MaxContactForceAt2000N) {
  const QuasiStaticResult q = p0_at(2000.0, 7000.0);
  EXPECT_NEAR(q.max_outer_load_N / 320.0, 1.0, 0.05) << q.max_outer_load_N;
}

// P0 Table 2: outer-contact half-width 0.0297 mm at the 479 N contact force, tolerance 3 %.
// The Hertz half-width is evaluated at exactly the paper's force (the row's definition), with the P0 geometry.
TEST(ValidationP0, OuterHalfWidthAt479N) {
  const Case c = test::example_case("p0_needle_bearing");
  const double D = c.bearing.element_diameter_m, dm = c.bearing.pitch_diameter_m;
  const double Rx = 0.5 * D * (1.0 + D / dm);
  const double Ep = reduced_modulus(c.bearing.ring_material, c.bearing.element_material);
  const HertzLineResult h = hertz_line(479.0 / c.bearing.element_length_m, Rx, Ep);
  EXPECT_NEAR(h.half_width_m / 0.0297e-3, 1.0, 0.03) << h.half_width_m;
  // And the quasi-static model's own maximum outer half-width at 3000 N (its force is within 5 % of 479 N).
  const QuasiStaticResult q = p0_at(3000.0, 7000.0);
  EXPECT_NEAR(q.elements[0].outer.half_width_m / 0.0297e-3, 1.0, 0.03) << q.elements[0].outer.half_width_m;
}
