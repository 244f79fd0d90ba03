#include "rbsim/app/fem_boundaries.hpp"

#include <cmath>

#include "rbsim/core/errors.hpp"

namespace rbsim {

namespace {

double surface_speed(const std::string& speed, const Case& c, const QuasiStaticResult& state) {
  if (speed == "inner") return c.operating.inner_speed_rad_s;
  if (speed == "outer") return c.operating.outer_speed_rad_s;
  if (speed == "cage") return state.cage_speed_rad_s;
  if (speed != "ball" || state.elements.empty()) return 0.0;
  double spin = 0.0;
  for (const ElementReport& e : state.elements) spin += std::abs(e.spin_speed_rad_s);
  return spin / static_cast<double>(state.elements.size());
}

} // namespace

fem::BoundaryCondition boundary_condition(const FemBoundarySpec& spec, const Case& c, const QuasiStaticResult& state) {
  fem::BoundaryCondition b;
  const double T = spec.temperature_K > 0.0 ? spec.temperature_K : c.thermal.ambient_K;
  b.temperature_K = T;
  if (spec.type == FemBoundarySpec::Type::temperature) {
    b.kind = fem::BoundaryCondition::Kind::temperature;
    return b;
  }
  b.kind = fem::BoundaryCondition::Kind::convection;
  SurfaceConvection air = spec.air;
  air.speed_rad_s = surface_speed(spec.speed, c, state);
  if (air.kind == SurfaceConvection::Kind::fixed)
    b.heat_transfer_W_per_m2K = air.fixed_W_per_m2K;
  else
    b.h_of_T_K = [air, T](double Ts) { return air_heat_transfer_coefficient(air, Ts, T); };
  b.emissivity = spec.emissivity;
  return b;
}

void apply_case_boundaries(const Case& c, const QuasiStaticResult& state, const fem::Mesh& mesh,
                           fem::Problem& problem) {
  const auto& ids = mesh.boundary_ids();
  for (const auto& [surface, spec] : c.fem.boundaries) {
    if (ids.count(surface) == 0) {
      std::string known;
      for (const auto& [name, id] : ids) known += (known.empty() ? "" : ", ") + name;
      throw InputError("fem.boundary." + surface,
                       "the " + c.fem.model + " model has no surface '" + surface + "' (its surfaces: " + known + ")");
    }
    if (spec.type == FemBoundarySpec::Type::insulated)
      problem.boundaries.erase(surface);
    else
      problem.boundaries[surface] = boundary_condition(spec, c, state);
  }
}

std::vector<std::string> insulated_surfaces(const fem::Mesh& mesh, const fem::Problem& problem) {
  std::vector<std::string> out;
  for (const auto& [name, id] : mesh.boundary_ids())
    if (problem.boundaries.count(name) == 0) out.push_back(name);
  return out;
}

} // namespace rbsim
