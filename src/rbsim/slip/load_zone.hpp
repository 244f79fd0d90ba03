#pragma once
// Roller loads over the orbit of a radially loaded cylindrical roller bearing for the slip model
// (docs/theory/slip.md): P3's closed form (eq. 6-11) or rbsim's sliced quasi-static model.
#include <vector>

namespace rbsim {

/// P3 eq. 6-11: Stribeck's Q* = 5 F_R / Z, delta_R = (Q*/K)^(9/10) with K = 8.06e4 L^(8/9) (N, mm),
/// epsilon = (1 - P_d / (2 (delta_R + P_d/2))) / 2, load zone half-angle phi = acos(P_d / (2 (delta_R + P_d/2))),
/// Q(psi) = Q* [1 - (1 - cos psi) / (2 epsilon)]^(10/9) for |psi| < phi.
struct P3LoadZone {
  double max_load_N = 0.0;                            ///< Q*
  double half_angle_rad = 0.0;                        ///< phi
  double epsilon = 0.0;                               ///< load distribution factor
  double max_deflection_m = 0.0;                      ///< delta_R
  [[nodiscard]] double load_at(double psi_rad) const; ///< psi from the load-zone centre
};

P3LoadZone p3_load_zone(double radial_load_N, int rollers, double roller_length_m, double diametral_clearance_m);

/// The same shape with the maximum load that balances the applied load: Z Q* J_r(epsilon) = F_R, J_r the orbit average
/// of Q(psi)/Q* cos(psi) (Harris's radial integral), solved for the maximum deflection. P3's Q* = 5 F_R/Z is Stribeck's
/// approximation for zero clearance; with clearance it does not carry F_R (an NU 2210 with 30 um at 500 N: 167 N).
P3LoadZone balanced_load_zone(double radial_load_N, int rollers, double roller_length_m, double diametral_clearance_m);

/// Inner-raceway roller loads on a periodic azimuth grid (from the load-zone centre), linearly interpolated from
/// rbsim's sliced quasi-static solutions with the roller set rotated to `positions` offsets.
struct OrbitLoadTable {
  std::vector<double> azimuth_rad; ///< ascending in [-pi, pi)
  std::vector<double> load_N;
  double half_angle_rad = 0.0;
  [[nodiscard]] double load_at(double psi_rad) const;
};

} // namespace rbsim
