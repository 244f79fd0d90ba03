#include "rbsim/io/fem_section.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/core/units.hpp"
#include "rbsim/fem/heat_problem.hpp"

namespace rbsim {

namespace d = units::dim;

namespace {

/// [fem.boundary.<surface>]: type, correlation and its length/speed, temperature, emissivity. Whether the surface
/// exists is checked against the model's surfaces when the mesh is built (app/fem_run).
FemBoundarySpec read_boundary(TableReader& t) {
  FemBoundarySpec b;
  const std::string type = t.choice("type", {"convection", "temperature", "insulated"}, "convection");
  b.type = type == "temperature" ? FemBoundarySpec::Type::temperature
           : type == "insulated" ? FemBoundarySpec::Type::insulated
                                 : FemBoundarySpec::Type::convection;
  if (b.type == FemBoundarySpec::Type::temperature) {
    b.temperature_K = t.absolute_temperature("temperature", 1.0, 1273.15); // conduction: any solid temperature
  } else if (b.type == FemBoundarySpec::Type::convection) {
    const std::vector<std::string>& names = surface_convection_names();
    const std::string kind = t.required_choice("correlation", names);
    b.air.kind = static_cast<SurfaceConvection::Kind>(std::find(names.begin(), names.end(), kind) - names.begin());
    using K = SurfaceConvection::Kind;
    if (b.air.kind == K::fixed) {
      b.air.fixed_W_per_m2K = t.quantity("h", d::heat_transfer_coefficient);
      TableReader::require_non_negative(t.key_path("h"), b.air.fixed_W_per_m2K, t.shown("h"));
    } else {
      const char* key = b.air.kind == K::cylinder || b.air.kind == K::ball ? "diameter" : "length";
      b.air.length_m = t.quantity(key, d::length);
      TableReader::require_positive(t.key_path(key), b.air.length_m, t.shown(key));
    }
    if (b.air.kind == K::cylinder || b.air.kind == K::ball)
      b.speed =
          t.choice("speed", {"inner", "outer", "cage", "ball", "fixed"}, b.air.kind == K::ball ? "ball" : "fixed");
    b.temperature_K = t.absolute_temperature_or("temperature", 200.0, 573.15, 0.0); // air correlations
    b.emissivity = t.number_or("emissivity", 0.0);
    if (!(b.emissivity >= 0.0 && b.emissivity <= 1.0))
      throw InputError(t.key_path("emissivity"), t.shown("emissivity") + " must lie in [0, 1]");
  }
  t.finish();
  return b;
}

FemProbe read_probe(TableReader& t, const std::string& name, bool axisymmetric) {
  FemProbe p{name, {}};
  if (axisymmetric) {
    p.at[0] = t.quantity("r", d::length);
    TableReader::require_non_negative(t.key_path("r"), p.at[0], t.shown("r"));
    p.at[1] = t.quantity("z", d::length);
  } else {
    p.at = {t.quantity("x", d::length), t.quantity("y", d::length), t.quantity_or("z", d::length, 0.0)};
  }
  t.finish();
  return p;
}

/// The estimate before Gmsh meshes anything: the mesher's time grows with the cells long before memory runs out (11 um
/// on P0's section: minutes of meshing), so more than 1e7 estimated cells, or more memory than the machine has, is an
/// input error on `key` with the estimate and how it was made.
void refuse_large_mesh(const TableReader& t, const char* key, double cells, int dimension, int degree,
                       const std::string& how) {
  constexpr double max_cells = 1e7;
  if (cells > max_cells)
    throw InputError(t.key_path(key), "the mesh would have some " +
                                          std::to_string(static_cast<long long>(std::min(cells, 1e18))) + " cells (" +
                                          how + "), above the limit of 1e7: a coarser size" +
                                          (std::string(key) == "layers" ? " or fewer layers" : ""));
  fem::check_memory(fem::estimated_dofs(static_cast<std::size_t>(std::min(cells, 1e15)), dimension, degree), dimension,
                    degree, "fem." + std::string(key));
}

FemRig read_rig(TableReader& t, const BearingGeometry& bearing) {
  FemRig r;
  const auto positive = [&](const char* key, double value) {
    TableReader::require_positive(t.key_path(key), value, t.shown(key));
    return value;
  };
  const auto non_negative = [&](const char* key, double fallback) {
    const double v = t.quantity_or(key, d::length, fallback);
    TableReader::require_non_negative(t.key_path(key), v, t.shown(key));
    return v;
  };
  r.bearing_width_m = positive("bearing_width", t.quantity("bearing_width", d::length));
  r.bearing_spacing_m = non_negative("bearing_spacing", bearing.row_spacing_m);
  if (bearing.rows() > 1 && r.bearing_spacing_m < r.bearing_width_m)
    throw InputError(t.key_path("bearing_spacing"), "the rows' centres must be at least a ring width apart");
  r.shaft_left_m = non_negative("shaft_left", 0.0);
  r.shaft_right_m = non_negative("shaft_right", 0.0);
  r.housing_outer_diameter_m = positive("housing_outer_diameter", t.quantity("housing_outer_diameter", d::length));
  if (r.housing_outer_diameter_m <= bearing.outer_ring_diameter_m)
    throw InputError(t.key_path("housing_outer_diameter"),
                     t.shown("housing_outer_diameter") + " must exceed the bearing's outer diameter");
  r.housing_width_m = positive("housing_width", t.quantity("housing_width", d::length));
  const double span = (bearing.rows() - 1) * r.bearing_spacing_m + r.bearing_width_m;
  if (r.housing_width_m < span)
    throw InputError(t.key_path("housing_width"), t.shown("housing_width") + " is narrower than the bearings it holds");
  r.housing_conductivity = t.quantity_or("housing_conductivity", d::thermal_conductivity, r.housing_conductivity);
  positive("housing_conductivity", r.housing_conductivity);
  r.plate_length_m = non_negative("plate_length", 0.0);
  r.plate_width_m = non_negative("plate_width", 0.0);
  r.plate_thickness_m = non_negative("plate_thickness", 0.0);
  if ((r.plate_length_m > 0.0) != (r.plate_width_m > 0.0) || (r.plate_length_m > 0.0) != (r.plate_thickness_m > 0.0))
    throw InputError(t.key_path("plate_length"), "a base plate needs plate_length, plate_width and plate_thickness");
  if (r.plate_thickness_m > r.housing_width_m)
    throw InputError(t.key_path("plate_thickness"), t.shown("plate_thickness") + " exceeds the housing width");
  r.plate_conductivity = t.quantity_or("plate_conductivity", d::thermal_conductivity, r.plate_conductivity);
  positive("plate_conductivity", r.plate_conductivity);
  r.shaft_conductivity = t.quantity_or("shaft_conductivity", d::thermal_conductivity, 0.0);
  r.contact_layer_m = t.quantity_or("contact_layer", d::length, r.contact_layer_m);
  const double gap = 0.5 * (bearing.outer_raceway_diameter_m() - bearing.inner_raceway_diameter_m());
  if (!(r.contact_layer_m > 0.0 && r.contact_layer_m < 0.2 * gap))
    throw InputError(t.key_path("contact_layer"),
                     t.shown("contact_layer") + " must be positive and under a fifth of the raceways' radial gap");
  t.finish();
  return r;
}

} // namespace

FemCase read_fem_section(TableReader& t, const BearingGeometry& bearing) {
  FemCase f;
  f.model = t.choice("model", {"section", "solid", "rig"}, f.model);
  const bool rig = f.model == "rig";
  if (rig && !is_ball(bearing.type))
    throw InputError("fem.model", "the rig model holds ball bearings in this version, not " + to_string(bearing.type));
  if (!rig && bearing.type != BearingType::needle_full_complement)
    throw InputError("bearing.type", "the fem section and solid models are of full-complement needle bearings, not " +
                                         to_string(bearing.type));
  if (rig && !(bearing.inner_ring_bore_m > 0.0 && bearing.outer_ring_diameter_m > 0.0))
    throw InputError("bearing.bore_diameter", "the rig model needs the bearing's bore_diameter and outer_diameter");
  f.size_m = t.quantity_or("size", d::length, rig ? 1e-3 : f.size_m);
  // A needle (or a ring wall) needs a few elements across: coarser sizes make Gmsh fail.
  // (the documented minimum "10 um" parses to 9.999...e-6: compare with a rounding margin)
  if (!(f.size_m >= 1e-5 * (1.0 - 1e-9) && f.size_m <= 0.5 * bearing.element_diameter_m))
    throw InputError(t.key_path("size"),
                     t.shown("size") + " must lie between 10 um and half the rolling element's diameter");
  if (!rig) {
    f.film_model = t.choice("film_model", {"layer", "body"}, f.film_model);
    f.film_thickness_m = t.quantity_or("film_thickness", d::length, f.film_thickness_m);
    if (!(f.film_thickness_m >= 0.1e-6 && f.film_thickness_m <= 0.02 * bearing.element_diameter_m))
      throw InputError(t.key_path("film_thickness"),
                       t.shown("film_thickness") + " must lie between 0.1 um and 2 % of the needle diameter");
    const long long layers = t.integer_or("layers", f.layers);
    if (layers < 1 || layers > 400) throw InputError(t.key_path("layers"), t.shown("layers") + " must lie in [1, 400]");
    f.layers = static_cast<int>(layers);
    f.ring_width_m = t.quantity_or("ring_width", d::length, 0.0);
    f.shaft_length_m = t.quantity_or("shaft_length", d::length, 0.0);
    for (const auto& [key, value] : {std::pair{"ring_width", f.ring_width_m}, {"shaft_length", f.shaft_length_m}})
      if (value != 0.0 && !(value >= bearing.element_length_m && value <= 20.0 * bearing.element_length_m))
        throw InputError(t.key_path(key), t.shown(key) + " must lie between the needle length and 20 times it");
    const long long points = t.integer_or("path_points", f.path_points);
    if (points < 2 || points > 10000)
      throw InputError(t.key_path("path_points"), t.shown("path_points") + " must lie in [2, 10000]");
    f.path_points = static_cast<int>(points);
  }
  f.film = t.boolean_or("film", f.film);
  const long long degree = t.integer_or("degree", f.degree);
  if (degree != 1 && degree != 2) throw InputError(t.key_path("degree"), t.shown("degree") + " must be 1 or 2");
  f.degree = static_cast<int>(degree);
  f.vtu = t.boolean_or("vtu", f.vtu);
  if (!rig) {
    // The cross-section's area (to the outer ring's diameter) over the element size squared, times the layers of the
    // solid model - and the shaft's and the ring's sections times their overhangs' layers (as Mesh::extruded lays
    // them) - with the contact films' refinement as a factor 4: an upper estimate of the cells.
    const double D = bearing.outer_ring_diameter_m > 0.0 ? bearing.outer_ring_diameter_m
                                                         : bearing.pitch_diameter_m + 3.0 * bearing.element_diameter_m;
    const auto disk = [](double diameter) { return 0.25 * constants::pi * diameter * diameter; };
    double layered_area = disk(D);
    if (f.model == "solid") {
      const double L = bearing.element_length_m;
      const auto both_ends = [&](double length) { // the layers beyond the needles at both ends
        return 2.0 * fem::overhang_layers(L, f.layers, 0.5 * (std::max(length, L) - L));
      };
      layered_area = disk(D) * f.layers + disk(bearing.inner_raceway_diameter_m()) * both_ends(f.shaft_length_m) +
                     (disk(D) - disk(bearing.outer_raceway_diameter_m())) * both_ends(f.ring_width_m);
    }
    const double cells = 4.0 * layered_area / (f.size_m * f.size_m);
    const bool by_layers = f.model == "solid" && f.layers > 16;
    refuse_large_mesh(
        t, by_layers ? "layers" : "size", cells, f.model == "solid" ? 3 : 2, f.degree,
        f.model == "solid"
            ? "cross-section area / size^2 x layers, the shaft's and ring's over their overhangs' layers, "
              "x4 for the contact films"
            : "cross-section area / size^2, x4 for the contact films");
  }
  if (rig) {
    if (!t.is_table("rig")) throw InputError(t.key_path("rig"), "the rig model needs a [fem.rig] table");
    TableReader r = t.table("rig");
    f.rig = read_rig(r, bearing);
    // The meridian half-plane of shaft, housing and base-plate flange (of the plate's area) over the size squared,
    // x4 for the finer contact bands.
    const FemRig& g = f.rig;
    const double housing_r = 0.5 * g.housing_outer_diameter_m;
    const double flange_r = std::sqrt(g.plate_length_m * g.plate_width_m / constants::pi);
    const double area = housing_r * (g.housing_width_m + g.shaft_left_m + g.shaft_right_m) +
                        std::max(0.0, flange_r - housing_r) * g.plate_thickness_m;
    refuse_large_mesh(t, "size", 4.0 * area / (f.size_m * f.size_m), 2, f.degree,
                      "meridian area of shaft, housing and plate / size^2, x4 for the contact bands");
  }
  if (t.has("boundary")) {
    TableReader b = t.table("boundary");
    for (const std::string& surface : b.keys()) {
      if (!b.is_table(surface)) throw InputError(b.key_path(surface), "must be a table (type, correlation, ...)");
      TableReader one = b.table(surface);
      f.boundaries[surface] = read_boundary(one);
    }
    b.finish();
  }
  if (t.has("probes")) {
    TableReader p = t.table("probes");
    for (const std::string& name : p.keys()) {
      if (!p.is_table(name))
        throw InputError(p.key_path(name), rig ? "must be a table { r, z }" : "must be { x, y, z }");
      TableReader one = p.table(name);
      f.probes.push_back(read_probe(one, name, rig));
    }
    p.finish();
  }
  t.finish();
  return f;
}

} // namespace rbsim
