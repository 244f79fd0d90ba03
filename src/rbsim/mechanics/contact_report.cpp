#include "rbsim/mechanics/contact_report.hpp"

#include <algorithm>
#include <cmath>

#include "rbsim/contact/hertz_line.hpp"

namespace rbsim {

LubricationState lubrication_state(const Lubricant& lub, double T_K) {
  LubricationState s;
  s.viscosity_Pa_s = lub.dynamic_viscosity_Pa_s(T_K);
  s.pressure_viscosity_per_Pa = lub.pressure_viscosity_per_Pa(T_K);
  s.thermal_conductivity_W_per_mK = lub.thermal_conductivity_W_per_mK;
  s.temperature_viscosity_per_K = lub.temperature_viscosity_coefficient_per_K(T_K);
  return s;
}

namespace {
FilmInputs film_inputs(const LubricationState& lub, double Ep, double Rx, double load, double u) {
  FilmInputs in;
  in.entrainment_speed_m_per_s = u;
  in.viscosity_Pa_s = lub.viscosity_Pa_s;
  in.pressure_viscosity_per_Pa = lub.pressure_viscosity_per_Pa;
  in.reduced_modulus_Pa = Ep;
  in.Rx_m = Rx;
  in.load_N = load;
  in.thermal_conductivity_W_per_mK = lub.thermal_conductivity_W_per_mK;
  in.temperature_viscosity_per_K = lub.temperature_viscosity_per_K;
  return in;
}
/// Film, Lambda, film stiffness (h ~ Q^-exponent) and film conductance into the report.
void store_film(const FilmResult& f, double load, double load_exponent, double rq1, double rq2,
                const LubricationState& lub, ContactReport& c) {
  c.film_central_m = f.central_m;
  c.film_min_m = f.minimum_m;
  c.lambda = film_parameter(f.minimum_m, rq1, rq2);
  c.film_stiffness_N_per_m = film_stiffness_N_per_m(load, f.central_m, load_exponent);
  c.film_conductance_W_per_m2K = film_conductance_W_per_m2K(lub.thermal_conductivity_W_per_mK, f.central_m);
}
} // namespace

ContactReport report_point_contact(double Q, double angle, double Rx, double Ry, double Ep, double u, double rq1,
                                   double rq2, const LubricationState& lub, const QuasiStaticOptions& o) {
  ContactReport c;
  c.contact_angle_rad = angle;
  c.entrainment_speed_m_s = u;
  if (Q <= 0.0) return c;
  c.loaded = true;
  c.load_N = Q;
  const HertzPointConstants hc = hertz_point_constants(Rx, Ry, o.hertz);
  const HertzPointResult h = hertz_point(Q, hc, Ep);
  c.max_pressure_Pa = h.max_pressure_Pa;
  c.half_width_m = h.semi_minor_m;
  c.half_length_m = h.semi_major_m;
  c.approach_m = h.approach_m;
  FilmInputs in = film_inputs(lub, Ep, Rx, Q, u);
  in.ellipticity = hc.ellipticity;
  in.half_width_m = h.semi_minor_m;
  store_film(point_contact_film(in, o.film), Q, 0.067, rq1, rq2, lub, c);
  return c;
}

ContactReport report_line_contact(const double* q, int n, double ls, double Rx, double Ep, double u, double rq1,
                                  double rq2, const LubricationState& lub, const QuasiStaticOptions& o) {
  ContactReport c;
  c.entrainment_speed_m_s = u;
  double total = 0.0, qmax = 0.0;
  int loaded = 0;
  for (int k = 0; k < n; ++k) {
    total += q[k];
    qmax = std::max(qmax, q[k]);
    if (q[k] > 0.0) ++loaded;
  }
  if (total <= 0.0) return c;
  c.loaded = true;
  c.load_N = total;
  const HertzLineResult h = hertz_line(qmax / ls, Rx, Ep);
  c.max_pressure_Pa = h.max_pressure_Pa;
  c.half_width_m = h.half_width_m;
  c.half_length_m = 0.5 * loaded * ls;
  c.approach_m = lamina_approach(qmax, n * ls, n, Ep);
  // Film over the loaded length with the mean load per length (film depends weakly on load: W^-0.13).
  FilmInputs in = film_inputs(lub, Ep, Rx, total, u);
  in.length_m = loaded * ls;
  in.half_width_m = h.half_width_m;
  store_film(line_contact_film(in, o.film), total, 0.13, rq1, rq2, lub, c);
  return c;
}

} // namespace rbsim
