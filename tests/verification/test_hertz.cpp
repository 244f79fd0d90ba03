#include <gtest/gtest.h>

#include <cmath>

#include "rbsim/contact/hertz_line.hpp"
#include "rbsim/contact/hertz_point.hpp"
#include "rbsim/core/elliptic.hpp"

using namespace rbsim;

// The AGM elliptic integrals agree with the standard library's (Carlson) values to round-off.
TEST(EllipticIntegrals, AgmMatchesStandardLibrary) {
  for (double k = 0.0; k < 0.99999; k += 0.0137) {
    const auto ce = numerics::complete_elliptic_integrals(k);
    EXPECT_NEAR(ce.first, std::comp_ellint_1(k), 1e-13 * std::comp_ellint_1(k)) << k;
    EXPECT_NEAR(ce.second, std::comp_ellint_2(k), 1e-12) << k; // 1 - sum cancels near k = 1
  }
}

// Circular contact (Rx = Ry): Johnson, Contact Mechanics (1985) eq. 4.22-4.23 with E* = E'/2, R = Rx:
// a = (3 Q R / (4 E*))^(1/3), delta = a^2 / R, p0 = 3 Q / (2 pi a^2).
TEST(HertzPoint, CircularContactMatchesClosedForm) {
  const double Q = 1000.0, R = 0.005, Ep = 2.28e11, Es = 0.5 * Ep;
  const HertzPointResult h = hertz_point(Q, R, R, Ep, HertzMethod::exact);
  const double a = std::cbrt(3.0 * Q * R / (4.0 * Es));
  EXPECT_NEAR(h.semi_major_m, a, 1e-12 * a);
  EXPECT_NEAR(h.semi_minor_m, a, 1e-12 * a);
  EXPECT_NEAR(h.approach_m, a * a / R, 1e-10 * a * a / R);
  EXPECT_NEAR(h.max_pressure_Pa, 3.0 * Q / (2.0 * M_PI * a * a), 1e-9 * h.max_pressure_Pa);
}

// Elliptical contact: the exact ellipticity satisfies Johnson eq. 4.39 and the load balance p0 = 3Q/(2 pi a b).
TEST(HertzPoint, ExactEllipticityInvertsTheCurvatureRatio) {
  for (double ratio : {1.5, 3.0, 10.0, 30.0, 100.0}) {
    const HertzPointConstants c = hertz_point_constants(0.004, 0.004 * ratio, HertzMethod::exact);
    const double k = c.ellipticity;
    const double e = std::sqrt(1.0 - 1.0 / (k * k));
    const double K = std::comp_ellint_1(e), E = std::comp_ellint_2(e);
    EXPECT_NEAR((k * k * E - K) / (K - E), ratio, 1e-9 * ratio);
  }
}

// Over every ratio a user's geometry can give (1 + 1e-6 to 1e6: inside the tabulated start of the Newton, between
// and at its nodes, and outside it), the ellipticity inverts the ratio (Carlson's integrals) and the
// integrals returned with it (the last Newton iterate's, advanced along their derivatives) are those of that
// ellipticity to round-off.
TEST(HertzPoint, ExactEllipticityOverTheWholeRangeOfRatios) {
  int checked = 0;
  for (double x = std::log(1.0 + 1e-6); x < std::log(1e6); x += 0.0173) {
    const double ratio = std::exp(x);
    const HertzPointConstants c = hertz_point_constants(0.004, 0.004 * ratio, HertzMethod::exact);
    const double k = c.ellipticity;
    const double e = std::sqrt(1.0 - 1.0 / (k * k));
    const double K = std::comp_ellint_1(e), E = std::comp_ellint_2(e);
    // The ratio from Carlson's integrals at k: to 1e-12, or to its conditioning as e -> 1 (~1e-16 k^2: measured
    // 1.3e-12 beyond ratios of 4700, k > 200); near ratio 1 it is 0/0.
    if (ratio > 1.001) { EXPECT_NEAR((k * k * E - K) / (K - E) / ratio, 1.0, std::max(1e-12, 1e-16 * k * k)) << ratio; }
    // Against the AGM at k (which agrees with Carlson's to ~1e-13, above): the advanced integrals to round-off. The
    // reference itself loses digits as e -> 1 (1 - e^2 = 1/k^2 from e carries ~2e-16 k^2 relative error: 1.4e-13 at
    // ratio 2000, k = 100); the step's second-order term is ~1e-18.
    const numerics::CompleteEllipticIntegrals agm = numerics::complete_elliptic_integrals(e);
    const double round_off = std::max(1e-14, 2e-16 * k * k);
    EXPECT_NEAR(c.elliptic_first / agm.first, 1.0, round_off) << ratio;
    EXPECT_NEAR(c.elliptic_second / agm.second, 1.0, round_off) << ratio;
    ++checked;
  }
  EXPECT_GT(checked, 790);
}

// Hamrock & Brewe (1983) curve fits k = 1.0339 (Ry/Rx)^0.636, E = 1.0003 + 0.5968 Rx/Ry, F = 1.5277 + 0.6023 ln(Ry/Rx).
// Their deviation from the exact values, measured here and independently with scipy (docs/theory/hertz.md), is below
// 2.2 % (k), 0.15 % (E) and 0.4 % (F) over 2 <= Ry/Rx <= 40, the range of ball-raceway contacts; it grows to 3.4 % (k)
// at Ry/Rx = 1 and 6.3 % at 100. The test holds the approximation to that envelope.
TEST(HertzPoint, HamrockBreweWithinItsAccuracyEnvelope) {
  for (double ratio = 2.0; ratio <= 40.0; ratio *= 1.1) {
    const HertzPointConstants ex = hertz_point_constants(0.003, 0.003 * ratio, HertzMethod::exact);
    const HertzPointConstants hb = hertz_point_constants(0.003, 0.003 * ratio, HertzMethod::hamrock_brewe);
    EXPECT_NEAR(hb.ellipticity / ex.ellipticity, 1.0, 0.025) << ratio;
    EXPECT_NEAR(hb.elliptic_second / ex.elliptic_second, 1.0, 0.0015) << ratio;
    EXPECT_NEAR(hb.elliptic_first / ex.elliptic_first, 1.0, 0.004) << ratio;
  }
}

TEST(HertzPoint, LoadDeflectionIsThreeHalvesPower) {
  const double K = hertz_point_stiffness(0.005, 0.1, 2.3e11, HertzMethod::exact);
  const HertzPointResult h = hertz_point(2000.0, 0.005, 0.1, 2.3e11);
  EXPECT_NEAR(K * std::pow(h.approach_m, 1.5), 2000.0, 1e-9);
}

// Line contact: b = sqrt(8 w R / (pi E')), p0 = 2 w / (pi b) (Johnson eq. 4.45 with E* = E'/2).
TEST(HertzLine, MatchesClosedForm) {
  const double w = 479.0 / 6.8e-3, R = 1.1e-3, Ep = 2.3e11;
  const HertzLineResult h = hertz_line(w, R, Ep);
  const double b = std::sqrt(4.0 * w * R / (M_PI * 0.5 * Ep));
  EXPECT_NEAR(h.half_width_m, b, 1e-15);
  EXPECT_NEAR(h.max_pressure_Pa, 2.0 * w / (M_PI * b), 1e-3);
}

TEST(Palmgren, RoundTripAndPrintedConstant) {
  // delta = 3.84e-5 Q^0.9 / l^0.8 in mm and N.
  const double Q = 479.0, l_mm = 6.8;
  const double delta_mm = 3.84e-5 * std::pow(Q, 0.9) / std::pow(l_mm, 0.8);
  const double Ep_steel = 2.0 / (2.0 * 0.91 / 208e9);
  EXPECT_NEAR(palmgren_approach(Q, l_mm * 1e-3, Ep_steel) * 1e3 / delta_mm, 1.0, 2e-3);
  EXPECT_NEAR(palmgren_load(palmgren_approach(Q, 0.0068, 2.3e11), 0.0068, 2.3e11), Q, 1e-9);
}
