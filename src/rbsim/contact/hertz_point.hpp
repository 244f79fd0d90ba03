#pragma once
// Hertz point (elliptical) contact of two elastic bodies (docs/theory/hertz.md).
// x is the rolling direction; Rx, Ry are the effective radii of curvature in x and y (Hamrock's notation).
namespace rbsim {

enum class HertzMethod { exact, hamrock_brewe };

struct HertzPointConstants {
  double ellipticity = 1.0;        ///< k = a/b (a: semi-axis across the rolling direction)
  double elliptic_first = 0.0;     ///< complete elliptic integral of the first kind, F (Hamrock) = K(e)
  double elliptic_second = 0.0;    ///< second kind, E(e)
  double effective_radius_m = 0.0; ///< R, 1/R = 1/Rx + 1/Ry
};

struct HertzPointResult {
  double semi_major_m = 0.0; ///< a, across the rolling direction
  double semi_minor_m = 0.0; ///< b, in the rolling direction
  double max_pressure_Pa = 0.0;
  double approach_m = 0.0;          ///< mutual approach of distant points
  double stiffness_N_per_m15 = 0.0; ///< K in Q = K delta^1.5
};

/// Ellipticity and elliptic integrals for the curvature radii (Rx <= Ry expected; swapped internally otherwise).
HertzPointConstants hertz_point_constants(double Rx_m, double Ry_m, HertzMethod method);

/// Contact under load Q with reduced modulus E' = 2/((1-v1^2)/E1 + (1-v2^2)/E2).
HertzPointResult hertz_point(double Q_N, double Rx_m, double Ry_m, double reduced_modulus_Pa,
                             HertzMethod method = HertzMethod::exact);
HertzPointResult hertz_point(double Q_N, const HertzPointConstants& c, double reduced_modulus_Pa);

/// Load-deflection constant K (Q = K delta^1.5) for the curvature pair.
double hertz_point_stiffness(double Rx_m, double Ry_m, double reduced_modulus_Pa, HertzMethod method);

} // namespace rbsim
