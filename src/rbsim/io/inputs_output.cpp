#include "rbsim/io/inputs_output.hpp"

#include <cmath>

#include "rbsim/core/constants.hpp"

namespace rbsim {

namespace {

constexpr double to_deg = 180.0 / constants::pi;

nlohmann::json material_json(const Material& m) {
  return {{"name", m.name},
          {"youngs_modulus_Pa", m.youngs_modulus_Pa},
          {"poisson_ratio", m.poisson_ratio},
          {"density_kg_per_m3", m.density_kg_per_m3}};
}

nlohmann::json bearing_json(const BearingGeometry& b) {
  nlohmann::json j = {{"type", to_string(b.type)},
                      {"rows", b.rows()},
                      {"element_count", b.element_count},
                      {"element_diameter_m", b.element_diameter_m},
                      {"pitch_diameter_m", b.pitch_diameter_m},
                      {"radial_clearance_m", b.radial_clearance_m},
                      {"ring_material", material_json(b.ring_material)},
                      {"element_material", material_json(b.element_material)}};
  if (b.element_length_m > 0.0) {
    j["element_length_m"] = b.element_length_m;
    j["slices"] = b.slices;
  } else {
    j["inner_osculation"] = b.inner_osculation();
    j["outer_osculation"] = b.outer_osculation();
    j["free_contact_angle_deg"] = b.free_contact_angle_rad() * to_deg;
  }
  if (b.inner_ring_bore_m > 0.0) j["bore_diameter_m"] = b.inner_ring_bore_m;
  if (b.outer_ring_diameter_m > 0.0) j["outer_diameter_m"] = b.outer_ring_diameter_m;
  if (b.width_m > 0.0) j["width_m"] = b.width_m;
  if (b.rows() == 2) j["row_spacing_m"] = b.row_spacing_m;
  return j;
}

nlohmann::json operating_json(const OperatingPoint& o) {
  return {{"inner_ring_speed_rpm", o.inner_speed_rad_s / constants::rpm_to_rad_per_s},
          {"outer_ring_speed_rpm", o.outer_speed_rad_s / constants::rpm_to_rad_per_s},
          {"radial_load_N", o.radial_load_N},
          {"axial_load_N", o.axial_load_N},
          {"tilt_moment_Nm", o.tilt_moment_Nm},
          {"lubricant_temperature_degC", o.lubricant_temperature_K - 273.15}};
}

/// Drops the numbers a partial input cannot give (a lubricant given by its viscosity alone has no density curve):
/// the echo shows what the models used, and summary.json holds only finite numbers.
nlohmann::json finite_only(nlohmann::json j) {
  for (auto it = j.begin(); it != j.end();) {
    if (it->is_number() && !std::isfinite(it->get<double>()))
      it = j.erase(it);
    else
      ++it;
  }
  return j;
}

nlohmann::json lubricant_json(const Lubricant& l, double T_K) {
  return finite_only({{"name", l.name},
                      {"at_temperature_degC", T_K - 273.15},
                      {"kinematic_viscosity_cSt", l.kinematic_viscosity_m2_per_s(T_K) * 1e6},
                      {"kinematic_viscosity_40C_cSt", l.kinematic_viscosity_m2_per_s(313.15) * 1e6},
                      {"kinematic_viscosity_100C_cSt", l.kinematic_viscosity_m2_per_s(373.15) * 1e6},
                      {"dynamic_viscosity_Pa_s", l.dynamic_viscosity_Pa_s(T_K)},
                      {"density_kg_per_m3", l.density_kg_per_m3(T_K)},
                      {"pressure_viscosity_per_Pa", l.pressure_viscosity_per_Pa(T_K)},
                      {"source", l.source}});
}

} // namespace

nlohmann::json inputs_used_json(const Case& c) {
  nlohmann::json j = {{"bearing", bearing_json(c.bearing)},
                      {"operating", operating_json(c.operating)},
                      {"lubricant", lubricant_json(c.lubricant, c.operating.lubricant_temperature_K)}};
  nlohmann::json losses = {{"models", c.losses.models}};
  if (c.losses.palmgren_f0 > 0.0) losses["palmgren_f0"] = c.losses.palmgren_f0;
  if (c.losses.palmgren_f1 > 0.0) losses["palmgren_f1"] = c.losses.palmgren_f1;
  if (!c.losses.skf_series.empty()) losses["skf_series"] = c.losses.skf_series;
  j["losses"] = std::move(losses);
  if (c.clearance) {
    const OperatingClearance& k = *c.clearance;
    j["clearance"] = {{"unmounted_m", k.unmounted_m},
                      {"shaft_interference_m", k.shaft_interference_m},
                      {"housing_interference_m", k.housing_interference_m},
                      {"operating_m", k.operating_m}};
  }
  return j;
}

} // namespace rbsim
