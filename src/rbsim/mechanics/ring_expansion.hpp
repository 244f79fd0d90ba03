#pragma once
// Centrifugal radial expansion of a rotating ring, free annular disc in plane stress (Timoshenko & Goodier,
// Theory of Elasticity, sec. 32): at either boundary radius r, with the other boundary radius r_other,
//   u(r) = rho omega^2 r / (4 E) [ (1 - nu) r^2 + (3 + nu) r_other^2 ].
// P2 uses this "extended model" for the rotating inner ring of spindle bearings (docs/theory/ring_expansion.md).
#include "rbsim/materials/material.hpp"

namespace rbsim {

inline double centrifugal_ring_expansion_m(const Material& m, double omega_rad_s, double r_m, double r_other_m) {
  const double nu = m.poisson_ratio;
  return m.density_kg_per_m3 * omega_rad_s * omega_rad_s * r_m / (4.0 * m.youngs_modulus_Pa) *
         ((1.0 - nu) * r_m * r_m + (3.0 + nu) * r_other_m * r_other_m);
}

} // namespace rbsim
