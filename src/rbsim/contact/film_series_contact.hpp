#pragma once
// A Hertz point contact in series with its EHL film (P1 eq. 1-2, docs/theory/ball_dynamics.md): the approach x of
// the bodies' curvature centres is the Hertz deflection less the central film, x = (Q/K)^(2/3) - h(Q) with
// h = h_1 Q^-n (P1 eq. 3, n = 0.067). Under a film every x has a load Q > 0: far apart, the film alone; pressed
// together, Hertz.
namespace rbsim {

struct FilmSeriesContact {
  double load_N = 0.0;
  double stiffness_N_per_m = 0.0; ///< dQ/dx = 1/(1/K_l + 1/K_w) (P1 eq. 2), K_l = dQ/d(delta_H), K_w = Q/(n h)
};

/// Q(x) for Q = K delta^1.5 (K in N/m^1.5), the film h = film_at_1N_m Q^-load_exponent (film_at_1N_m > 0,
/// load_exponent > 0), to 1e-12 in ln Q.
FilmSeriesContact film_series_contact(double K, double film_at_1N_m, double load_exponent, double approach_m);

} // namespace rbsim
