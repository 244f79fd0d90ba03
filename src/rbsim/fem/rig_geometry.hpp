#pragma once
// Axisymmetric models of bearings in their surroundings (shaft, rings, ball set, spacers, housing, base plate), built
// with the Gmsh C++ API on its OpenCASCADE kernel from rectangles in the (r, z) half-plane (docs/theory/fem.md,
// "The rig model").
#include <string>
#include <vector>

#include "rbsim/fem/heat_problem.hpp"

namespace rbsim::fem {

/// One rectangle r0 <= r <= r1, z0 <= z <= z1 of a body. Blocks of one body may be several (both bearings' inner
/// rings are the body "inner_ring"); touching blocks are joined conformingly (perfect thermal contact).
struct RigBlock {
  std::string body;
  double r0 = 0.0, r1 = 0.0, z0 = 0.0, z1 = 0.0;
  double size_m = 0.0; ///< element size at this block's corners (0: the model's size)
};

struct RigSpec {
  std::vector<RigBlock> blocks;
  double size_m = 1e-3; ///< element size away from the refined blocks
};

/// The meshed model. Bodies are named as the blocks; every outer edge of a body is a surface named after the body
/// and the side the edge faces: "<body>_outer" (towards larger r), "<body>_bore" (smaller r), "<body>_left" (smaller
/// z), "<body>_right" (larger z). Edges on the axis r = 0 are not surfaces (symmetry).
struct RigModel {
  Mesh mesh;
  std::vector<std::string> surfaces; ///< the surface names, sorted
  std::size_t nodes = 0;
  double mesh_s = 0.0; ///< geometry and meshing wall time
};

/// Builds and meshes the model (quadrilaterals; x = r, y = z), the mesh taken from Gmsh's memory. Throws InputError
/// (naming `key`) for a degenerate or overlapping block.
RigModel axisymmetric_rig(const RigSpec& spec, const std::string& key);

} // namespace rbsim::fem
