// The load of a Hertz contact in series with its EHL film (contact/film_series_contact, P1 eq. 1-2): the root of
// x = (Q/K)^(2/3) - h1 Q^-0.067 over approaches from a millimetre apart to a millimetre pressed, films and stiffnesses
// of ball-bearing contacts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rbsim/contact/film_series_contact.hpp"

using namespace rbsim;

namespace {

constexpr double n = 0.067;

std::vector<double> approaches() {
  std::vector<double> x = {0.0};
  for (double a = 1e-12; a < 2e-3; a *= 10.0) {
    x.push_back(a);
    x.push_back(-a);
    x.push_back(3.0 * a);
    x.push_back(-3.0 * a);
  }
  std::sort(x.begin(), x.end());
  return x;
}

} // namespace

// The returned load solves the series equation to the round-off of its terms, increases with the approach, and its
// stiffness is the derivative of the load. Among the points: x = -1.0e-9 m with h1 = 2.1e-6 m, where the former
// Newton iteration (started at the film asymptote, 60 iterations) returned 4.3e10 N instead of ~30 N.
TEST(FilmSeriesContact, SolvesTheSeriesEquationEverywhere) {
  int points = 0;
  for (double K : {3e9, 1e10, 3e10})
    for (double film1 : {1e-7, 2.145773e-6, 2e-5}) {
      double previous = 0.0;
      for (double x : approaches()) {
        const FilmSeriesContact c = film_series_contact(K, film1, n, x);
        ASSERT_TRUE(std::isfinite(c.load_N) && c.load_N > 0.0) << K << " " << film1 << " " << x;
        const double hertz = std::pow(c.load_N / K, 2.0 / 3.0), film = film1 * std::pow(c.load_N, -n);
        EXPECT_LE(std::abs(hertz - film - x), 1e-10 * (hertz + film)) << K << " " << film1 << " " << x;
        EXPECT_GT(c.load_N, previous) << K << " " << film1 << " " << x;
        previous = c.load_N;
        const double dx = 1e-6 * (hertz + film);
        const double slope =
            (film_series_contact(K, film1, n, x + dx).load_N - film_series_contact(K, film1, n, x - dx).load_N) /
            (2.0 * dx);
        EXPECT_NEAR(c.stiffness_N_per_m / slope, 1.0, 1e-5) << K << " " << film1 << " " << x;
        ++points;
      }
    }
  EXPECT_EQ(points, 9 * 41);
}

// Pressed far beyond the film the contact is Hertz's (the film adds its thickness to the approach), far apart it is
// the film's alone.
TEST(FilmSeriesContact, TendsToHertzAndToTheFilmAlone) {
  const double K = 1e10, film1 = 2e-6;
  const double x = 1e-4;
  const FilmSeriesContact pressed = film_series_contact(K, film1, n, x);
  EXPECT_NEAR(pressed.load_N / (K * std::pow(x, 1.5)), 1.0, 0.05);
  const FilmSeriesContact apart = film_series_contact(K, film1, n, -1e-3);
  EXPECT_NEAR(film1 * std::pow(apart.load_N, -n) / 1e-3, 1.0, 1e-6);
}
