// The rig model of the fem stage (docs/theory/fem.md, "The rig model"): P2's spindle-bearing rig as an axisymmetric
// FEM, coupled to the losses as P2 iterates.
#include <algorithm>
#include <cmath>

#include "rbsim/app/fem_boundaries.hpp"
#include "rbsim/app/fem_run.hpp"
#include "rbsim/app/pipeline.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/core/progress.hpp"
#include "rbsim/core/table_reader.hpp"
#include "rbsim/coupling/relaxation.hpp"
#include "rbsim/fem/gmsh_geometry.hpp"
#include "rbsim/fem/rig_geometry.hpp"
#include "rbsim/losses/heat_placement.hpp"

namespace rbsim {

namespace {

/// Radii and axial positions of the model (z = 0 midway between the outer rows).
struct RigLayout {
  std::vector<double> row_z;                                                  ///< centres of the bearing rows
  double bore = 0.0, inner_raceway = 0.0, outer_raceway = 0.0, outside = 0.0; ///< radii
  double layer = 0.0;                                                         ///< contact band thickness
  double band = 0.0;  ///< axial width of the ball set and its contact bands
  double width = 0.0; ///< ring width
  [[nodiscard]] std::size_t row_at(double z) const {
    std::size_t k = 0;
    for (std::size_t i = 1; i < row_z.size(); ++i)
      if (std::abs(z - row_z[i]) < std::abs(z - row_z[k])) k = i;
    return k;
  }
};

fem::RigSpec rig_blocks(const Case& c, RigLayout* L) {
  const BearingGeometry& g = c.bearing;
  const FemRig& rig = c.fem.rig;
  const int rows = g.rows();
  L->bore = 0.5 * g.inner_ring_bore_m;
  L->inner_raceway = 0.5 * g.inner_raceway_diameter_m();
  L->outer_raceway = 0.5 * g.outer_raceway_diameter_m();
  L->outside = 0.5 * g.outer_ring_diameter_m;
  L->layer = rig.contact_layer_m;
  L->width = rig.bearing_width_m;
  L->band = std::min(g.element_diameter_m, rig.bearing_width_m);
  if (!(L->bore < L->inner_raceway && L->outer_raceway < L->outside))
    throw InputError("bearing.bore_diameter", "the rings need bore < inner raceway and outer raceway < outer diameter");
  for (int k = 0; k < rows; ++k) L->row_z.push_back((k - 0.5 * (rows - 1)) * rig.bearing_spacing_m);
  fem::RigSpec s;
  s.size_m = c.fem.size_m;
  const double fine = std::min(c.fem.size_m, L->layer);
  const double H = 0.5 * rig.housing_width_m, B = 0.5 * L->width, w = 0.5 * L->band, t = L->layer;
  s.blocks.push_back({"shaft", 0.0, L->bore, -H - rig.shaft_left_m, H + rig.shaft_right_m, 0.0});
  for (int k = 0; k < rows; ++k) {
    const double z = L->row_z[k];
    s.blocks.push_back({"inner_ring", L->bore, L->inner_raceway, z - B, z + B, 0.0});
    s.blocks.push_back({"inner_contact", L->inner_raceway, L->inner_raceway + t, z - w, z + w, fine});
    s.blocks.push_back({"balls", L->inner_raceway + t, L->outer_raceway - t, z - w, z + w, 0.0});
    s.blocks.push_back({"outer_contact", L->outer_raceway - t, L->outer_raceway, z - w, z + w, fine});
    s.blocks.push_back({"outer_ring", L->outer_raceway, L->outside, z - B, z + B, 0.0});
    if (k + 1 < rows && L->row_z[k + 1] - z > 2.0 * B * (1.0 + 1e-9)) {
      s.blocks.push_back({"inner_spacer", L->bore, L->inner_raceway, z + B, L->row_z[k + 1] - B, 0.0});
      s.blocks.push_back({"spacer", L->outer_raceway, L->outside, z + B, L->row_z[k + 1] - B, 0.0});
    }
  }
  const double Rh = 0.5 * rig.housing_outer_diameter_m;
  s.blocks.push_back({"housing", L->outside, Rh, -H, H, 0.0});
  if (rig.plate_length_m > 0.0) {
    // The base plate as a flange of the plate's area and thickness around the housing (an axisymmetric model has no
    // plate under it); its faces take the plate's correlations by name.
    const double Rp = std::sqrt(Rh * Rh + rig.plate_length_m * rig.plate_width_m / constants::pi);
    s.blocks.push_back({"plate", Rh, Rp, -0.5 * rig.plate_thickness_m, 0.5 * rig.plate_thickness_m, 0.0});
  }
  return s;
}

/// Conductivities and heat of the model for the losses `ml`.
fem::Problem rig_problem(const Case& c, const MechanicsAndLosses& ml, const RigLayout& L, const fem::Mesh& mesh) {
  const BearingGeometry& g = c.bearing;
  const FemRig& rig = c.fem.rig;
  const int rows = g.rows();
  const double k_ring = g.ring_material.thermal_conductivity_W_per_mK;
  const double pi = constants::pi;
  fem::Problem pb;
  pb.materials["shaft"] = {rig.shaft_conductivity > 0.0 ? rig.shaft_conductivity : k_ring, 0.0, {}};
  for (const char* ring : {"inner_ring", "outer_ring", "inner_spacer", "spacer"})
    pb.materials[ring] = {k_ring, 0.0, {}};
  pb.materials["housing"] = {rig.housing_conductivity, 0.0, {}};
  pb.materials["plate"] = {rig.plate_conductivity, 0.0, {}};
  // The ball set as a ring of the balls' volume fraction of steel.
  const double Dw = g.element_diameter_m;
  const double ring_volume =
      pi * (std::pow(L.outer_raceway - L.layer, 2) - std::pow(L.inner_raceway + L.layer, 2)) * L.band;
  const double fraction = g.element_count * pi * Dw * Dw * Dw / 6.0 / ring_volume;
  // The loss model's heat where it places it (heat_placement.hpp): each row's contact heats in its raceway bands
  // (a row's located heat plus an equal share of the unlocated), the elements' own heat in the ball ring.
  const HeatPlacement placed = place_heat(ml.losses);
  pb.materials["balls"] = {g.element_material.thermal_conductivity_W_per_mK * std::min(fraction, 1.0),
                           placed.elements_W / mesh.body_measure("balls"),
                           {}};
  std::vector<double> inner(rows, 0.0), outer(rows, 0.0);
  for (std::size_t j = 0; j < ml.state.elements.size(); ++j) {
    const int row = std::clamp(ml.state.elements[j].row, 0, rows - 1);
    if (j < placed.inner_per_element_W.size()) inner[row] += placed.inner_per_element_W[j];
    if (j < placed.outer_per_element_W.size()) outer[row] += placed.outer_per_element_W[j];
  }
  if (ml.state.elements.empty())
    for (int k = 0; k < rows; ++k) inner[k] = placed.inner_contacts_W / rows, outer[k] = placed.outer_contacts_W / rows;
  // Every row's bands have the same radii and width: a row's band volume is the meshed body's share, so that the
  // sources integrate to the powers exactly.
  const double Vi = mesh.body_measure("inner_contact") / rows, Vo = mesh.body_measure("outer_contact") / rows;
  const auto heat = [&L](std::vector<double> per_row, double V) {
    return [&L, per_row = std::move(per_row), V](const fem::Point& p) { return per_row[L.row_at(p[1])] / V; };
  };
  // The bands' conductivity gives each row the contacts' conductance (as the network's, thermal_network.md) across
  // the band thickness.
  const bool film = c.thermal.bearing_network.contact_film;
  const auto band_k = [&](bool in) {
    const double G = std::max(contact_conductance(g, ml.state, in, film), 1e-6) / rows;
    const double r_mid = (in ? L.inner_raceway : L.outer_raceway - L.layer) + 0.5 * L.layer;
    return G * L.layer / (2.0 * pi * r_mid * L.band);
  };
  pb.materials["inner_contact"] = {band_k(true), 0.0, heat(inner, Vi)};
  pb.materials["outer_contact"] = {band_k(false), 0.0, heat(outer, Vo)};
  for (auto it = pb.materials.begin(); it != pb.materials.end();)
    it = mesh.body_ids().count(it->first) != 0 ? std::next(it) : pb.materials.erase(it);
  apply_case_boundaries(c, ml.state, mesh, pb);
  return pb;
}

} // namespace

void check_fem_case(const Case& c) {
  std::vector<std::string> candidates;
  if (c.fem.model == "rig") {
    RigLayout L;
    const fem::RigSpec spec = rig_blocks(c, &L);
    for (const fem::RigBlock& b : spec.blocks)
      for (const char* side : {"_outer", "_bore", "_left", "_right"}) candidates.push_back(b.body + side);
    for (const FemProbe& p : c.fem.probes) {
      const double r = p.at[0], z = p.at[1];
      const bool inside = std::any_of(spec.blocks.begin(), spec.blocks.end(), [&](const fem::RigBlock& b) {
        return r >= b.r0 && r <= b.r1 && z >= b.z0 && z <= b.z1;
      });
      if (!inside) throw InputError("fem.probes." + p.name, "the point lies outside the rig model");
    }
  } else {
    candidates = fem::needle_section_surface_names();
  }
  for (const auto& [surface, spec] : c.fem.boundaries)
    if (std::find(candidates.begin(), candidates.end(), surface) == candidates.end()) {
      const std::string near = closest_match(surface, candidates);
      throw InputError("fem.boundary." + surface, "the " + c.fem.model + " model has no surface '" + surface + "'" +
                                                      (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
}

FemRun run_fem_rig(const Case& c, const MechanicsAndLosses& first) {
  report_progress("fem: meshing", 0, 0);
  FemRun run;
  run.model = "rig";
  run.heat_model = heat_model_name(c);
  RigLayout L;
  const fem::RigSpec spec = rig_blocks(c, &L);
  fem::RigModel model = fem::axisymmetric_rig(spec, "fem.rig");
  run.mesh_s = model.mesh_s;
  run.nodes = model.nodes;
  run.cells = model.mesh.cells();
  auto mesh = std::make_shared<const fem::Mesh>(std::move(model.mesh));
  const ThermalOptions& t = c.thermal;
  fem::Options o;
  o.degree = c.fem.degree;
  MechanicsAndLosses ml = first;
  Case at = c; // the case the current heat was evaluated at
  AitkenRelaxation relax(t.aitken);
  bool with_clearance = false;         // two phases, as the networks (pipeline.cpp run_bearing_network)
  std::vector<double> x, watched_prev; // coupling temperatures (inner ring, balls, outer ring); watched values
  std::shared_ptr<fem::Solution> solution;
  for (int it = 1;; ++it) {
    report_progress("fem: viscosity iteration " + std::to_string(it), 0, 0);
    const fem::Problem pb = rig_problem(c, ml, L, *mesh);
    if (it == 1)
      for (const std::string& s : insulated_surfaces(*mesh, pb))
        run.warnings.push_back("fem: surface " + s + " insulated");
    solution = std::make_shared<fem::Solution>(fem::solve_steady(*mesh, pb, o));
    read_probes(c, *solution, run);
    FemIteration step;
    step.power_W = ml.losses.total_W;
    step.with_clearance = with_clearance;
    step.inner_ring_K = solution->bodies.at("inner_ring").mean_K;
    step.balls_K = solution->bodies.at("balls").mean_K;
    step.outer_ring_K = solution->bodies.at("outer_ring").mean_K;
    step.probes_K = run.probes_K;
    std::vector<double> watched = run.probes_K;
    for (const auto& [name, stats] : solution->bodies) watched.push_back(stats.mean_K);
    for (std::size_t i = 0; i < watched_prev.size(); ++i)
      step.max_change_K = std::max(step.max_change_K, std::abs(watched[i] - watched_prev[i]));
    run.iterations.push_back(step);
    run.solve_s += solution->setup_s + solution->assemble_s + solution->solve_s;
    watched_prev = std::move(watched);
    const bool converged = it > 1 && step.max_change_K < t.coupling_tolerance_K;
    if (!t.coupling || (converged && (with_clearance || !t.thermal_clearance))) break;
    if (it == t.coupling_max_iterations)
      throw SolverError("fem: the rig's thermo-mechanical coupling did not converge in " + std::to_string(it) +
                        " iterations (last change " + std::to_string(step.max_change_K) + " K at " +
                        std::to_string(step.power_W) + " W)");
    const std::vector<double> mapped = {step.inner_ring_K, step.balls_K, step.outer_ring_K};
    if (converged) {
      with_clearance = true;
      relax = AitkenRelaxation(t.aitken);
    }
    if (x.empty() || converged)
      x = mapped;
    else
      relax.update(x, mapped);
    // P2 sec. 2.3: the losses at the mean of the balls' and rings' temperatures.
    const double T_mean = (x[0] + x[1] + x[2]) / 3.0;
    CoupledFinalState next = coupled_state(c, "at iteration " + std::to_string(it + 1), x[0], x[1], x[2], T_mean,
                                           t.initial_K, with_clearance, false);
    at = std::move(next.hot);
    ml = std::move(next.source);
  }
  run.heat_W = ml.losses.total_W;
  const HeatPlacement placed = place_heat(ml.losses);
  run.energy = fem_ledger(*solution, 1.0, ml.losses,
                          {{"inner_contacts", placed.inner_contacts_W},
                           {"outer_contacts", placed.outer_contacts_W},
                           {"balls", placed.elements_W}});
  if (t.coupling) run.final_state = CoupledFinalState{at, ml};
  run.dofs = solution->dofs;
  run.cg_iterations = solution->linear_iterations;
  run.picard_iterations = solution->picard_iterations;
  run.energy_imbalance_relative = solution->energy_imbalance_relative;
  run.bodies = solution->bodies;
  run.surfaces = solution->surfaces;
  run.solution = std::move(solution);
  run.mesh = std::move(mesh);
  return run;
}

} // namespace rbsim
