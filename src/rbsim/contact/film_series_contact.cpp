#include "rbsim/contact/film_series_contact.hpp"

#include <algorithm>
#include <cmath>

namespace rbsim {

FilmSeriesContact film_series_contact(double K, double film1, double n, double x) {
  // In q = ln Q, g(q) = H(q) - F(q) - x with H = (Q/K)^(2/3) convex and F = film1 Q^-n, -F concave: g increases,
  // but Newton alone can crawl (from a start at the film asymptote for x just below 0 it moved 1.5 per iteration
  // from q = 114 and stopped after its 60 iterations at Q = 4e10 N: P1 condition 1). So the root is bracketed and
  // Newton is kept inside the bracket. At q_equal H = F (g = -x);
  //   x <= 0: q <= q_equal, q <= the film asymptote F(q) = -x, and F(q) = H(q) - x <= H(hi) - x bounds q below;
  //   x > 0: q >= q_equal, q >= the Hertz asymptote H(q) = x, and H(q) = x + F(q) <= x + F(lo) bounds q above.
  const double lnK = std::log(K), lnF = std::log(film1);
  const auto hertz_of = [&](double q) { return std::exp((2.0 / 3.0) * (q - lnK)); };
  const auto film_of = [&](double q) { return film1 * std::exp(-n * q); };
  const double q_equal = (lnF + (2.0 / 3.0) * lnK) / (2.0 / 3.0 + n);
  double lo = 0.0, hi = 0.0;
  if (x <= 0.0) {
    hi = x < 0.0 ? std::min(q_equal, (lnF - std::log(-x)) / n) : q_equal;
    lo = (lnF - std::log(hertz_of(hi) - x)) / n;
  } else {
    lo = std::max(q_equal, lnK + 1.5 * std::log(x));
    hi = lnK + 1.5 * std::log(x + film_of(lo));
  }
  double q = 0.5 * (lo + hi);
  for (int it = 0; it < 100 && hi - lo > 1e-12; ++it) {
    const double hertz = hertz_of(q), film = film_of(q);
    const double g = hertz - film - x;
    if (g > 0.0)
      hi = q;
    else
      lo = q;
    double next = q - g / ((2.0 / 3.0) * hertz + n * film);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi); // Newton left the bracket: bisect
    const double step = std::abs(next - q);
    q = next;
    if (step < 1e-12) break;
  }
  FilmSeriesContact c;
  c.load_N = std::exp(q);
  c.stiffness_N_per_m = c.load_N / ((2.0 / 3.0) * hertz_of(q) + n * film_of(q));
  return c;
}

} // namespace rbsim
