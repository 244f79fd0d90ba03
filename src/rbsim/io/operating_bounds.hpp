#pragma once
// Operating points no bearing of the case's geometry can run at, refused before any computing (docs/case-file.md,
// "Bounds"): a speed factor n d_m beyond 10^7 mm/min (some three times the fastest hybrid spindle bearings), a
// static equivalent load beyond 10 C_0 (ISO 76: P_0 = C_0 gives 4.2 GPa on a ball contact, 10 C_0 about 9 GPa,
// past any bearing steel). Between C_0 and 10 C_0 the case runs with a warning giving s_0.
#include "rbsim/model/case.hpp"

namespace rbsim {

inline constexpr double max_speed_factor_mm_per_min = 1e7; ///< n d_m, rpm x mm
inline constexpr double max_static_load_ratio = 10.0;      ///< P_0 / C_0

/// Throws InputError naming operating.inner_ring_speed / outer_ring_speed / radial_load / axial_load; appends the
/// static-safety warning to c.input_warnings.
void check_operating_bounds(Case& c);

} // namespace rbsim
