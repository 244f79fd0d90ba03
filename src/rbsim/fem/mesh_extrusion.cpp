// A planar section extruded into a solid of hexahedra, each body over its own axial extent (Mesh::extruded;
// docs/theory/fem.md, "Geometry"). The section's cells are consistently ordered (deal.II's 2D triangulation), and
// every hexahedron is a section cell's quadrilateral below and the same above, so the solid is consistently ordered
// by construction: no 3D mesher, no 3D reordering (which alone took 1.3-1.6 s of P0's 3D case).
#include <deal.II/grid/tria.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "rbsim/core/errors.hpp"
#include "rbsim/fem/mesh_impl.hpp"

namespace rbsim::fem {

namespace {

/// A body's axial levels, ascending: the common layers over [0, L], and the overhang's below and above.
std::vector<double> levels_of(double length, int layers, double overhang) {
  std::vector<double> z;
  const int n = overhang_layers(length, layers, overhang);
  for (int k = n; k >= 1; --k) z.push_back(-overhang * k / n);
  for (int k = 0; k <= layers; ++k) z.push_back(length * k / layers);
  for (int k = 1; k <= n; ++k) z.push_back(length + overhang * k / n);
  return z;
}

} // namespace

Mesh Mesh::extruded(const Mesh& section, const Extrusion& e) {
  const Impl& in = section.impl();
  if (!in.tria2 || in.geometry != Geometry::planar) throw ModelError("fem: only a planar section can be extruded");
  if (!(e.length_m > 0.0) || e.layers < 1)
    throw InputError("fem.layers", "an extrusion needs a positive length and at least one layer");
  const dealii::Triangulation<2>& tria = *in.tria2;

  Mesh m;
  m.impl_->geometry = Geometry::solid;
  m.impl_->body_ids = in.body_ids;
  m.impl_->boundary_ids = in.boundary_ids;
  std::map<int, std::string> body_name, boundary_name;
  for (const auto& [name, id] : in.body_ids) body_name[id] = name;
  for (const auto& [name, id] : in.boundary_ids) boundary_name[id] = name;
  for (const auto& [name, id] : e.added_boundaries) {
    if (const auto it = boundary_name.find(id); it != boundary_name.end() && it->second != name)
      throw ModelError("fem: the extrusion's surface \"" + name + "\" takes the id of \"" + it->second + "\"");
    m.impl_->boundary_ids[name] = id;
  }
  const auto section_surface = [&](dealii::types::boundary_id id) {
    const auto it = boundary_name.find(static_cast<int>(id));
    if (it == boundary_name.end())
      throw ModelError("fem: an edge of the section has no surface name (id " + std::to_string(id) + ")");
    return it->second;
  };
  const auto id_of = [&](const std::string& name) {
    const auto it = m.impl_->boundary_ids.find(name);
    if (it == m.impl_->boundary_ids.end())
      throw ModelError("fem: the extrusion names a surface \"" + name + "\" it was not given an id for");
    return static_cast<dealii::types::boundary_id>(it->second);
  };
  for (const auto& [name, h] : e.overhang_m)
    if (in.body_ids.count(name) == 0) throw ModelError("fem: the extrusion extends a body \"" + name + "\" not in it");

  // Every body's levels as indices into the sorted levels of all bodies (the common ones are the same numbers).
  std::map<int, std::vector<double>> z_of;
  std::vector<double> all;
  for (const auto& [id, name] : body_name) {
    const auto h = e.overhang_m.find(name);
    z_of[id] = levels_of(e.length_m, e.layers, h == e.overhang_m.end() ? 0.0 : h->second);
    all.insert(all.end(), z_of[id].begin(), z_of[id].end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  std::map<int, std::vector<std::size_t>> level_of;
  for (const auto& [id, z] : z_of)
    for (const double v : z)
      level_of[id].push_back(static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), v) - all.begin()));
  const std::size_t bottom = static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), 0.0) - all.begin());
  const std::size_t top = static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), e.length_m) - all.begin());

  // The solid's node count before anything of its size is allocated: a section vertex is one node per level of the
  // bodies around it.
  std::vector<std::vector<int>> bodies_at(tria.n_vertices());
  for (const auto& cell : tria.active_cell_iterators()) {
    if (level_of.count(static_cast<int>(cell->material_id())) == 0)
      throw ModelError("fem: a cell of the section belongs to no named body (id " +
                       std::to_string(static_cast<int>(cell->material_id())) + ")");
    for (const unsigned v : cell->vertex_indices()) {
      std::vector<int>& around = bodies_at[cell->vertex_index(v)];
      if (std::find(around.begin(), around.end(), static_cast<int>(cell->material_id())) == around.end())
        around.push_back(static_cast<int>(cell->material_id()));
    }
  }
  std::map<std::vector<int>, std::size_t> levels_around;
  std::size_t nodes = 0;
  for (std::vector<int>& around : bodies_at) {
    std::sort(around.begin(), around.end());
    auto [it, fresh] = levels_around.try_emplace(around, 0);
    if (fresh) {
      std::vector<std::size_t> levels;
      for (const int id : around) levels.insert(levels.end(), level_of.at(id).begin(), level_of.at(id).end());
      std::sort(levels.begin(), levels.end());
      it->second = static_cast<std::size_t>(std::unique(levels.begin(), levels.end()) - levels.begin());
    }
    nodes += it->second;
  }
  check_memory(nodes, 3, 1, e.size_key);

  std::unordered_map<std::size_t, unsigned> vertex_at; // section vertex * levels + level -> the solid's vertex
  vertex_at.reserve(nodes);
  std::vector<dealii::Point<3>> vertices;
  vertices.reserve(nodes);
  const auto vertex = [&](unsigned v, std::size_t level) {
    const auto [it, fresh] = vertex_at.try_emplace(v * all.size() + level, static_cast<unsigned>(vertices.size()));
    if (fresh) {
      const dealii::Point<2>& p = tria.get_vertices()[v];
      vertices.emplace_back(p[0], p[1], all[level]);
    }
    return it->second;
  };
  std::vector<dealii::CellData<3>> cells;
  dealii::SubCellData faces;
  const auto add_face = [&](const std::array<unsigned, 4>& v, dealii::types::boundary_id id) {
    dealii::CellData<2> quad;
    for (unsigned i = 0; i < 4; ++i) quad.vertices[i] = v[i];
    quad.boundary_id = id;
    faces.boundary_quads.push_back(std::move(quad));
  };
  const dealii::types::boundary_id end_id = id_of(e.end_faces);
  for (const auto& cell : tria.active_cell_iterators()) {
    const int body = static_cast<int>(cell->material_id());
    const std::vector<std::size_t>& levels = level_of.at(body);
    std::array<unsigned, 4> v2{};
    for (unsigned i = 0; i < 4; ++i) v2[i] = cell->vertex_index(i);
    for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
      dealii::CellData<3> c;
      for (unsigned i = 0; i < 4; ++i)
        c.vertices[i] = vertex(v2[i], levels[k]), c.vertices[4 + i] = vertex(v2[i], levels[k + 1]);
      c.material_id = cell->material_id();
      cells.push_back(std::move(c));
    }
    // The column's two ends.
    for (const std::size_t level : {levels.front(), levels.back()})
      add_face({vertex(v2[0], level), vertex(v2[1], level), vertex(v2[2], level), vertex(v2[3], level)}, end_id);
    // Its sides: a side is outside where the section's edge is a boundary or the neighbour's body ends.
    for (const unsigned f : cell->face_indices()) {
      const bool edge_outside = cell->at_boundary(f);
      const std::vector<std::size_t>* across =
          edge_outside ? nullptr : &level_of.at(static_cast<int>(cell->neighbor(f)->material_id()));
      const unsigned a = cell->face(f)->vertex_index(0), b = cell->face(f)->vertex_index(1);
      for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
        const std::size_t lo = levels[k], hi = levels[k + 1];
        if (across != nullptr && across->front() <= lo && hi <= across->back()) {
          if (!std::binary_search(across->begin(), across->end(), lo) ||
              !std::binary_search(across->begin(), across->end(), hi))
            throw ModelError("fem: the bodies \"" + body_name.at(body) + "\" and \"" +
                             body_name.at(static_cast<int>(cell->neighbor(f)->material_id())) +
                             "\" touch but are extended by different layers");
          continue;
        }
        const std::string in_section = edge_outside ? section_surface(cell->face(f)->boundary_id()) : "";
        const bool common = bottom <= lo && hi <= top;
        if (common && in_section.empty())
          throw ModelError("fem: an inner edge of the section came out on the surface of the extrusion");
        if (!common && !e.beyond)
          throw ModelError("fem: the extrusion does not say what a body's side beyond its ends is");
        const std::string name = common ? in_section : e.beyond(body_name.at(body), in_section);
        add_face({vertex(a, lo), vertex(b, lo), vertex(a, hi), vertex(b, hi)}, id_of(name));
      }
    }
  }
  m.impl_->tria3 = std::make_unique<dealii::Triangulation<3>>();
  m.impl_->tria3->create_triangulation(vertices, cells, faces);
  return m;
}

} // namespace rbsim::fem
