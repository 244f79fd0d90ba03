#pragma once
// Centrifugal radial expansion of a rotating ring, free annular disc in plane stress (Timoshenko & Goodier,
// Theory of Elasticity, sec. 32): at either boundary radius r, with the other boundary radius r_other,
//   u(r) = rho omega^2 r / (4 E) [ (1 - nu) r^2 + (3 + nu) r_other^2 ].
// P2 uses this "extended model" for the rotating inner ring of spindle bearings (docs/theory/ring_expansion.md).
#include "rbsim/geometry/bearing_geometry.hpp"
#include "rbsim/materials/material.hpp"

namespace rbsim {

inline double centrifugal_ring_expansion_m(const Material& m, double omega_rad_s, double r_m, double r_other_m) {
  const double nu = m.poisson_ratio;
  return m.density_kg_per_m3 * omega_rad_s * omega_rad_s * r_m / (4.0 * m.youngs_modulus_Pa) *
         ((1.0 - nu) * r_m * r_m + (3.0 + nu) * r_other_m * r_other_m);
}

struct RingExpansions {
  double inner_m = 0.0; ///< outward displacement of the inner raceway (closes clearance)
  double outer_m = 0.0; ///< outward displacement of the outer raceway (opens clearance)
};

/// Expansion of both raceways at the given ring speeds; a ring whose bore / outside diameter is not given, or
/// `enabled = false`, does not expand.
inline RingExpansions ring_expansions(const BearingGeometry& g, double inner_speed_rad_s, double outer_speed_rad_s,
                                      bool enabled) {
  RingExpansions e;
  if (enabled && g.inner_ring_bore_m > 0.0)
    e.inner_m = centrifugal_ring_expansion_m(g.ring_material, inner_speed_rad_s, 0.5 * g.inner_raceway_diameter_m(),
                                             0.5 * g.inner_ring_bore_m);
  if (enabled && g.outer_ring_diameter_m > 0.0)
    e.outer_m = centrifugal_ring_expansion_m(g.ring_material, outer_speed_rad_s, 0.5 * g.outer_raceway_diameter_m(),
                                             0.5 * g.outer_ring_diameter_m);
  return e;
}

} // namespace rbsim
