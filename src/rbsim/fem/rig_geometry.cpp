#include "rbsim/fem/rig_geometry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "rbsim/core/errors.hpp"
#include "rbsim/fem/gmsh_session.hpp"

namespace rbsim::fem {

namespace {

namespace occ = gmsh::model::occ;

void check_blocks(const RigSpec& s, const std::string& key) {
  if (!(s.size_m > 0.0)) throw InputError(key, "the element size must be positive");
  for (std::size_t a = 0; a < s.blocks.size(); ++a) {
    const RigBlock& b = s.blocks[a];
    if (!(b.r0 >= 0.0 && b.r1 > b.r0 && b.z1 > b.z0))
      throw InputError(key, "block " + std::to_string(a) + " of body '" + b.body + "' is empty or reaches r < 0");
    for (std::size_t c = 0; c < a; ++c) {
      const RigBlock& o = s.blocks[c];
      // Overlap of interiors (touching edges are wanted), with a relative tolerance.
      const double eps = 1e-9 * std::max({b.r1, o.r1, std::abs(b.z1), std::abs(o.z1), 1e-3});
      if (std::min(b.r1, o.r1) - std::max(b.r0, o.r0) > eps && std::min(b.z1, o.z1) - std::max(b.z0, o.z0) > eps)
        throw InputError(key, "bodies '" + b.body + "' and '" + o.body + "' overlap");
    }
  }
}

RigModel build(const RigSpec& s) {
  const auto t0 = std::chrono::steady_clock::now();
  GmshSession session;
  gmsh::model::add("rig");
  gmsh::vectorpair inputs;
  for (const RigBlock& b : s.blocks)
    inputs.push_back({2, occ::addRectangle(b.r0, b.z0, 0.0, b.r1 - b.r0, b.z1 - b.z0)});
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  occ::fragment(inputs, {}, out, map);
  occ::synchronize();
  // Each block's pieces belong to its body; the element size of a block is set at its pieces' corners.
  std::map<int, std::string> body_of; // surface -> body
  std::map<int, double> point_size;   // point -> element size
  for (std::size_t k = 0; k < s.blocks.size(); ++k) {
    const double size = s.blocks[k].size_m > 0.0 ? std::min(s.blocks[k].size_m, s.size_m) : s.size_m;
    for (const auto& [d, tag] : map[k]) {
      body_of[tag] = s.blocks[k].body;
      gmsh::vectorpair corners;
      gmsh::model::getBoundary({{d, tag}}, corners, false, false, true);
      for (const auto& [pd, point] : corners) {
        auto [it, fresh] = point_size.try_emplace(point, size);
        if (!fresh) it->second = std::min(it->second, size);
      }
    }
  }
  for (const auto& [point, size] : point_size) gmsh::model::mesh::setSize({{0, point}}, size);
  gmsh::option::setNumber("Mesh.MeshSizeMax", s.size_m);
  std::map<std::string, std::vector<int>> bodies;
  for (const auto& [tag, body] : body_of) bodies[body].push_back(tag);
  int phys = 1;
  std::map<std::string, int> body_phys;
  for (const auto& [name, tags] : bodies) {
    body_phys[name] = phys;
    gmsh::model::addPhysicalGroup(2, tags, phys);
    gmsh::model::setPhysicalName(2, phys++, name);
  }
  // Outer edges: an edge with one adjacent surface, named by its body and the side it faces.
  std::map<std::string, std::vector<int>> surfaces;
  gmsh::vectorpair curves;
  gmsh::model::getEntities(curves, 1);
  for (const auto& [d, tag] : curves) {
    std::vector<int> up, down;
    gmsh::model::getAdjacencies(d, tag, up, down);
    if (up.size() != 1) continue;
    const auto owner = body_of.find(up[0]);
    if (owner == body_of.end()) continue;
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0, X0 = 0, Y0 = 0, Z0 = 0, X1 = 0, Y1 = 0, Z1 = 0;
    gmsh::model::getBoundingBox(d, tag, x0, y0, z0, x1, y1, z1);
    gmsh::model::getBoundingBox(2, up[0], X0, Y0, Z0, X1, Y1, Z1);
    // OpenCASCADE pads bounding boxes by its tolerance (~1e-7 m): compare with a fraction of the sizes.
    const double tol = 1e-3 * std::max(X1 - X0, Y1 - Y0);
    const bool along_z = x1 - x0 < tol; // an edge of constant r
    if (along_z && x1 < tol) continue;  // the axis
    const std::string side = along_z ? (0.5 * (x0 + x1) > 0.5 * (X0 + X1) ? "_outer" : "_bore")
                                     : (0.5 * (y0 + y1) < 0.5 * (Y0 + Y1) ? "_left" : "_right");
    surfaces[owner->second + side].push_back(tag);
  }
  RigModel model;
  for (const auto& [name, tags] : surfaces) {
    gmsh::model::addPhysicalGroup(1, tags, phys);
    gmsh::model::setPhysicalName(1, phys++, name);
    model.surfaces.push_back(name);
  }
  model.nodes = mesh_model(2, "fem.size");
  model.mesh = Mesh::from_gmsh_model(Geometry::axisymmetric);
  model.mesh_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return model;
}

} // namespace

RigModel axisymmetric_rig(const RigSpec& spec, const std::string& key) {
  check_blocks(spec, key);
  RigModel model;
  try {
    const std::scoped_lock gmsh_lock(fem_library_lock());
    model = build(spec);
  } catch (const std::string& gmsh_error) { // Gmsh reports its errors as strings
    throw ModelError("fem: Gmsh failed building the rig model: " + gmsh_error);
  }
  return model;
}

} // namespace rbsim::fem
