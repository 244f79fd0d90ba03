#pragma once
// deal.II side of fem::Mesh (only the fem sources include it).
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "rbsim/fem/heat_problem.hpp"

namespace rbsim::fem {

struct Mesh::Impl {
  Geometry geometry = Geometry::planar;
  std::unique_ptr<dealii::Triangulation<2>> tria2;
  std::unique_ptr<dealii::Triangulation<3>> tria3;
  std::map<std::string, int> boundary_ids, body_ids;
  std::unique_ptr<dealii::PolarManifold<2>> polar; ///< annulus: curved boundaries and cells

  /// Every body's and boundary's measure by id, summed in one pass over the cells on the first question
  /// (Mesh::body_measure, boundary_measure: P0's 3D section asks for 53 of them) and forgotten when the mesh changes.
  struct Measures {
    std::map<int, double> body, boundary;
  };
  mutable std::mutex measures_lock;
  mutable std::unique_ptr<const Measures> measures;
};

} // namespace rbsim::fem
