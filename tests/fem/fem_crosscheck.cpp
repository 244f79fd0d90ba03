// Solves one of three fixed heat-conduction problems (planar, axisymmetric, 3D; two bodies; fixed temperature,
// convection, heat flux and volumetric heat) with rbsim's FEM on Q1 elements and writes the mesh, the boundary
// conditions and the nodal temperatures for tests/fem/calculix_crosscheck.py, which solves the same mesh with
// CalculiX. Usage: fem_crosscheck planar|axisymmetric|solid[:N]|needle[:LAYERS]|needle-layers[:LAYERS] OUT.json
// "needle" is P0's bearing (Table 1: 26 needles of 2 x 6.8 mm, pitch 16.61 mm, outer ring 24 mm wide 6.9 mm, shaft
// 17.3 mm long) meshed by Gmsh as
// rbsim's 3D model is (fem/gmsh_geometry), with constant coefficients so that CalculiX solves the same linear problem:
// its films as bodies (CalculiX has the same elements); "needle-layers" the same bearing and conditions with the films
// as gap layers (rbsim's default), compared with "needle" at the sample points both write (no CalculiX deck).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rbsim/fem/gmsh_geometry.hpp"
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
  bool layers = false;        // needle-layers: the films as gap layers
  std::vector<Point> samples; // needle: where both film models are compared
  std::size_t nodes = 0;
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
  } else if (which.rfind("needle", 0) == 0) {
    layers = which.rfind("needle-layers", 0) == 0;
    const std::size_t colon = which.find(':');
    NeedleSectionSpec spec;
    spec.shaft_radius_m = 0.5 * 14.61e-3;
    spec.pitch_radius_m = 0.5 * 16.61e-3;
    spec.needle_diameter_m = 2e-3;
    spec.outer_raceway_radius_m = 0.5 * 18.61e-3;
    spec.outer_radius_m = 12e-3;
    spec.needles = 26;
    spec.length_m = 6.8e-3;
    spec.ring_length_m = 6.9e-3;
    spec.shaft_length_m = 17.3e-3;
    spec.layers = colon != std::string::npos ? std::stoi(which.substr(colon + 1)) : 2;
    spec.film = layers ? ContactFilm::layer : ContactFilm::body;
    spec.size_m = 0.4e-3;
    // Contact half-widths of P0's order (50 um), heat in the contacts of the lower half.
    for (int j = 0; j < spec.needles; ++j) {
      spec.inner_half_width_m.push_back(5e-5);
      spec.outer_half_width_m.push_back(5e-5);
    }
    NeedleSection section = needle_bearing_section(spec);
    mesh = std::move(section.mesh);
    nodes = section.nodes;
    pb.materials = {{"shaft", {46.0, 0.0, {}}}, {"needles", {46.0, 0.0, {}}}, {"outer_ring", {46.0, 0.0, {}}}};
    for (int j = 0; j < spec.needles; ++j)
      for (const char* side : {"inner_contact_", "outer_contact_"}) {
        // The film's conductance across 2 um (h ~ 5e4 W/m^2K) and 1 W in each of the loaded contacts.
        const std::string name = side + std::to_string(j);
        const bool loaded = std::sin(2.0 * 3.14159265358979 * j / spec.needles) < 0.0;
        const double t = spec.film_thickness_m;
        if (layers) // the flat t off the raceway everywhere, the heat over its meshed area
          pb.gaps[name] = {name + "_raceway", 0.1 / t, loaded ? 1.0 / mesh.boundary_measure(name) : 0.0, 2.0 * t};
        else
          pb.materials[name] = {0.1, loaded ? 1.0 / mesh.body_measure(name) : 0.0, {}};
      }
    pb.boundaries = {{"outer_surface", film(60.0, 313.15)},
                     {"shaft_surface", film(800.0, 313.15)},
                     {"needle_surface", film(800.0, 313.15)},
                     {"outer_raceway", film(800.0, 313.15)},
                     {"end_faces", film(800.0, 313.15)}};
    if (!layers) pb.boundaries["contact_sides"] = film(800.0, 313.15);
    // Samples: radially through the loaded needle 19 (azimuth 263 deg) at mid-length and near an end, clear of the
    // 2 um films (inside a layer's gap there is no mesh).
    const double psi = 2.0 * 3.14159265358979 * 19 / spec.needles, ri = spec.shaft_radius_m;
    const double ro = spec.outer_raceway_radius_m, R = spec.outer_radius_m, t = spec.film_thickness_m;
    for (const double z : {0.5 * spec.length_m, 0.05 * spec.length_m})
      for (int k = 0; k < 60; ++k) {
        const double r = 0.5 * ri + (0.999 * R - 0.5 * ri) * k / 59.0;
        if (std::abs(r - (ri + 0.5 * t)) < 2.0 * t || std::abs(r - (ro - 0.5 * t)) < 2.0 * t) continue;
        samples.push_back({r * std::cos(psi), r * std::sin(psi), z});
      }
  } else {
    std::cerr << "fem_crosscheck: unknown problem " << which << "\n";
    return 2;
  }
  Options o;
  o.degree = 1;
  const auto t0 = std::chrono::steady_clock::now();
  const Solution s = solve_steady(mesh, pb, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json sampled = nlohmann::json::array();
  for (const Point& x : samples) sampled.push_back({x[0], x[1], x[2], s.at(x)});
  if (layers) { // no CalculiX deck: the field at the samples, the size and the times
    const nlohmann::json j = {
        {"samples", sampled},
        {"nodes", nodes},
        {"dofs", s.dofs},
        {"cg_iterations", s.linear_iterations},
        {"energy_imbalance_relative", s.energy_imbalance_relative},
        {"timing_s", {{"setup", s.setup_s}, {"assemble", s.assemble_s}, {"solve", s.solve_s}, {"solve_steady", wall}}}};
    std::ofstream(argv[2]) << j.dump() << '\n';
    return 0;
  }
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
  if (!samples.empty()) j["samples"] = sampled;
  std::ofstream(argv[2]) << j.dump() << '\n';
  return 0;
}
