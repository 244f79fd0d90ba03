#pragma once
// deal.II side of fem::Mesh (only the fem sources include it).
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <map>
#include <memory>
#include <string>

#include "rbsim/fem/heat_problem.hpp"

namespace rbsim::fem {

struct Mesh::Impl {
  Geometry geometry = Geometry::planar;
  std::unique_ptr<dealii::Triangulation<2>> tria2;
  std::unique_ptr<dealii::Triangulation<3>> tria3;
  std::map<std::string, int> boundary_ids, body_ids;
  std::unique_ptr<dealii::PolarManifold<2>> polar; ///< annulus: curved boundaries and cells
};

} // namespace rbsim::fem
