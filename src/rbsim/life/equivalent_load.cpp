#include "rbsim/life/equivalent_load.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rbsim/core/constants.hpp"
#include "rbsim/life/iso_tables.hpp"

namespace rbsim {

namespace {
/// Pairs mounted back-to-back or face-to-face act as one double-row bearing (ISO 281 sec. 5.1.3); tandem pairs share
/// the load as two single rows; the split inner ring (four-point contact) bearing takes the double-row factors.
bool double_row(const BearingGeometry& g) {
  return g.type == BearingType::split_inner_ring_ball || g.arrangement == Arrangement::back_to_back ||
         g.arrangement == Arrangement::face_to_face;
}
} // namespace

EquivalentLoad dynamic_equivalent_load(const BearingGeometry& g, const BasicRatings& r, double Fr, double Fa) {
  Fr = std::abs(Fr), Fa = std::abs(Fa);
  EquivalentLoad q;
  if (!is_ball(g.type)) { // radial roller bearings with alpha = 0 carry no axial load in this rating
    q.P_N = Fr;
    return q;
  }
  const bool dbl = double_row(g);
  // The axial-load ratio the tables use: f_0 F_a / C_0r (deep groove), i f_0 F_a / C_0r (15 deg angular contact).
  // A tandem pair's tables are those of one row, which carries half the load.
  const double share = g.arrangement == Arrangement::tandem ? 0.5 : 1.0;
  const double C0_row = r.C0_N / g.rows();
  const double ratio = Fr + Fa > 0.0 ? Fa / std::max(Fr, 1e-300) : 0.0;
  if (g.type == BearingType::deep_groove_ball) {
    const double x = r.f0 * Fa * share / C0_row;
    q.e = iso_tables::interpolate("xy_deep_groove", "f0_Fa_C0", "e", x);
    if (ratio > q.e) {
      q.X = iso_tables::number("xy_deep_groove.X");
      q.Y = iso_tables::interpolate("xy_deep_groove", "f0_Fa_C0", "Y", x);
    }
  } else {
    const double deg = r.alpha_rad * 180.0 / constants::pi;
    // Below 20 deg the 15 deg row's load-dependent factors (ISO 281 also tabulates 5 and 10 deg, not kept here);
    // 15-20 deg: linear between the two rows, as ISO 281 allows for intermediate angles.
    const double x = (dbl ? 2.0 : 1.0) * r.f0 * Fa * share / C0_row;
    const auto at15 = [&](const char* key) { return iso_tables::interpolate("xy_angular_15", "f0_Fa_C0", key, x); };
    const auto at = [&](const char* key, double a) {
      return iso_tables::interpolate("xy_angular", "alpha_deg", key, a);
    };
    const double w = std::clamp((deg - 15.0) / 5.0, 0.0, 1.0); // weight of the 20 deg row
    const double a = std::max(deg, 20.0);
    const auto blend = [&](double v15, double v) { return deg >= 20.0 ? v : (1.0 - w) * v15 + w * v; };
    q.e = blend(at15("e"), at("e", a));
    if (dbl) {
      if (ratio <= q.e) {
        q.X = 1.0;
        q.Y = blend(at15("Y1_double"), at("Y1_double", a));
      } else {
        q.X = blend(iso_tables::number("xy_angular_15.X2_double"), at("X2_double", a));
        q.Y = blend(at15("Y2_double"), at("Y2_double", a));
      }
    } else if (ratio > q.e) {
      q.X = blend(iso_tables::number("xy_angular_15.X_single"), at("X_single", a));
      q.Y = blend(at15("Y_single"), at("Y_single", a));
    }
  }
  q.P_N = q.X * Fr + q.Y * Fa;
  return q;
}

double single_row_static_equivalent_load(BearingType type, double alpha_rad, double Fr, double Fa) {
  Fr = std::abs(Fr), Fa = std::abs(Fa);
  if (!is_ball(type)) return Fr;
  if (type == BearingType::deep_groove_ball)
    return std::max(Fr, iso_tables::number("static_xy.X0_deep_groove") * Fr +
                            iso_tables::number("static_xy.Y0_deep_groove") * Fa);
  const double Y0 = iso_tables::interpolate("static_xy", "alpha_deg", "Y0_single", alpha_rad * 180.0 / constants::pi);
  return std::max(Fr, iso_tables::number("static_xy.X0_single") * Fr + Y0 * Fa);
}

double static_equivalent_load(const BearingGeometry& g, const BasicRatings& r, double Fr, double Fa) {
  if (!double_row(g) || g.type == BearingType::deep_groove_ball || !is_ball(g.type))
    return single_row_static_equivalent_load(g.type, r.alpha_rad, Fr, Fa);
  Fr = std::abs(Fr), Fa = std::abs(Fa); // a pair or a split inner ring as one double-row bearing
  const double Y0 =
      2.0 * iso_tables::interpolate("static_xy", "alpha_deg", "Y0_single", r.alpha_rad * 180.0 / constants::pi);
  return std::max(Fr, iso_tables::number("static_xy.X0_double") * Fr + Y0 * Fa);
}

} // namespace rbsim
