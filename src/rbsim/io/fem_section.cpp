#include "rbsim/io/fem_section.hpp"

#include "rbsim/core/errors.hpp"
#include "rbsim/core/units.hpp"

namespace rbsim {

namespace d = units::dim;

FemCase read_fem_section(TableReader& t, const BearingGeometry& bearing) {
  if (bearing.type != BearingType::needle_full_complement)
    throw InputError("bearing.type", "the fem analysis models full-complement needle bearings in this version, not " +
                                         to_string(bearing.type));
  FemCase f;
  f.model = t.choice("model", {"section", "solid"}, f.model);
  f.size_m = t.quantity_or("size", d::length, f.size_m);
  if (!(f.size_m >= 1e-5 && f.size_m <= 0.1 * bearing.outer_ring_diameter_m))
    throw InputError(t.key_path("size"), t.shown("size") + " must lie between 10 um and a tenth of the outer diameter");
  f.film_thickness_m = t.quantity_or("film_thickness", d::length, f.film_thickness_m);
  if (!(f.film_thickness_m >= 0.1e-6 && f.film_thickness_m <= 0.02 * bearing.element_diameter_m))
    throw InputError(t.key_path("film_thickness"),
                     t.shown("film_thickness") + " must lie between 0.1 um and 2 % of the needle diameter");
  const long long layers = t.integer_or("layers", f.layers);
  if (layers < 1 || layers > 400) throw InputError(t.key_path("layers"), t.shown("layers") + " must lie in [1, 400]");
  f.layers = static_cast<int>(layers);
  f.film = t.boolean_or("film", f.film);
  const long long degree = t.integer_or("degree", f.degree);
  if (degree != 1 && degree != 2) throw InputError(t.key_path("degree"), t.shown("degree") + " must be 1 or 2");
  f.degree = static_cast<int>(degree);
  f.vtu = t.boolean_or("vtu", f.vtu);
  const long long points = t.integer_or("path_points", f.path_points);
  if (points < 2 || points > 10000)
    throw InputError(t.key_path("path_points"), t.shown("path_points") + " must lie in [2, 10000]");
  f.path_points = static_cast<int>(points);
  t.finish();
  return f;
}

} // namespace rbsim
