#pragma once
// Dynamic (ISO 281 sec. 5.2, 6.2, Table 4) and static (ISO 76 sec. 5.2, 6.2, Table 3) equivalent radial loads.
#include "rbsim/geometry/bearing_geometry.hpp"
#include "rbsim/life/ratings.hpp"

namespace rbsim {

struct EquivalentLoad {
  double P_N = 0.0; ///< P = X F_r + Y F_a
  double X = 1.0, Y = 0.0, e = 0.0;
};

/// Dynamic equivalent radial load of the bearing (a pair as one double-row bearing, a tandem pair as one row
/// carrying half) under the external loads F_r, F_a.
EquivalentLoad dynamic_equivalent_load(const BearingGeometry& g, const BasicRatings& r, double Fr_N, double Fa_N);

/// Static equivalent radial load P_0 = max(F_r, X_0 F_r + Y_0 F_a).
double static_equivalent_load(const BearingGeometry& g, const BasicRatings& r, double Fr_N, double Fa_N);

/// The same for one row of `type` at contact angle `alpha_rad` (ISO 76 Table 3's single-row factors; rollers: F_r).
/// Also Palmgren's load term takes its static equivalent load from here (losses/whole_bearing.cpp).
double single_row_static_equivalent_load(BearingType type, double alpha_rad, double Fr_N, double Fa_N);

} // namespace rbsim
