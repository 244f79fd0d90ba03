#pragma once
// EHL film thickness of point and line contacts, corrections, film parameter, stiffness and conductance
// (docs/theory/ehl.md). Inputs SI; U, G, W are the usual dimensionless groups.
namespace rbsim {

enum class LineFilmFormula { dowson_higginson, dowson_toyoda, dowson_higginson_1961 };
enum class ThermalFilmCorrection { none, wilson_sheu };

struct FilmOptions {
  LineFilmFormula line_formula = LineFilmFormula::dowson_higginson;
  ThermalFilmCorrection thermal = ThermalFilmCorrection::none;
  /// Starvation (Hamrock-Dowson): inlet meniscus distance over b; 0 = fully flooded.
  double inlet_meniscus_ratio = 0.0;
};

struct FilmInputs {
  double entrainment_speed_m_per_s = 0.0;      ///< u = (u1 + u2)/2
  double viscosity_Pa_s = 0.0;                 ///< eta_0 at inlet temperature
  double pressure_viscosity_per_Pa = 0.0;      ///< alpha
  double reduced_modulus_Pa = 0.0;             ///< E'
  double Rx_m = 0.0;                           ///< effective radius in the rolling direction
  double load_N = 0.0;                         ///< contact load (point) or slice load (line)
  double ellipticity = 1.0;                    ///< point contact k = a/b
  double length_m = 0.0;                       ///< line contact: length carrying load_N
  double half_width_m = 0.0;                   ///< Hertz semi-axis in the rolling direction (starvation)
  double thermal_conductivity_W_per_mK = 0.13; ///< oil, thermal correction
  double temperature_viscosity_per_K = 0.03;   ///< beta = -dln(eta)/dT, thermal correction
};

struct FilmResult {
  double central_m = 0.0;
  double minimum_m = 0.0;
  double thermal_factor = 1.0;
  double starvation_factor = 1.0;
};

/// Hamrock-Dowson (1977) point contact: Hc = 2.69 U^0.67 G^0.53 W^-0.067 (1 - 0.61 e^-0.73k),
/// Hmin = 3.63 U^0.68 G^0.49 W^-0.073 (1 - e^-0.68k).
FilmResult point_contact_film(const FilmInputs& in, const FilmOptions& options);
/// Line contact by the chosen formula (P0 eq. 22-24, Dowson-Toyoda 1979, P3 eq. 27).
FilmResult line_contact_film(const FilmInputs& in, const FilmOptions& options);

/// Film parameter Lambda = h / sqrt(Rq1^2 + Rq2^2).
double film_parameter(double film_m, double roughness1_m, double roughness2_m);

/// Film stiffness K_w = dQ/dh (P1 eq. 3-6) for h ~ Q^exponent (point central: -0.067): K_w = Q / (|exponent| h).
double film_stiffness_N_per_m(double load_N, double film_m, double load_exponent);
/// Series stiffness of the Hertz contact and the film (P1 eq. 2): K = K_l K_w / (K_l + K_w).
double series_stiffness(double contact_stiffness, double film_stiffness);
/// Film conductance per unit area across the contact (P0 eq. 21): alpha2 = k_oil / h.
double film_conductance_W_per_m2K(double oil_conductivity_W_per_mK, double film_m);

} // namespace rbsim
