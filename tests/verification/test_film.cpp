#include <gtest/gtest.h>

#include <cmath>

#include "rbsim/ehl/film.hpp"

using namespace rbsim;

namespace {
FilmInputs sample() {
  FilmInputs in;
  in.entrainment_speed_m_per_s = 10.0;
  in.viscosity_Pa_s = 0.01;
  in.pressure_viscosity_per_Pa = 2e-8;
  in.reduced_modulus_Pa = 2.28e11;
  in.Rx_m = 0.005;
  in.load_N = 1000.0;
  in.ellipticity = 8.0;
  in.length_m = 0.01;
  in.half_width_m = 2e-4;
  return in;
}
} // namespace

TEST(Film, HamrockDowsonScalesWithItsExponents) {
  FilmInputs a = sample(), b = sample();
  b.entrainment_speed_m_per_s *= 2.0;
  const FilmOptions o;
  EXPECT_NEAR(point_contact_film(b, o).central_m / point_contact_film(a, o).central_m, std::pow(2.0, 0.67), 1e-12);
  EXPECT_NEAR(point_contact_film(b, o).minimum_m / point_contact_film(a, o).minimum_m, std::pow(2.0, 0.68), 1e-12);
  b = sample();
  b.load_N *= 2.0;
  EXPECT_NEAR(point_contact_film(b, o).central_m / point_contact_film(a, o).central_m, std::pow(2.0, -0.067), 1e-12);
}

TEST(Film, DowsonHigginsonIsP0Equation22) {
  const FilmInputs in = sample();
  FilmOptions o;
  o.line_formula = LineFilmFormula::dowson_higginson;
  const double w = in.load_N;
  const double h = 2.65 * std::pow(in.pressure_viscosity_per_Pa, 0.54) *
                   std::pow(in.viscosity_Pa_s * in.entrainment_speed_m_per_s, 0.7) * std::pow(in.Rx_m, 0.43) *
                   std::pow(in.length_m, 0.13) / (std::pow(in.reduced_modulus_Pa, 0.03) * std::pow(w, 0.13));
  const FilmResult f = line_contact_film(in, o);
  EXPECT_NEAR(f.minimum_m / h, 1.0, 1e-12);
  EXPECT_NEAR(f.central_m / f.minimum_m, 4.0 / 3.0, 1e-12); // P0 eq. 24
}

TEST(Film, CorrectionsOnlyReduce) {
  FilmInputs in = sample();
  FilmOptions o;
  const double plain = point_contact_film(in, o).central_m;
  o.thermal = ThermalFilmCorrection::wilson_sheu;
  const FilmResult t = point_contact_film(in, o);
  EXPECT_LT(t.thermal_factor, 1.0);
  EXPECT_GT(t.thermal_factor, 0.0);
  EXPECT_NEAR(t.central_m, plain * t.thermal_factor, 1e-18);
  o.thermal = ThermalFilmCorrection::none;
  o.inlet_meniscus_ratio = 1.5;
  const FilmResult s = point_contact_film(in, o);
  EXPECT_LT(s.starvation_factor, 1.0);
  o.inlet_meniscus_ratio = 1e6;
  EXPECT_DOUBLE_EQ(point_contact_film(in, o).starvation_factor, 1.0);
}

TEST(Film, StiffnessAndConductance) {
  EXPECT_NEAR(film_stiffness_N_per_m(1000.0, 1e-6, 0.067), 1000.0 / (0.067e-6), 1e-3);
  EXPECT_NEAR(series_stiffness(2.0, 2.0), 1.0, 1e-15);
  EXPECT_NEAR(film_conductance_W_per_m2K(0.13, 1e-6), 1.3e5, 1e-9);
  EXPECT_NEAR(film_parameter(0.5e-6, 0.3e-6, 0.4e-6), 1.0, 1e-12);
}
