#pragma once
// Gmsh session and quadrilateral meshing shared by the geometry builders (fem/gmsh_geometry, fem/rig_geometry); only
// fem sources include it.
#include <gmsh.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "rbsim/fem/heat_problem.hpp"

namespace rbsim::fem {

/// Gmsh is a process-wide singleton: initialised for one build, finalised on every exit path. RBSIM_GMSH_VERBOSE in
/// the environment shows Gmsh's own messages (to diagnose a failed meshing step).
struct GmshSession {
  GmshSession() {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", std::getenv("RBSIM_GMSH_VERBOSE") != nullptr ? 1 : 0);
    // Quadrilaterals (hexahedra by extrusion) for deal.II: frontal-Delaunay triangles recombined by the blossom
    // full-quad algorithm (8, the quad variant of the frontal mesher, crashes in Gmsh 4.8).
    gmsh::option::setNumber("Mesh.Algorithm", 6);
    gmsh::option::setNumber("Mesh.RecombineAll", 1);
    gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 2);
    gmsh::option::setNumber("Mesh.ElementOrder", 1);
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  }
  ~GmshSession() { gmsh::finalize(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

/// Meshes the model in `dim` dimensions, refuses (InputError naming `size_key`) a mesh whose solve would not fit in
/// memory and returns the node count (the mesh is then taken from memory, Mesh::from_gmsh_model).
inline std::size_t mesh_model(int dim, const std::string& size_key) {
  gmsh::model::mesh::generate(dim);
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(node_tags, coords, parametric);
  check_memory(node_tags.size(), dim, 1, size_key);
  return node_tags.size();
}

} // namespace rbsim::fem
