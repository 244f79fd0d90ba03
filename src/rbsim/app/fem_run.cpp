#include "rbsim/app/fem_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "rbsim/app/fem_boundaries.hpp"
#include "rbsim/app/pipeline.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/core/progress.hpp"
#include "rbsim/fem/gmsh_geometry.hpp"
#include "rbsim/losses/heat_placement.hpp"
#include "rbsim/thermal/bearing_network.hpp"

namespace rbsim {

namespace {

fem::BoundaryCondition convection(double h, double T_K) {
  fem::BoundaryCondition b;
  b.kind = fem::BoundaryCondition::Kind::convection;
  b.heat_transfer_W_per_m2K = h;
  b.temperature_K = T_K;
  return b;
}

} // namespace

EnergyLedger fem_ledger(const fem::Solution& solution, double scale, const LossReport& losses,
                        std::map<std::string, double> heat_in_by_body_W) {
  EnergyLedger e;
  e.loss_model = losses.model;
  e.loss_model_total_W = losses.total_W;
  e.heat_in_W = scale * (solution.heat_generated_W + solution.heat_flux_in_W);
  for (const auto& [boundary, W] : solution.boundary_outflow_W) {
    e.heat_out_by_sink_W[boundary] = scale * W;
    e.heat_out_W += scale * W;
  }
  e.heat_in_by_body_W = std::move(heat_in_by_body_W);
  return e;
}

void read_probes(const Case& c, const fem::Solution& solution, FemRun& run) {
  run.probe_names.clear();
  run.probes_K.clear();
  for (const FemProbe& p : c.fem.probes) {
    try {
      run.probes_K.push_back(solution.at(p.at));
    } catch (const ModelError&) {
      throw InputError("fem.probes." + p.name, "the point lies outside the " + c.fem.model + " model");
    }
    run.probe_names.push_back(p.name);
  }
}

FemRun run_fem(const Case& c, const MechanicsAndLosses& ml) {
  report_progress("fem: meshing", 0, 0);
  if (c.fem.model == "rig") return run_fem_rig(c, ml);
  const BearingGeometry& g = c.bearing;
  const FemCase& fc = c.fem;
  const BearingNetworkInputs in = bearing_network_inputs(c);
  if (in.housing_outer_diameter_m > 0.0)
    throw InputError("thermal.housing", "the fem section models the bearing without a housing in this version");
  const int Z = g.element_count;
  const bool solid = fc.model == "solid";
  FemRun run;
  run.model = fc.model;
  run.heat_model = heat_model_name(c);
  // Geometry: contact widths from the mechanics' state.
  fem::NeedleSectionSpec spec;
  spec.shaft_radius_m = 0.5 * g.inner_raceway_diameter_m();
  spec.pitch_radius_m = 0.5 * g.pitch_diameter_m;
  spec.needle_diameter_m = g.element_diameter_m;
  spec.outer_raceway_radius_m = 0.5 * g.outer_raceway_diameter_m();
  spec.outer_radius_m = 0.5 * g.outer_ring_diameter_m;
  spec.needles = Z;
  spec.size_m = fc.size_m;
  spec.film_thickness_m = fc.film_thickness_m;
  spec.film = fc.film_model == "body" ? fem::ContactFilm::body : fem::ContactFilm::layer;
  spec.length_m = solid ? g.element_length_m : 0.0;
  spec.layers = fc.layers;
  spec.ring_length_m = fc.ring_width_m;
  spec.shaft_length_m = fc.shaft_length_m;
  int most_loaded = 0;
  for (int j = 0; j < Z; ++j) {
    const ElementReport& e = ml.state.elements[j];
    spec.inner_half_width_m.push_back(e.inner.loaded ? e.inner.half_width_m : 0.0);
    spec.outer_half_width_m.push_back(e.outer.loaded ? e.outer.half_width_m : 0.0);
    if (e.inner.load_N > ml.state.elements[most_loaded].inner.load_N) most_loaded = j;
  }
  fem::NeedleSection section = fem::needle_bearing_section(spec);
  run.mesh_s = section.mesh_s;
  run.nodes = section.nodes;
  run.cells = section.mesh.cells();
  // Materials and heat. The section is per metre of length: its powers are the bearing's over the needle length.
  const double per = solid ? 1.0 : 1.0 / g.element_length_m;
  const double k_ring = g.ring_material.thermal_conductivity_W_per_mK;
  const double k_needle = g.element_material.thermal_conductivity_W_per_mK;
  const double t = fc.film_thickness_m, k_oil = c.lubricant.thermal_conductivity_W_per_mK;
  fem::Problem pb;
  pb.materials["shaft"] = {k_ring, 0.0, {}};
  pb.materials["outer_ring"] = {k_ring, 0.0, {}};
  // The loss model's heat where it places it (heat_placement.hpp): the heat generated in the needles (needle-needle
  // sliding, cage) in the needle bodies, each contact's heat in its film (body or layer).
  const HeatPlacement heat = place_heat(ml.losses);
  pb.materials["needles"] = {k_needle, heat.elements_W * per / section.mesh.body_measure("needles"), {}};
  run.heat_W = heat.elements_W;
  run.energy.heat_in_by_body_W["needles"] = heat.elements_W;
  const double k_steel = 2.0 / (1.0 / k_ring + 1.0 / k_needle);
  for (int j = 0; j < Z; ++j) {
    const ElementReport& e = ml.state.elements[j];
    for (const bool inner : {true, false}) {
      const ContactReport& k = inner ? e.inner : e.outer;
      const std::string name = std::string(inner ? "inner_contact_" : "outer_contact_") + std::to_string(j);
      // The film's conductance h_film (P0 eq. 21) across the modelled thickness t: k = h_film t; an unloaded
      // contact is an oil gap of t; without film, steel.
      const double h_film = k.loaded && k.film_conductance_W_per_m2K > 0.0 ? k.film_conductance_W_per_m2K : k_oil / t;
      const double k_film = fc.film ? h_film * t : k_steel;
      const std::vector<double>& per_element = inner ? heat.inner_per_element_W : heat.outer_per_element_W;
      const double W = j < static_cast<int>(per_element.size()) ? per_element[j] : 0.0;
      if (spec.film == fem::ContactFilm::body) {
        pb.materials[name] = {k_film, W * per / section.mesh.body_measure(name), {}};
      } else {
        // The flat faces the raceway across t everywhere (an arc concentric with it); twice t bounds the meshed
        // faces' chord error. The heat spread over the flat as meshed, so that it all reaches the field.
        pb.gaps[name] = {name + "_raceway", k_film / t, W * per / section.mesh.boundary_measure(name), 2.0 * t};
      }
      run.heat_W += W;
      run.energy.heat_in_by_body_W[inner ? "inner_contacts" : "outer_contacts"] += W;
    }
  }
  // Boundaries: oil on the wetted surfaces (P0 eq. 20 or P1 eq. 15-17 as the network), air and radiation outside.
  const std::array<double, 3> h_oil = oil_coefficients(g, in, &run.warnings);
  const double T_oil = in.oil_K > 0.0 ? in.oil_K : c.operating.lubricant_temperature_K;
  pb.boundaries["shaft_surface"] = convection(h_oil[0], T_oil);
  pb.boundaries["needle_surface"] = convection(h_oil[1], T_oil);
  pb.boundaries["outer_raceway"] = convection(h_oil[2], T_oil);
  if (section.mesh.boundary_ids().count("contact_sides") != 0)
    pb.boundaries["contact_sides"] = convection(h_oil[1], T_oil);
  if (solid) pb.boundaries["end_faces"] = convection(h_oil[1], T_oil); // the needle ends and ring faces in oil
  if (section.mesh.boundary_ids().count("shaft_ends") != 0) {
    // The shaft beyond the bearing: air, free or forced by its own rotation (as the network's exposed shaft).
    fem::BoundaryCondition shaft_air = convection(0.0, in.ambient_K);
    const double Ds = 2.0 * spec.shaft_radius_m, ws = c.operating.inner_speed_rad_s;
    shaft_air.h_of_T_K = [=](double Ts) { return cylinder_air_coefficient(Ts, in.ambient_K, Ds, ws); };
    pb.boundaries["shaft_ends"] = shaft_air;
  }
  fem::BoundaryCondition air = convection(0.0, in.ambient_K);
  const double D_out = g.outer_ring_diameter_m, w_out = c.operating.outer_speed_rad_s;
  air.h_of_T_K = [=](double Ts) { return cylinder_air_coefficient(Ts, in.ambient_K, D_out, w_out); };
  air.emissivity = in.outer_surface_emissivity;
  pb.boundaries["outer_surface"] = air;
  apply_case_boundaries(c, ml.state, section.mesh, pb);
  fem::Options o;
  o.degree = fc.degree;
  report_progress("fem: solving", 0, 0);
  auto solution = std::make_shared<fem::Solution>(fem::solve_steady(section.mesh, pb, o));
  run.dofs = solution->dofs;
  run.cg_iterations = solution->linear_iterations;
  run.picard_iterations = solution->picard_iterations;
  run.solve_s = solution->setup_s + solution->assemble_s + solution->solve_s;
  run.energy_imbalance_relative = solution->energy_imbalance_relative;
  run.energy = fem_ledger(*solution, 1.0 / per, ml.losses, std::move(run.energy.heat_in_by_body_W));
  for (const char* b : {"shaft", "needles", "outer_ring"}) run.bodies[b] = solution->bodies.at(b);
  // The films' temperature: of the film bodies, or of the film layers across their thickness.
  fem::RangeStats films{1e300, -1e300, 0.0};
  double film_measure = 0.0;
  const auto& film_ranges = spec.film == fem::ContactFilm::body ? solution->bodies : solution->gap_layers;
  for (int j = 0; j < Z; ++j)
    for (const bool inner : {true, false}) {
      const std::string name = std::string(inner ? "inner_contact_" : "outer_contact_") + std::to_string(j);
      const fem::RangeStats& r = film_ranges.at(name);
      const double m = (inner ? section.inner_contact_size : section.outer_contact_size)[j];
      films.min_K = std::min(films.min_K, r.min_K);
      films.max_K = std::max(films.max_K, r.max_K);
      films.mean_K += r.mean_K * m;
      film_measure += m;
    }
  films.mean_K /= film_measure;
  run.bodies["contact_films"] = films;
  run.surfaces = solution->surfaces;
  // Path from the shaft centre to the outer surface through the most loaded needle (P0 Figure 13).
  run.path_azimuth_rad = 2.0 * constants::pi * most_loaded / Z;
  const double z_mid = solid ? 0.5 * g.element_length_m : 0.0, R = spec.outer_radius_m * (1.0 - 1e-6);
  for (int k = 0; k < fc.path_points; ++k) {
    const double r = R * k / (fc.path_points - 1);
    run.path.push_back(
        {r, solution->at({r * std::cos(run.path_azimuth_rad), r * std::sin(run.path_azimuth_rad), z_mid})});
  }
  read_probes(c, *solution, run);
  run.solution = std::move(solution);
  run.mesh = std::make_shared<const fem::Mesh>(std::move(section.mesh));
  std::sort(run.warnings.begin(), run.warnings.end());
  run.warnings.erase(std::unique(run.warnings.begin(), run.warnings.end()), run.warnings.end());
  return run;
}

} // namespace rbsim
