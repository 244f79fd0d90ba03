#pragma once
// Basic static load rating C0 by its ISO 76 definition (docs/theory/losses.md): the radial load that produces the
// static contact stress limit at the most heavily loaded contact, 4.2 GPa for balls (with ISO 76's load
// distribution Q_max = 5 F_r / (Z cos alpha)) and, for rollers, ISO 76's closed form
// C0 = 44 (1 - D cos(alpha)/d_m) Z L D cos(alpha) (N, mm) that corresponds to 4.0 GPa.
#include "rbsim/contact/hertz_point.hpp"
#include "rbsim/geometry/bearing_geometry.hpp"

namespace rbsim {

double static_load_rating_N(const BearingGeometry& g, HertzMethod method = HertzMethod::exact);

} // namespace rbsim
