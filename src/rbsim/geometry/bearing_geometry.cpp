#include "rbsim/geometry/bearing_geometry.hpp"

#include <cmath>
#include <sstream>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"

namespace rbsim {

namespace {
std::string mm(double m) {
  std::ostringstream os;
  os.precision(6);
  os << m * 1e3 << " mm";
  return os.str();
}
} // namespace

std::string to_string(BearingType t) {
  switch (t) {
  case BearingType::deep_groove_ball:
    return "deep_groove_ball";
  case BearingType::angular_contact_ball:
    return "angular_contact_ball";
  case BearingType::split_inner_ring_ball:
    return "split_inner_ring_ball";
  case BearingType::cylindrical_roller:
    return "cylindrical_roller";
  case BearingType::needle_full_complement:
    return "needle_full_complement";
  }
  return "unknown";
}

double BearingGeometry::free_contact_angle_rad() const {
  if (type == BearingType::angular_contact_ball || type == BearingType::split_inner_ring_ball) return contact_angle_rad;
  if (type == BearingType::deep_groove_ball && radial_clearance_m > 0.0)
    return std::acos(1.0 - radial_clearance_m / (2.0 * groove_centre_distance_m()));
  return 0.0;
}

double BearingGeometry::axial_play_m() const {
  if (type != BearingType::deep_groove_ball) return 0.0;
  return 2.0 * groove_centre_distance_m() * std::sin(free_contact_angle_rad());
}

double BearingGeometry::inner_raceway_diameter_m() const {
  if (type == BearingType::angular_contact_ball)
    return pitch_diameter_m - element_diameter_m * std::cos(contact_angle_rad);
  return pitch_diameter_m - element_diameter_m - 0.5 * radial_clearance_m;
}

double BearingGeometry::outer_raceway_diameter_m() const {
  if (type == BearingType::angular_contact_ball)
    return pitch_diameter_m + element_diameter_m * std::cos(contact_angle_rad);
  return pitch_diameter_m + element_diameter_m + 0.5 * radial_clearance_m;
}

double BearingGeometry::element_mass_kg() const {
  const double D = element_diameter_m;
  const double volume =
      is_ball(type) ? constants::pi * D * D * D / 6.0 : constants::pi * D * D / 4.0 * element_length_m;
  return element_material.density_kg_per_m3 * volume;
}

double BearingGeometry::element_inertia_kg_m2() const {
  const double D = element_diameter_m;
  return is_ball(type) ? element_mass_kg() * D * D / 10.0 : element_mass_kg() * D * D / 8.0;
}

double BearingGeometry::crown_drop_m(double x, double reduced_modulus) const {
  const double half = 0.5 * element_length_m;
  switch (crowning.kind) {
  case CrowningKind::none:
    return 0.0;
  case CrowningKind::circular: {
    const double half_flat = 0.5 * crowning.flat_length_m;
    const double ax = std::abs(x);
    if (ax <= half_flat) return 0.0;
    const double s = (ax - half_flat) / (half - half_flat);
    return crowning.drop_m * s * s; // circular arc in its parabolic approximation
  }
  case CrowningKind::logarithmic: {
    // Lundberg (1939): c(x) = (2 Q / (pi l E')) ln[1 / (1 - (2x/l)^2)], shared equally by the two contacts.
    const double r = 2.0 * x / element_length_m;
    const double arg = std::max(1.0 - r * r, 1e-6);
    return 2.0 * crowning.design_load_N / (constants::pi * element_length_m * reduced_modulus) * std::log(1.0 / arg);
  }
  }
  return 0.0;
}

void validate(BearingGeometry& g) {
  const bool ball = is_ball(g.type);
  if (g.element_count < 3)
    throw InputError("bearing.element_count", std::to_string(g.element_count) + " must be at least 3");
  if (!(g.element_diameter_m > 0.0))
    throw InputError("bearing.element_diameter", mm(g.element_diameter_m) + " must be positive");
  if (!(g.pitch_diameter_m > 0.0))
    throw InputError("bearing.pitch_diameter", mm(g.pitch_diameter_m) + " must be positive");
  if (!(g.pitch_diameter_m > 2.0 * g.element_diameter_m))
    throw InputError("bearing.pitch_diameter", mm(g.pitch_diameter_m) + " must exceed twice the element diameter (" +
                                                   mm(2.0 * g.element_diameter_m) + ") for a positive inner raceway");
  if (!ball && !(g.element_length_m > 0.0))
    throw InputError("bearing.element_length", mm(g.element_length_m) + " must be positive");
  // Elements on the pitch circle: centre distance of neighbours is the chord d_m sin(pi/Z).
  const double chord = g.pitch_diameter_m * std::sin(constants::pi / g.element_count);
  const double gap = chord - g.element_diameter_m;
  if (g.type == BearingType::needle_full_complement) {
    g.circumferential_play_m = g.element_count * gap;
    if (g.circumferential_play_m < 0.0)
      throw InputError("bearing.pitch_diameter",
                       mm(g.pitch_diameter_m) + " is too small for " + std::to_string(g.element_count) +
                           " needles of " + mm(g.element_diameter_m) + ": neighbours overlap, circumferential play " +
                           mm(g.circumferential_play_m) + " (the pitch diameter must be at least " +
                           mm(g.element_diameter_m / std::sin(constants::pi / g.element_count)) + ")");
    if (g.circumferential_play_m >= g.element_diameter_m)
      throw InputError("bearing.element_count",
                       std::to_string(g.element_count) + " needles leave a circumferential play of " +
                           mm(g.circumferential_play_m) + ", enough for another needle: not a full complement");
  } else if (!(gap > 0.0)) {
    throw InputError(
        "bearing.element_count",
        std::to_string(g.element_count) + " elements of " + mm(g.element_diameter_m) +
            " overlap on a pitch circle of " + mm(g.pitch_diameter_m) + " (centre distance " + mm(chord) +
            "); at most " +
            std::to_string(static_cast<int>(constants::pi / std::asin(g.element_diameter_m / g.pitch_diameter_m))) +
            " fit");
  }
  if (ball) {
    if (!(g.inner_groove_radius_m > 0.5 * g.element_diameter_m))
      throw InputError("bearing.inner_groove_radius", mm(g.inner_groove_radius_m) + " gives an osculation of " +
                                                          std::to_string(g.inner_osculation()) +
                                                          "; it must exceed 0.5");
    if (!(g.outer_groove_radius_m > 0.5 * g.element_diameter_m))
      throw InputError("bearing.outer_groove_radius", mm(g.outer_groove_radius_m) + " gives an osculation of " +
                                                          std::to_string(g.outer_osculation()) +
                                                          "; it must exceed 0.5");
    if (g.inner_osculation() > 0.6)
      throw InputError("bearing.inner_groove_radius", "osculation " + std::to_string(g.inner_osculation()) +
                                                          " is outside the ball-bearing range (0.5, 0.6]");
    if (g.outer_osculation() > 0.6)
      throw InputError("bearing.outer_groove_radius", "osculation " + std::to_string(g.outer_osculation()) +
                                                          " is outside the ball-bearing range (0.5, 0.6]");
  }
  const bool angular = g.type == BearingType::angular_contact_ball || g.type == BearingType::split_inner_ring_ball;
  if (angular) {
    if (!(g.contact_angle_rad > 0.0 && g.contact_angle_rad < 50.0 * constants::pi / 180.0))
      throw InputError("bearing.contact_angle",
                       std::to_string(g.contact_angle_rad * 180.0 / constants::pi) + " deg must lie in (0, 50) deg");
  }
  // Interference beyond the groove-centre distance cannot even be represented (the static-load check in the
  // mechanics catches milder, but still non-assemblable, interference).
  if (ball && -g.radial_clearance_m >= g.groove_centre_distance_m())
    throw InputError("bearing.radial_clearance", mm(g.radial_clearance_m) + " is an impossible interference");
  if (!ball && -g.radial_clearance_m >= 0.5 * g.element_diameter_m)
    throw InputError("bearing.radial_clearance", mm(g.radial_clearance_m) + " is an impossible interference");
  // Clearance beyond what the raceways can hold: a ball's free contact angle (cos a0 = 1 - P_d / (2 A)) passes
  // 60 deg at P_d = A, the groove-centre distance - far beyond any ISO 5753 group (C5 of a 1 m bore is 0.6 % of
  // D_w). Rollers: a clearance of a tenth of the roller diameter leaves no load zone worth the name.
  if (ball && g.radial_clearance_m > g.groove_centre_distance_m())
    throw InputError("bearing.radial_clearance",
                     mm(g.radial_clearance_m) + " exceeds the groove-centre distance " +
                         mm(g.groove_centre_distance_m()) +
                         " ((f_i + f_o - 1) D): the free contact angle would pass 60 deg; not a radial clearance");
  if (!ball && g.radial_clearance_m > 0.1 * g.element_diameter_m)
    throw InputError("bearing.radial_clearance", mm(g.radial_clearance_m) +
                                                     " exceeds a tenth of the roller diameter (" +
                                                     mm(0.1 * g.element_diameter_m) + "): not a radial clearance");
  // The largest rolling bearings (slewing rings) reach some 10 m: beyond 20 m a value is a unit mistake.
  if (g.pitch_diameter_m > 20.0)
    throw InputError("bearing.pitch_diameter", mm(g.pitch_diameter_m) + " exceeds 20 m (a unit mistake?)");
  if (g.inner_ring_bore_m != 0.0) {
    if (!(g.inner_ring_bore_m > 0.0 && g.inner_ring_bore_m < g.inner_raceway_diameter_m()))
      throw InputError("bearing.bore_diameter", mm(g.inner_ring_bore_m) +
                                                    " must be positive and below the inner raceway diameter " +
                                                    mm(g.inner_raceway_diameter_m()));
  }
  if (g.outer_ring_diameter_m != 0.0) {
    if (!(g.outer_ring_diameter_m > g.outer_raceway_diameter_m()))
      throw InputError("bearing.outer_diameter", mm(g.outer_ring_diameter_m) +
                                                     " must exceed the outer raceway diameter " +
                                                     mm(g.outer_raceway_diameter_m()));
  }
  if (!ball && (g.slices < 1 || g.slices > 200))
    throw InputError("bearing.slices", std::to_string(g.slices) + " must lie in [1, 200]");
  if (g.arrangement != Arrangement::single && g.type != BearingType::angular_contact_ball)
    throw InputError("bearing.arrangement", "pairs are supported for angular_contact_ball bearings only");
  if (g.preload.kind != PreloadKind::none && g.arrangement != Arrangement::back_to_back &&
      g.arrangement != Arrangement::face_to_face)
    throw InputError("bearing.preload", "a preload needs an O (back_to_back) or X (face_to_face) pair");
}

} // namespace rbsim
