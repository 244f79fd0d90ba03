#include "rbsim/ehl/film.hpp"

#include <cmath>

namespace rbsim {

namespace {
// Wilson & Sheu (1983) inlet-shear heating reduction, pure rolling: phi_T = 3.94 / (3.94 + L^0.62),
// L = beta eta0 u^2 / k_oil (thermal loading number).
double thermal_factor(const FilmInputs& in, const FilmOptions& o) {
  if (o.thermal == ThermalFilmCorrection::none) return 1.0;
  const double u = in.entrainment_speed_m_per_s;
  const double L = in.temperature_viscosity_per_K * in.viscosity_Pa_s * u * u / in.thermal_conductivity_W_per_mK;
  return 3.94 / (3.94 + std::pow(L, 0.62));
}

// Hamrock & Dowson (1977, Part IV) starvation: phi_s = ((m - 1)/(m* - 1))^0.29 for m < m*,
// m* = 1 + 3.06 ((Rx/b)^2 Hc)^0.58 (central).
double starvation_factor(const FilmInputs& in, const FilmOptions& o, double H_central) {
  if (o.inlet_meniscus_ratio <= 0.0 || in.half_width_m <= 0.0) return 1.0;
  const double ratio = in.Rx_m / in.half_width_m;
  const double m_critical = 1.0 + 3.06 * std::pow(ratio * ratio * H_central, 0.58);
  const double m = o.inlet_meniscus_ratio;
  if (m >= m_critical) return 1.0;
  if (m <= 1.0) return 0.0;
  return std::pow((m - 1.0) / (m_critical - 1.0), 0.29);
}
/// Dimensional central and minimum film from H_c, H_min with the thermal and starvation factors applied.
FilmResult corrected_film(const FilmInputs& in, const FilmOptions& o, double Hc, double Hm) {
  FilmResult r;
  r.thermal_factor = thermal_factor(in, o);
  r.starvation_factor = starvation_factor(in, o, Hc);
  const double f = r.thermal_factor * r.starvation_factor;
  r.central_m = Hc * in.Rx_m * f;
  r.minimum_m = Hm * in.Rx_m * f;
  return r;
}
} // namespace

FilmResult point_contact_film(const FilmInputs& in, const FilmOptions& o) {
  FilmResult r;
  if (in.load_N <= 0.0 || in.entrainment_speed_m_per_s <= 0.0) return r;
  const double U = in.viscosity_Pa_s * in.entrainment_speed_m_per_s / (in.reduced_modulus_Pa * in.Rx_m);
  const double G = in.pressure_viscosity_per_Pa * in.reduced_modulus_Pa;
  const double W = in.load_N / (in.reduced_modulus_Pa * in.Rx_m * in.Rx_m);
  const double k = in.ellipticity;
  const double Hc =
      2.69 * std::pow(U, 0.67) * std::pow(G, 0.53) * std::pow(W, -0.067) * (1.0 - 0.61 * std::exp(-0.73 * k));
  const double Hm = 3.63 * std::pow(U, 0.68) * std::pow(G, 0.49) * std::pow(W, -0.073) * (1.0 - std::exp(-0.68 * k));
  return corrected_film(in, o, Hc, Hm);
}

FilmResult line_contact_film(const FilmInputs& in, const FilmOptions& o) {
  FilmResult r;
  if (in.load_N <= 0.0 || in.entrainment_speed_m_per_s <= 0.0 || in.length_m <= 0.0) return r;
  const double U = in.viscosity_Pa_s * in.entrainment_speed_m_per_s / (in.reduced_modulus_Pa * in.Rx_m);
  const double G = in.pressure_viscosity_per_Pa * in.reduced_modulus_Pa;
  const double W = in.load_N / (in.length_m * in.reduced_modulus_Pa * in.Rx_m); // load per length / (E' R)
  double Hc = 0.0, Hm = 0.0;
  switch (o.line_formula) {
  case LineFilmFormula::dowson_higginson:
    // P0 eq. 22-23 (Dowson & Higginson 1977 form): Hmin = 2.65 U^0.7 G^0.54 W^-0.13; P0 eq. 24: H0 = 4/3 Hmin.
    Hm = 2.65 * std::pow(U, 0.7) * std::pow(G, 0.54) * std::pow(W, -0.13);
    Hc = 4.0 / 3.0 * Hm;
    break;
  case LineFilmFormula::dowson_toyoda:
    // Dowson & Toyoda (1979): Hc = 3.06 U^0.69 G^0.56 W^-0.10; minimum as Dowson-Higginson.
    Hc = 3.06 * std::pow(U, 0.69) * std::pow(G, 0.56) * std::pow(W, -0.10);
    Hm = 2.65 * std::pow(U, 0.7) * std::pow(G, 0.54) * std::pow(W, -0.13);
    break;
  case LineFilmFormula::dowson_higginson_1961:
    // P3 eq. 27: H = 1.6 G^0.6 U^0.7 / W^0.13 (minimum film, original Dowson-Higginson).
    Hm = 1.6 * std::pow(U, 0.7) * std::pow(G, 0.6) * std::pow(W, -0.13);
    Hc = 4.0 / 3.0 * Hm;
    break;
  }
  return corrected_film(in, o, Hc, Hm);
}

double film_parameter(double h, double r1, double r2) {
  const double rq = std::sqrt(r1 * r1 + r2 * r2);
  return rq > 0.0 ? h / rq : 0.0;
}

double film_stiffness_N_per_m(double Q, double h, double exponent) {
  if (h <= 0.0 || Q <= 0.0) return 0.0;
  return Q / (std::abs(exponent) * h);
}

double series_stiffness(double Kl, double Kw) {
  if (Kl <= 0.0 || Kw <= 0.0) return 0.0;
  return Kl * Kw / (Kl + Kw);
}

double film_conductance_W_per_m2K(double k_oil, double h) { return h > 0.0 ? k_oil / h : 0.0; }

} // namespace rbsim
