// Solves one of three fixed heat-conduction problems (planar, axisymmetric, 3D; two bodies; fixed temperature,
// convection, heat flux and volumetric heat) with rbsim's FEM on Q1 elements and writes the mesh, the boundary
// conditions and the nodal temperatures for tests/fem/calculix_crosscheck.py, which solves the same mesh with
// CalculiX. Usage: fem_crosscheck planar|axisymmetric|solid OUT.json
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "rbsim/fem/heat_problem.hpp"

using namespace rbsim::fem;

namespace {

BoundaryCondition fixed(double T) {
  BoundaryCondition b;
  b.kind = BoundaryCondition::Kind::temperature;
  b.temperature_K = T;
  return b;
}
BoundaryCondition film(double h, double T) {
  BoundaryCondition b;
  b.kind = BoundaryCondition::Kind::convection;
  b.heat_transfer_W_per_m2K = h;
  b.temperature_K = T;
  return b;
}
BoundaryCondition flux(double q) {
  BoundaryCondition b;
  b.kind = BoundaryCondition::Kind::heat_flux;
  b.heat_flux_W_per_m2 = q;
  return b;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fem_crosscheck planar|axisymmetric|solid OUT.json\n";
    return 2;
  }
  const std::string which = argv[1];
  Mesh mesh;
  Problem pb;
  if (which == "planar") {
    // A steel ring strip (heat generated, heat flux from the contact below) under an aluminium housing strip.
    mesh = Mesh::rectangle(Geometry::planar, 0.0, 0.04, 0.0, 0.02, 40, 20);
    mesh.assign_body("housing", [](const Point& c) { return c[1] > 0.01; });
    mesh.assign_body("ring", [](const Point& c) { return c[1] < 0.01; });
    pb.materials = {{"ring", {45.0, 5e5, {}}}, {"housing", {160.0, 0.0, {}}}};
    pb.boundaries = {{"bottom", flux(2e4)}, {"top", film(80.0, 303.15)}, {"left", fixed(313.15)}};
  } else if (which == "axisymmetric") {
    mesh = Mesh::rectangle(Geometry::axisymmetric, 0.01, 0.03, 0.0, 0.02, 24, 24);
    mesh.assign_body("housing", [](const Point& c) { return c[0] > 0.02; });
    mesh.assign_body("ring", [](const Point& c) { return c[0] < 0.02; });
    pb.materials = {{"ring", {45.0, 2e5, {}}}, {"housing", {160.0, 0.0, {}}}};
    pb.boundaries = {
        {"left", flux(1e4)}, {"right", film(60.0, 298.15)}, {"bottom", fixed(313.15)}, {"top", film(20.0, 298.15)}};
  } else if (which.rfind("solid", 0) == 0) {
    // "solid" (12 cells per edge) or "solid:N" (N per edge: the benchmark of docs/performance.md).
    const int n = which.size() > 6 ? std::stoi(which.substr(6)) : 12;
    mesh = Mesh::box(0.02, 0.02, 0.02, n);
    mesh.assign_body("steel", [](const Point& c) { return c[0] < 0.01; });
    mesh.assign_body("body", [](const Point& c) { return c[0] >= 0.01; });
    pb.materials = {{"steel", {15.0, 1e6, {}}}, {"body", {45.0, 0.0, {}}}};
    pb.boundaries = {{"x0", fixed(300.0)}, {"z1", film(100.0, 290.0)}, {"y0", flux(5e3)}};
  } else {
    std::cerr << "fem_crosscheck: unknown problem " << which << "\n";
    return 2;
  }
  Options o;
  o.degree = 1;
  const auto t0 = std::chrono::steady_clock::now();
  const Solution s = solve_steady(mesh, pb, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string mesh_file = std::string(argv[2]) + ".mesh";
  s.write_exchange(mesh_file);
  std::ifstream in(mesh_file);
  nlohmann::json j = nlohmann::json::parse(in);
  std::remove(mesh_file.c_str());
  j["geometry"] = to_string(mesh.geometry());
  for (const auto& [name, id] : mesh.body_ids())
    j["materials"][std::to_string(id)] = {{"name", name},
                                          {"conductivity", pb.materials.at(name).conductivity_W_per_mK},
                                          {"heat", pb.materials.at(name).heat_W_per_m3}};
  for (const auto& [name, bc] : pb.boundaries) {
    const int id = mesh.boundary_ids().at(name);
    nlohmann::json b = {{"name", name}};
    switch (bc.kind) {
    case BoundaryCondition::Kind::temperature:
      b["kind"] = "temperature", b["T"] = bc.temperature_K;
      break;
    case BoundaryCondition::Kind::convection:
      b["kind"] = "convection", b["h"] = bc.heat_transfer_W_per_m2K, b["T"] = bc.temperature_K;
      break;
    case BoundaryCondition::Kind::heat_flux:
      b["kind"] = "heat_flux", b["q"] = bc.heat_flux_W_per_m2;
      break;
    }
    j["boundaries"][std::to_string(id)] = b;
  }
  j["energy_imbalance_relative"] = s.energy_imbalance_relative;
  j["timing_s"] = {{"setup", s.setup_s}, {"assemble", s.assemble_s}, {"solve", s.solve_s}, {"solve_steady", wall}};
  j["cg_iterations"] = s.linear_iterations;
  std::ofstream(argv[2]) << j.dump() << '\n';
  return 0;
}
