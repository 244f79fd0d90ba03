// Validation rows from P2 (002_4fad206ea55eacca), section 2 (shared/reference/p2_spindle_rig.toml).
// B7007-E-T-P4S internal geometry is estimated (examples/p2_spindle_pair.toml, docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>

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

// P2's extended model (issue 14): the rotating inner ring's expansion at 10 000 rpm against the thick-ring closed form
// derived from the stresses of a rotating annular disc in plane stress (Timoshenko & Goodier sec. 32): at the bore-free
// edge r = a, sigma_r = 0 and sigma_theta = (3 + nu)/4 rho w^2 [b^2 + (1 - nu)/(3 + nu) a^2], so u = a sigma_theta / E,
// with a the inner raceway radius and b the bore radius (the ring's other edge).
TEST(ValidationP2, InnerRingExpansionIsTheThickRingValue) {
  const Case c = test::example_case("p2_spindle_pair");
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  const Material& m = c.bearing.ring_material;
  const double w = c.operating.inner_speed_rad_s, nu = m.poisson_ratio, rho = m.density_kg_per_m3;
  const double a = 0.5 * c.bearing.inner_raceway_diameter_m(), b = 0.5 * c.bearing.inner_ring_bore_m;
  const double sigma_theta = (3.0 + nu) / 4.0 * rho * w * w * (b * b + (1.0 - nu) / (3.0 + nu) * a * a);
  EXPECT_NEAR(q.inner_ring_expansion_m / (a * sigma_theta / m.youngs_modulus_Pa), 1.0, 1e-9)
      << q.inner_ring_expansion_m;
  EXPECT_EQ(q.outer_ring_expansion_m, 0.0); // the outer ring stands
}

// P2 sec. 2 (the contact-angle shift at speed, issue 14): each ball's centrifugal force pushes it out, so the outer
// contact angle falls and the inner one rises from the common angle at rest. Hand check of each ball's balance in its
// plane without the gyroscopic moment: Q_o sin a_o = Q_i sin a_i and Q_o cos a_o = Q_i cos a_i + F_c, i.e. the outer
// angle and load follow from the inner contact and F_c (1e-6).
TEST(ValidationP2, ContactAnglesShiftWithSpeedAsTheBallBalanceGives) {
  Case c = test::example_case("p2_spindle_pair");
  c.options.gyroscopic = false;
  const QuasiStaticResult fast = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  c.operating.inner_speed_rad_s = 0.0;
  const QuasiStaticResult rest = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  const ElementReport &e = fast.elements.front(), &e0 = rest.elements.front();
  EXPECT_NEAR(std::abs(e0.outer.contact_angle_rad), std::abs(e0.inner.contact_angle_rad), 1e-9);
  EXPECT_LT(std::abs(e.outer.contact_angle_rad), std::abs(e0.outer.contact_angle_rad) - 0.01); // > 0.6 deg
  EXPECT_GT(std::abs(e.inner.contact_angle_rad), std::abs(e0.inner.contact_angle_rad));
  const double ai = std::abs(e.inner.contact_angle_rad);
  const double axial = e.inner.load_N * std::sin(ai), radial = e.inner.load_N * std::cos(ai) + e.centrifugal_force_N;
  EXPECT_NEAR(std::atan2(axial, radial), std::abs(e.outer.contact_angle_rad), 1e-6);
  EXPECT_NEAR(std::hypot(axial, radial) / e.outer.load_N, 1.0, 1e-6);
}
