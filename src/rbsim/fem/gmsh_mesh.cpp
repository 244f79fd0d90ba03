// The meshed model of the current Gmsh session as a fem::Mesh, taken from memory: its nodes, its quadrilaterals (2D)
// or hexahedra (3D) and their physical groups - no .msh file written and read back (issue 18; docs/theory/fem.md,
// "Geometry").
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <algorithm>
#include <gmsh.h>
#include <limits>
#include <string>
#include <vector>

#include "rbsim/core/errors.hpp"
#include "rbsim/fem/mesh_impl.hpp"

namespace rbsim::fem {

namespace {

/// Gmsh numbers a quadrilateral's (hexahedron's) vertices round each face, deal.II lexicographically.
constexpr unsigned gmsh_to_lexicographic[8] = {0, 1, 3, 2, 4, 5, 7, 6};

template <int dim> void build_triangulation(dealii::Triangulation<dim>& tria) {
  std::vector<std::size_t> node_tags;
  std::vector<double> xyz, parametric;
  gmsh::model::mesh::getNodes(node_tags, xyz, parametric, -1, -1, false, false);
  constexpr unsigned absent = std::numeric_limits<unsigned>::max();
  std::vector<unsigned> vertex_of(node_tags.empty() ? 1 : *std::max_element(node_tags.begin(), node_tags.end()) + 1,
                                  absent);
  std::vector<dealii::Point<dim>> vertices(node_tags.size());
  for (std::size_t k = 0; k < node_tags.size(); ++k) {
    vertex_of[node_tags[k]] = static_cast<unsigned>(k);
    for (int d = 0; d < dim; ++d) vertices[k][d] = xyz[3 * k + d];
  }
  // Gmsh's element types: 1 line, 3 quadrilateral, 5 hexahedron.
  constexpr int cell_type = dim == 2 ? 3 : 5, face_type = dim == 2 ? 1 : 3;
  std::vector<dealii::CellData<dim>> cells;
  dealii::SubCellData faces;
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities);
  for (const auto& [entity_dim, entity] : entities) {
    if (entity_dim != dim && entity_dim != dim - 1) continue;
    std::vector<int> groups;
    gmsh::model::getPhysicalGroupsForEntity(entity_dim, entity, groups);
    if (groups.empty()) continue; // not part of the model (Gmsh writes only grouped elements, too)
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> element_tags, element_nodes;
    gmsh::model::mesh::getElements(types, element_tags, element_nodes, entity_dim, entity);
    const bool cell = entity_dim == dim;
    const unsigned n = cell ? (1u << dim) : (1u << (dim - 1));
    for (std::size_t k = 0; k < types.size(); ++k) {
      if (types[k] != (cell ? cell_type : face_type))
        throw ModelError("fem: Gmsh meshed entity (" + std::to_string(entity_dim) + ", " + std::to_string(entity) +
                         ") with elements of type " + std::to_string(types[k]) +
                         ", not the quadrilaterals or hexahedra the solver needs");
      const std::vector<std::size_t>& nodes = element_nodes[k];
      for (std::size_t e = 0; e < element_tags[k].size(); ++e) {
        const auto vertex = [&](unsigned i) {
          const unsigned v = vertex_of.at(nodes[e * n + i]);
          if (v == absent) throw ModelError("fem: a Gmsh element refers to a node the mesh lacks");
          return v;
        };
        if (cell) {
          dealii::CellData<dim> c;
          for (unsigned i = 0; i < n; ++i) c.vertices[gmsh_to_lexicographic[i]] = vertex(i);
          c.material_id = static_cast<dealii::types::material_id>(groups.front());
          cells.push_back(std::move(c));
        } else if constexpr (dim == 2) {
          dealii::CellData<1> line;
          for (unsigned i = 0; i < n; ++i) line.vertices[i] = vertex(i);
          line.boundary_id = static_cast<dealii::types::boundary_id>(groups.front());
          faces.boundary_lines.push_back(std::move(line));
        } else {
          dealii::CellData<2> quad;
          for (unsigned i = 0; i < n; ++i) quad.vertices[gmsh_to_lexicographic[i]] = vertex(i);
          quad.boundary_id = static_cast<dealii::types::boundary_id>(groups.front());
          faces.boundary_quads.push_back(std::move(quad));
        }
      }
    }
  }
  if (cells.empty()) throw ModelError("fem: the Gmsh model has no meshed " + std::to_string(dim) + "D physical group");
  dealii::GridTools::delete_unused_vertices(vertices, cells, faces);
  dealii::GridTools::invert_cells_with_negative_measure(vertices, cells);
  dealii::GridTools::consistently_order_cells(cells);
  tria.create_triangulation(vertices, cells, faces);
}

} // namespace

Mesh Mesh::from_gmsh_model(Geometry g) {
  Mesh m;
  m.impl_->geometry = g;
  const int dim = g == Geometry::solid ? 3 : 2;
  // Physical names -> ids (the physical tags are the material and boundary ids).
  for (int d : {dim, dim - 1}) {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, d);
    for (const auto& [gd, tag] : groups) {
      std::string name;
      gmsh::model::getPhysicalName(gd, tag, name);
      if (name.empty()) name = "group_" + std::to_string(tag);
      (d == dim ? m.impl_->body_ids : m.impl_->boundary_ids)[name] = tag;
    }
  }
  if (dim == 3) {
    m.impl_->tria3 = std::make_unique<dealii::Triangulation<3>>();
    build_triangulation(*m.impl_->tria3);
  } else {
    m.impl_->tria2 = std::make_unique<dealii::Triangulation<2>>();
    build_triangulation(*m.impl_->tria2);
  }
  return m;
}

} // namespace rbsim::fem
