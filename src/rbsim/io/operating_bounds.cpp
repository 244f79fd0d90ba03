#include "rbsim/io/operating_bounds.hpp"

#include <cmath>

#include <fmt/format.h>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/life/equivalent_load.hpp"
#include "rbsim/life/ratings.hpp"

namespace rbsim {

void check_operating_bounds(Case& c) {
  const double dm_mm = c.bearing.pitch_diameter_m * 1e3;
  for (const auto& [key, w] : {std::pair{"operating.inner_ring_speed", c.operating.inner_speed_rad_s},
                               std::pair{"operating.outer_ring_speed", c.operating.outer_speed_rad_s}}) {
    const double ndm = std::abs(w) / constants::rpm_to_rad_per_s * dm_mm;
    if (!(ndm <= max_speed_factor_mm_per_min))
      throw InputError(key,
                       fmt::format("{:.4g} rpm on a pitch diameter of {:.1f} mm is a speed factor n d_m of "
                                   "{:.3g} mm/min, above the limit of {:.0e} mm/min no rolling bearing reaches",
                                   std::abs(w) / constants::rpm_to_rad_per_s, dm_mm, ndm, max_speed_factor_mm_per_min));
  }
  const double Fr = c.operating.radial_load_N, Fa = c.operating.axial_load_N;
  if (Fr == 0.0 && Fa == 0.0) return;
  const BasicRatings ratings =
      basic_ratings(c.bearing, c.life.dynamic_load_rating_N, c.life.static_load_rating_N, c.life.fatigue_load_limit_N);
  if (!(ratings.C0_N > 0.0)) return;
  const double P0 = static_equivalent_load(c.bearing, ratings, Fr, Fa);
  const double s0 = ratings.C0_N / P0;
  const char* key = std::abs(Fr) >= std::abs(Fa) ? "operating.radial_load" : "operating.axial_load";
  if (P0 > max_static_load_ratio * ratings.C0_N)
    throw InputError(key, fmt::format("the static equivalent load P0 = {:.4g} N is {:.3g} times the bearing's "
                                      "static rating C0 = {:.4g} N (ISO 76; s0 = {:.3g}): above {:.0f} C0 no bearing "
                                      "of this geometry carries it (contact pressures past 9 GPa)",
                                      P0, P0 / ratings.C0_N, ratings.C0_N, s0, max_static_load_ratio));
  if (s0 < 1.0)
    c.input_warnings.push_back(fmt::format("static safety s0 = C0/P0 = {:.3g} < 1 (P0 = {:.4g} N, C0 = {:.4g} N): the "
                                           "load exceeds ISO 76's permanent-deformation limit",
                                           s0, P0, ratings.C0_N));
}

} // namespace rbsim
