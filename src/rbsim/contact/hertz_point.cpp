#include "rbsim/contact/hertz_point.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "rbsim/core/bracketed_root.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/elliptic.hpp"
#include "rbsim/core/errors.hpp"

namespace rbsim {

namespace {
// Curvature ratio Ry/Rx produced by the ellipticity k (Johnson, Contact Mechanics, eq. 4.39, with a/b = k):
//   Ry/Rx = (k^2 E(e) - K(e)) / (K(e) - E(e)),  e^2 = 1 - 1/k^2.
double curvature_ratio_of(double k) {
  const numerics::CompleteEllipticIntegrals ce = numerics::complete_elliptic_integrals(std::sqrt(1.0 - 1.0 / (k * k)));
  return (k * k * ce.second - ce.first) / (ce.first - ce.second);
}

/// The curvature ratio at u = ln k and its derivative d ratio / du, with the integrals they came from, from
/// dK/de = E/(e(1-e^2)) - K/e, dE/de = (E-K)/e and de/dk = 1/(k^3 e). NaN when k is within 1e-6 of 1 in e.
struct RatioAt {
  double ratio, slope, K, E, dK_du, dE_du;
};
RatioAt ratio_at(double u) {
  const double k = std::exp(u), e = std::sqrt(1.0 - 1.0 / (k * k));
  if (!(e > 1e-6)) return {std::nan(""), std::nan(""), 0.0, 0.0, 0.0, 0.0};
  const numerics::CompleteEllipticIntegrals ce = numerics::complete_elliptic_integrals(e);
  const double K = ce.first, E = ce.second;
  const double de_dk = 1.0 / (k * k * k * e);
  const double dK = (E / (e * (1.0 - e * e)) - K / e) * de_dk, dE = (E - K) / e * de_dk;
  const double N = k * k * E - K, Dn = K - E;
  const double dN = 2.0 * k * E + k * k * dE - dK, dDn = dK - dE;
  return {N / Dn, k * (dN * Dn - N * dDn) / (Dn * Dn), K, E, k * dK, k * dE};
}

/// Starting values of u = ln k over x = ln(Ry/Rx) in [0.05, 12] (ratios 1.05 to 1.6e5): the exact solution and its
/// slope du/dx at 120 nodes, interpolated by cubic Hermite polynomials (error ~1e-8), so that Newton needs two steps
/// instead of the Hamrock-Brewe estimate's four or five. Built once, on first use, by that Newton.
struct StartTable {
  static constexpr double x_min = 0.05, x_max = 12.0;
  static constexpr int intervals = 119;
  std::array<double, intervals + 1> u{}, slope{};
};

struct EllipticitySolution {
  double u, K, E; ///< NaN u: no convergence (the caller falls back to the bracketed search)
};

/// Newton on u = ln k for curvature_ratio_of(e^u) = ratio from guess_u: quadratic convergence. The integrals of the
/// solution come from the last iterate advanced along their derivatives (the step is below 1e-9: error ~1e-18),
/// not from a further evaluation.
EllipticitySolution ellipticity_by_newton(double ratio, double guess_u) {
  double u = guess_u;
  for (int it = 0; it < 12; ++it) {
    const RatioAt r = ratio_at(u);
    const double f = r.ratio - ratio;
    if (!(std::isfinite(f) && r.slope > 0.0)) break;
    const double du = std::clamp(-f / r.slope, -0.5, 0.5);
    u += du;
    // Quadratic convergence: the error after a step of 1e-9 is ~1e-18.
    if (std::abs(du) <= 1e-9 * std::max(1.0, std::abs(u))) return {u, r.K + r.dK_du * du, r.E + r.dE_du * du};
  }
  return {std::nan(""), 0.0, 0.0};
}

double hamrock_brewe_u(double ratio) { return std::log(std::max(1.0 + 1e-9, 1.0339 * std::pow(ratio, 0.6360))); }

const StartTable& start_table() {
  static const StartTable table = [] {
    StartTable t;
    const double dx = (StartTable::x_max - StartTable::x_min) / StartTable::intervals;
    for (int i = 0; i <= StartTable::intervals; ++i) {
      const double ratio = std::exp(StartTable::x_min + dx * i);
      const double u = ellipticity_by_newton(ratio, hamrock_brewe_u(ratio)).u;
      t.u[i] = u;
      t.slope[i] = ratio / ratio_at(u).slope; // du/dx = ratio / (d ratio / du)
    }
    return t;
  }();
  return table;
}

/// The start for Newton: the table's interpolant inside its range, Hamrock-Brewe outside (or if the table failed).
double start_u(double ratio) {
  const double x = std::log(ratio);
  if (!(x > StartTable::x_min && x < StartTable::x_max)) return hamrock_brewe_u(ratio);
  const StartTable& t = start_table();
  const double h = (StartTable::x_max - StartTable::x_min) / StartTable::intervals;
  const double s = (x - StartTable::x_min) / h;
  const int i = std::min(static_cast<int>(s), StartTable::intervals - 1);
  const double w = s - i, w2 = w * w, w3 = w2 * w;
  const double guess = (2 * w3 - 3 * w2 + 1) * t.u[i] + (w3 - 2 * w2 + w) * h * t.slope[i] +
                       (-2 * w3 + 3 * w2) * t.u[i + 1] + (w3 - w2) * h * t.slope[i + 1];
  return std::isfinite(guess) ? guess : hamrock_brewe_u(ratio);
}
} // namespace

HertzPointConstants hertz_point_constants(double Rx, double Ry, HertzMethod method) {
  if (!(Rx > 0.0 && Ry > 0.0)) throw ModelError("Hertz point contact needs positive curvature radii");
  if (Rx > Ry) std::swap(Rx, Ry);
  HertzPointConstants c;
  c.effective_radius_m = Rx * Ry / (Rx + Ry);
  const double ratio = Ry / Rx;
  if (method == HertzMethod::hamrock_brewe) {
    // Hamrock & Brewe (1983): k = 1.0339 (Ry/Rx)^0.636, E = 1.0003 + 0.5968 Rx/Ry, F = 1.5277 + 0.6023 ln(Ry/Rx)
    c.ellipticity = 1.0339 * std::pow(ratio, 0.6360);
    c.elliptic_second = 1.0003 + 0.5968 / ratio;
    c.elliptic_first = 1.5277 + 0.6023 * std::log(ratio);
    return c;
  }
  if (ratio < 1.0 + 1e-12) {
    c.ellipticity = 1.0;
    c.elliptic_first = c.elliptic_second = constants::pi / 2.0;
    return c;
  }
  // Solve curvature_ratio_of(k) = ratio for u = ln k; the map is monotonic. Newton from the tabulated start; if that
  // fails (ratios within 1e-6 of 1), Illinois false position on a bracket around the Hamrock-Brewe estimate.
  if (const EllipticitySolution n = ellipticity_by_newton(ratio, start_u(ratio)); std::isfinite(n.u)) {
    c.ellipticity = std::exp(n.u);
    c.elliptic_first = n.K;
    c.elliptic_second = n.E;
    return c;
  }
  const double guess = hamrock_brewe_u(ratio);
  double lo = std::max(1e-12, guess - 0.1), hi = guess + 0.1;
  const auto f = [&](double u) { return curvature_ratio_of(std::exp(u)) - ratio; };
  double flo = f(lo), fhi = f(hi);
  while (flo > 0.0) {
    lo = std::max(1e-12, lo * 0.5);
    flo = f(lo);
    if (lo <= 1e-12) break;
  }
  while (fhi < 0.0) {
    hi += 0.5;
    fhi = f(hi);
  }
  c.ellipticity = std::exp(numerics::illinois_root(f, lo, hi, flo, fhi, 1e-15 * std::max(1.0, hi), 1e-14 * ratio));
  const numerics::CompleteEllipticIntegrals ce =
      numerics::complete_elliptic_integrals(std::sqrt(1.0 - 1.0 / (c.ellipticity * c.ellipticity)));
  c.elliptic_first = ce.first;
  c.elliptic_second = ce.second;
  return c;
}

HertzPointResult hertz_point(double Q, const HertzPointConstants& c, double Ep) {
  HertzPointResult r;
  if (Q <= 0.0) return r;
  const double k = c.ellipticity, E = c.elliptic_second, F = c.elliptic_first, R = c.effective_radius_m;
  // Hamrock, Fundamentals of Fluid Film Lubrication (1994), eqs. 3.25-3.27 (a, b, delta).
  r.semi_major_m = std::cbrt(6.0 * k * k * E * Q * R / (constants::pi * Ep));
  r.semi_minor_m = std::cbrt(6.0 * E * Q * R / (constants::pi * k * Ep));
  const double w = Q / (constants::pi * k * Ep);
  r.approach_m = F * std::cbrt(9.0 / (2.0 * E * R) * w * w);
  r.max_pressure_Pa = 3.0 * Q / (2.0 * constants::pi * r.semi_major_m * r.semi_minor_m);
  r.stiffness_N_per_m15 = Q / std::pow(r.approach_m, 1.5);
  return r;
}

HertzPointResult hertz_point(double Q, double Rx, double Ry, double Ep, HertzMethod method) {
  return hertz_point(Q, hertz_point_constants(Rx, Ry, method), Ep);
}

double hertz_point_stiffness(double Rx, double Ry, double Ep, HertzMethod method) {
  return hertz_point(1.0, hertz_point_constants(Rx, Ry, method), Ep).stiffness_N_per_m15;
}

} // namespace rbsim
