#pragma once
// The case's [fem.boundary] entries as boundary conditions of a meshed model (docs/case-file.md): named surfaces
// checked against the mesh, speeds resolved at the operating point, P2's air correlations as h(T).
#include <string>
#include <vector>

#include "rbsim/fem/heat_problem.hpp"
#include "rbsim/model/case.hpp"

namespace rbsim {

/// The condition one entry describes at the case's operating point (`state` gives the cage and ball speeds).
fem::BoundaryCondition boundary_condition(const FemBoundarySpec& spec, const Case& c, const QuasiStaticResult& state);

/// Sets every [fem.boundary] entry on `problem` (replacing a model's default for that surface). A surface the mesh
/// does not have is an InputError naming fem.boundary.<surface> and listing the model's surfaces.
void apply_case_boundaries(const Case& c, const QuasiStaticResult& state, const fem::Mesh& mesh, fem::Problem& problem);

/// Surfaces of the mesh left without a condition (insulated), for a warning.
std::vector<std::string> insulated_surfaces(const fem::Mesh& mesh, const fem::Problem& problem);

} // namespace rbsim
