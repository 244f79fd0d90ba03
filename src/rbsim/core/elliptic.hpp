#pragma once
// Complete elliptic integrals K(k) and E(k) of modulus k by the arithmetic-geometric mean (Abramowitz & Stegun
// 17.6.1-17.6.4). Quadratic convergence: 5-6 iterations to double precision, ~20x faster than std::comp_ellint_*,
// which matters because Hertz contacts are evaluated for every element of every solve.
#include <cmath>
#include <numbers>

namespace rbsim::numerics {

struct CompleteEllipticIntegrals {
  double first = 0.0;  ///< K(k)
  double second = 0.0; ///< E(k)
};

inline CompleteEllipticIntegrals complete_elliptic_integrals(double k) {
  double a = 1.0, b = std::sqrt((1.0 - k) * (1.0 + k)), c = k;
  double sum = 0.5 * c * c; // 2^(n-1) c_n^2 for n = 0
  double weight = 0.5;
  for (int n = 0; n < 20 && std::abs(c) > 1e-17 * a; ++n) {
    const double an = 0.5 * (a + b);
    c = 0.5 * (a - b);
    b = std::sqrt(a * b);
    a = an;
    weight *= 2.0;
    sum += weight * c * c;
  }
  CompleteEllipticIntegrals r;
  r.first = std::numbers::pi / (2.0 * a);
  r.second = r.first * (1.0 - sum);
  return r;
}

} // namespace rbsim::numerics
