#include "rbsim/traction/dowson.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "rbsim/core/constants.hpp"

namespace rbsim {

namespace {
// Gauss-Legendre nodes and weights on [-1, 1], computed once by Newton on the Legendre polynomial.
struct GaussLegendre {
  static constexpr int n = 48;
  std::array<double, n> x{}, w{};
  GaussLegendre() {
    for (int i = 0; i < n; ++i) {
      double z = std::cos(constants::pi * (i + 0.75) / (n + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};
const GaussLegendre& rule() {
  static const GaussLegendre r;
  return r;
}
} // namespace

double dowson_traction_integral(double G, double q) {
  if (q <= 0.0) return 0.0;
  // Substituting w = 4q s, s in [0, 1]: I = 8 q int_0^1 exp(G q sqrt(1 - s^2)) ds.
  const GaussLegendre& r = rule();
  double sum = 0.0;
  for (int i = 0; i < GaussLegendre::n; ++i) {
    const double s = 0.5 * (r.x[i] + 1.0);
    sum += 0.5 * r.w[i] * std::exp(G * q * std::sqrt(std::max(0.0, 1.0 - s * s)));
  }
  return 8.0 * q * sum;
}

DowsonContactForces dowson_contact_forces(const DowsonContactInputs& in, double c_n, double gamma) {
  DowsonContactForces f;
  if (in.load_N <= 0.0 || in.entrainment_speed_m_s <= 0.0) return f;
  const double Ep = in.modulus_Pa, R = in.radius_m, L = in.length_m;
  const double G = in.pressure_viscosity_per_Pa * Ep;
  // Eq. 18: U = eta U_n / (E' D (1 + c gamma)) = eta U_n / (2 E' R_n).
  const double U = in.viscosity_Pa_s * in.entrainment_speed_m_s / (Ep * 2.0 * R);
  const double V = in.viscosity_Pa_s * in.sliding_speed_m_s / (Ep * R); // eq. 21
  const double Qbar = in.load_N / (L * Ep * R);
  const double q = std::sqrt(Qbar / (2.0 * constants::pi));                          // eq. 25: q = p0 / E'
  const double H = 1.6 * std::pow(G, 0.6) * std::pow(U, 0.7) / std::pow(Qbar, 0.13); // eq. 27
  f.film_m = H * R;
  f.traction_integral = dowson_traction_integral(G, q);
  const double rolling = std::pow(G, -0.3) * std::pow(U, 0.7);
  f.traction_N = L * Ep * R * (-9.2 * rolling + V * f.traction_integral / H); // eq. 16
  f.rolling_force_N = L * Ep * R * 18.4 * (1.0 + c_n * gamma) * rolling;      // eq. 17
  return f;
}

} // namespace rbsim
