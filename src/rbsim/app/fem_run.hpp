#pragma once
// The fem stage (docs/theory/fem.md, "The bearing's field"): the temperature field of a full-complement needle
// bearing — its Gmsh cross-section (or the 3D extrusion) with every needle and contact film, the heat of each contact
// from the losses (or the averaged dynamics), oil and air convection from the correlation library with the settings of
// the [thermal] bearing network.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rbsim/coupling/coupling.hpp"
#include "rbsim/fem/heat_problem.hpp"
#include "rbsim/model/case.hpp"
#include "rbsim/model/energy_ledger.hpp"

namespace rbsim {

/// One step of the steady coupling of the rig model: the power the FEM was given and what it returned.
struct FemIteration {
  double power_W = 0.0;
  double max_change_K = 0.0; ///< largest change of a body mean or probe from the previous step
  double inner_ring_K = 0.0, balls_K = 0.0, outer_ring_K = 0.0; ///< body means (the losses' temperatures)
  std::vector<double> probes_K;                                 ///< in the order of FemRun::probe_names
  /// False in the first phase (viscosity feedback only, P2's iteration); true once the thermal clearance change
  /// (thermally induced preload) is in.
  bool with_clearance = false;
};

struct FemRun {
  std::string model; ///< "section" (per metre of length, scaled by the needle length) or "solid"
  std::size_t nodes = 0, cells = 0, dofs = 0;
  int cg_iterations = 0, picard_iterations = 0;
  double mesh_s = 0.0, solve_s = 0.0, energy_imbalance_relative = 0.0;
  double heat_W = 0.0;    ///< heat put into the solids (the bearing's, for the section too)
  std::string heat_model; ///< the losses model (or "dynamics") the heat came from
  std::map<std::string, fem::RangeStats> bodies, surfaces; ///< shaft, needles, outer_ring, contact_films; surfaces
  std::vector<std::array<double, 2>> path; ///< (radius m, T K) from the shaft centre through the most loaded needle
  double path_azimuth_rad = 0.0;
  std::shared_ptr<const fem::Mesh> mesh;         ///< the solution refers to it: declared first, destroyed last
  std::shared_ptr<const fem::Solution> solution; ///< for fem.vtu
  std::vector<std::string> probe_names;          ///< [fem.probes], in the case's order
  std::vector<double> probes_K;
  std::vector<FemIteration> iterations; ///< rig: the steady fixed point, one entry per FEM solve
  std::vector<std::string> warnings;
  EnergyLedger energy;                          ///< the bearing's (the section's scaled by the needle length)
  std::optional<CoupledFinalState> final_state; ///< rig with coupling: where the loop ended
};

/// The field at the case's operating point with the heat of `ml` (per contact); model "rig" runs `run_fem_rig`.
FemRun run_fem(const Case& c, const MechanicsAndLosses& ml);

/// The axisymmetric rig model (docs/theory/fem.md "The rig model"): bearings, spacers, shaft, housing and base plate,
/// heat on both raceways of each row, the case's [fem.boundary] conditions, and — with [thermal] coupling — P2's
/// steady iteration: FEM -> mean ring and ball temperatures -> viscosity -> losses -> FEM, until no body mean or
/// probe changes by the coupling tolerance. `first` is the heat at the case's own temperatures.
FemRun run_fem_rig(const Case& c, const MechanicsAndLosses& first);

/// Checks of a case's [fem] that need the model's layout but no mesh (run by the case loader): the rig's blocks, its
/// probes inside them, every [fem.boundary] name one the model can have (InputError naming the key).
void check_fem_case(const Case& c);

/// The ledger of a solved field: its sources and boundary outflows times `scale` (a section's length), against the
/// loss model's total.
EnergyLedger fem_ledger(const fem::Solution& solution, double scale, const LossReport& losses,
                        std::map<std::string, double> heat_in_by_body_W);

/// The field at each [fem.probes] point into `run` (InputError naming a probe outside the model).
void read_probes(const Case& c, const fem::Solution& solution, FemRun& run);

} // namespace rbsim
