#pragma once
// The fem stage (docs/theory/fem.md, "The bearing's field"): the temperature field of a full-complement needle
// bearing — its Gmsh cross-section (or the 3D extrusion) with every needle and contact film, the heat of each contact
// from the losses (or the averaged dynamics), oil and air convection from the correlation library with the settings of
// the [thermal] bearing network.
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rbsim/app/case.hpp"
#include "rbsim/coupling/coupling.hpp"
#include "rbsim/fem/heat_problem.hpp"

namespace rbsim {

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
  std::vector<std::string> warnings;
};

/// The field at the case's operating point with the heat of `ml` (per contact).
FemRun run_fem(const Case& c, const MechanicsAndLosses& ml);

} // namespace rbsim
