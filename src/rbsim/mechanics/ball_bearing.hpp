#pragma once
// Quasi-static ball bearing model: 5-DOF inner ring (plus the preload offset of a spring-preloaded pair), each
// ball in Jones-Harris equilibrium with centrifugal force and gyroscopic moment (docs/theory/quasi_static_ball.md).
#include "rbsim/mechanics/quasi_static.hpp"

namespace rbsim {

/// A pair's rigid preload given as a force: the axial interference of the rows that gives that force at rest.
double rigid_preload_displacement_m(const BearingGeometry& g, double temperature_K, const QuasiStaticOptions& o);

QuasiStaticResult solve_ball_bearing(const BearingGeometry& g, const Lubricant& lub, const OperatingPoint& op,
                                     const QuasiStaticOptions& options);

} // namespace rbsim
