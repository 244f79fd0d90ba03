#pragma once
// Quasi-static cylindrical roller / full-complement needle bearing: sliced line contacts (Palmgren), 4-DOF inner
// ring (radial and tilt), each roller in radial equilibrium with its centrifugal force
// (docs/theory/quasi_static_roller.md).
#include "rbsim/mechanics/quasi_static.hpp"

namespace rbsim {

QuasiStaticResult solve_roller_bearing(const BearingGeometry& g, const Lubricant& lub, const OperatingPoint& op,
                                       const QuasiStaticOptions& options);

} // namespace rbsim
