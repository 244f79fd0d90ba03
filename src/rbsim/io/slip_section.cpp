#include "rbsim/io/slip_section.hpp"

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/core/units.hpp"

namespace rbsim {

namespace d = units::dim;

SlipCase read_slip_section(TableReader& t, const BearingGeometry& bearing) {
  if (bearing.type != BearingType::cylindrical_roller)
    throw InputError("bearing.type",
                     "the slip analysis models cylindrical roller bearings (P3), not " + to_string(bearing.type));
  SlipCase s;
  SlipOptions& o = s.options;
  o.model =
      t.choice("model", {"combined", "harris"}, "combined") == "combined" ? SlipModel::combined : SlipModel::harris;
  const std::string distribution = t.choice("load_distribution", {"balanced", "p3", "sliced"}, "balanced");
  o.load_distribution = distribution == "p3"         ? SlipLoadDistribution::p3
                        : distribution == "balanced" ? SlipLoadDistribution::balanced
                                                     : SlipLoadDistribution::sliced;
  o.spin_moments = t.choice("spin_moments", {"dowson_traction", "film_shear"}, "dowson_traction") == "film_shear"
                       ? SpinMoments::film_shear
                       : SpinMoments::dowson_traction;
  const long long steps = t.integer_or("azimuth_steps", 360);
  if (steps < 24 || steps > 100000)
    throw InputError(t.key_path("azimuth_steps"), t.shown("azimuth_steps") + " must lie in [24, 100000]");
  o.azimuth_steps = static_cast<int>(steps);
  if (t.has("pocket_friction")) {
    if (t.shown("pocket_friction") == "\"bercea\"") {
      t.accept("pocket_friction");
    } else {
      const double mu = t.number("pocket_friction");
      if (!(mu >= 0.0 && mu < 1.0))
        throw InputError(t.key_path("pocket_friction"),
                         t.shown("pocket_friction") + " must be \"bercea\" or in [0, 1)");
      o.pocket_coefficient = mu;
    }
  }
  o.limiting_shear_coefficient = t.number_or("limiting_shear_coefficient", 0.0);
  if (!(o.limiting_shear_coefficient >= 0.0 && o.limiting_shear_coefficient < 1.0))
    throw InputError(t.key_path("limiting_shear_coefficient"),
                     t.shown("limiting_shear_coefficient") + " must lie in [0, 1)");
  o.rolling_resistance = t.boolean_or("rolling_resistance", true);
  o.drag = t.boolean_or("drag", true);
  o.gravity = t.boolean_or("gravity", true);
  s.compare_harris = t.boolean_or("compare_harris", true);
  s.load_azimuth_rad = t.quantity_or("load_azimuth", d::angle, 0.0);
  s.roller_mass_kg = t.quantity_or("roller_mass", d::mass, 0.0);
  TableReader::require_non_negative(t.key_path("roller_mass"), s.roller_mass_kg, t.shown("roller_mass"));
  s.roller_inertia_kg_m2 = t.quantity_or("roller_inertia", units::Dimension{{2, 1, 0, 0, 0}}, 0.0);
  TableReader::require_non_negative(t.key_path("roller_inertia"), s.roller_inertia_kg_m2, t.shown("roller_inertia"));
  const bool torque = t.has("torque");
  if (torque) {
    s.torque_Nm = t.quantity("torque", d::moment);
    s.bending_y_Nm = t.quantity_or("bending_moment_y", d::moment, 0.0);
    s.bending_z_Nm = t.quantity_or("bending_moment_z", d::moment, 0.0);
  } else if (t.has("bending_moment_y") || t.has("bending_moment_z")) {
    throw InputError(t.key_path(t.has("bending_moment_y") ? "bending_moment_y" : "bending_moment_z"),
                     "bending moments need the shaft torque (slip.torque) and [slip.shaft]");
  }
  if (t.has("shaft")) {
    TableReader sh = t.table("shaft");
    ShaftGeometry& g = s.shaft;
    for (auto [key, field] : {std::pair{"gage_location", &g.gage_location_m},
                              {"pinion_center", &g.pinion_center_m},
                              {"rotor_bearing_center", &g.rotor_bearing_m},
                              {"pinion_base_radius", &g.pinion_base_radius_m}}) {
      *field = sh.quantity(key, d::length);
      TableReader::require_positive(sh.key_path(key), *field, sh.shown(key));
    }
    if (!(g.gage_location_m > g.rotor_bearing_m))
      throw InputError(sh.key_path("gage_location"),
                       sh.shown("gage_location") + " must lie beyond the rotor-side bearing centre (L_B > L_RS)");
    g.meshing_angle_rad = sh.quantity("meshing_angle", d::angle);
    g.brake_disk_weight_N = sh.quantity_or("brake_disk_weight", d::force, 0.0);
    TableReader::require_non_negative(sh.key_path("brake_disk_weight"), g.brake_disk_weight_N,
                                      sh.shown("brake_disk_weight"));
    s.shaft_bearing = sh.choice("bearing", {"generator_side", "rotor_side"}, "generator_side") == "generator_side"
                          ? ShaftBearing::generator_side
                          : ShaftBearing::rotor_side;
    sh.finish();
    s.from_shaft = true;
  }
  if (torque && !s.from_shaft)
    throw InputError(t.key_path("torque"), "a shaft torque needs the shaft geometry: add [slip.shaft] (P3 Table 1)");
  if (t.has("series")) s.series_file = t.string("series");
  const long long series_steps = t.integer_or("series_azimuth_steps", s.series_azimuth_steps);
  if (series_steps < 24 || series_steps > 100000)
    throw InputError(t.key_path("series_azimuth_steps"), t.shown("series_azimuth_steps") + " must lie in [24, 100000]");
  s.series_azimuth_steps = static_cast<int>(series_steps);
  const std::string method = t.choice("series_method", {"auto", "exact", "table"}, "auto");
  s.series_method = method == "exact"   ? SlipSeriesMethod::exact
                    : method == "table" ? SlipSeriesMethod::table
                                        : SlipSeriesMethod::automatic;
  s.series_table_tolerance = t.number_or("series_table_tolerance", s.series_table_tolerance);
  if (!(s.series_table_tolerance >= 1e-6 && s.series_table_tolerance <= 1e-2))
    throw InputError(t.key_path("series_table_tolerance"),
                     t.shown("series_table_tolerance") + " must lie in [1e-6, 0.01] (slip as a fraction)");
  const long long checks = t.integer_or("series_check_samples", s.series_check_samples);
  if (checks < 0 || checks > 1000000)
    throw InputError(t.key_path("series_check_samples"), t.shown("series_check_samples") + " must lie in [0, 1000000]");
  s.series_check_samples = static_cast<int>(checks);
  t.finish();
  return s;
}

} // namespace rbsim
