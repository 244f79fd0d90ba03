#include <deal.II/grid/grid_generator.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <gmsh.h>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/fem/mesh_impl.hpp"

namespace rbsim::fem {

const char* to_string(Geometry g) {
  switch (g) {
  case Geometry::planar:
    return "planar";
  case Geometry::axisymmetric:
    return "axisymmetric";
  case Geometry::solid:
    return "solid";
  }
  return "unknown";
}

std::mutex& fem_library_lock() {
  static std::mutex lock;
  return lock;
}

Mesh::Mesh() : impl_(std::make_unique<Impl>()) {}
Mesh::~Mesh() = default;
Mesh::Mesh(Mesh&&) noexcept = default;
Mesh& Mesh::operator=(Mesh&&) noexcept = default;

Mesh Mesh::rectangle(Geometry g, double x0, double x1, double y0, double y1, int nx, int ny) {
  check_memory(estimated_dofs(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 2, 1), 2, 1,
               "fem.mesh_size");
  if (g == Geometry::solid) throw ModelError("fem: a rectangle is a 2D (planar or axisymmetric) domain");
  if (g == Geometry::axisymmetric && x0 < 0.0) throw ModelError("fem: an axisymmetric domain has r >= 0");
  Mesh m;
  m.impl_->geometry = g;
  m.impl_->tria2 = std::make_unique<dealii::Triangulation<2>>();
  dealii::GridGenerator::subdivided_hyper_rectangle(*m.impl_->tria2,
                                                    {static_cast<unsigned>(nx), static_cast<unsigned>(ny)},
                                                    dealii::Point<2>(x0, y0), dealii::Point<2>(x1, y1), true);
  // colorize numbers the faces and also the cells by octant: one body here.
  for (auto& cell : m.impl_->tria2->active_cell_iterators()) cell->set_material_id(0);
  m.impl_->boundary_ids = {{"left", 0}, {"right", 1}, {"bottom", 2}, {"top", 3}};
  m.impl_->body_ids = {{"body", 0}};
  return m;
}

Mesh Mesh::box(double a, double b, double c, int n) {
  const auto cells = static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  check_memory(estimated_dofs(cells, 3, 1), 3, 1, "fem.mesh_size");
  Mesh m;
  m.impl_->geometry = Geometry::solid;
  m.impl_->tria3 = std::make_unique<dealii::Triangulation<3>>();
  const auto u = static_cast<unsigned>(n);
  dealii::GridGenerator::subdivided_hyper_rectangle(*m.impl_->tria3, {u, u, u}, dealii::Point<3>(0.0, 0.0, 0.0),
                                                    dealii::Point<3>(a, b, c), true);
  for (auto& cell : m.impl_->tria3->active_cell_iterators()) cell->set_material_id(0);
  m.impl_->boundary_ids = {{"x0", 0}, {"x1", 1}, {"y0", 2}, {"y1", 3}, {"z0", 4}, {"z1", 5}};
  m.impl_->body_ids = {{"body", 0}};
  return m;
}

Mesh Mesh::annulus(double ri, double ro, int around, int radial) {
  if (!(ri > 0.0 && ro > ri)) throw ModelError("fem: an annulus needs 0 < inner radius < outer radius");
  Mesh m;
  m.impl_->geometry = Geometry::planar;
  m.impl_->tria2 = std::make_unique<dealii::Triangulation<2>>();
  dealii::GridGenerator::hyper_shell(*m.impl_->tria2, dealii::Point<2>(), ri, ro, static_cast<unsigned>(around), true);
  // hyper_shell attaches a spherical manifold (id 0) to every cell; radial refinement keeps it.
  for (int k = 1; k < radial; k *= 2) m.impl_->tria2->refine_global(1);
  m.impl_->boundary_ids = {{"inner", 0}, {"outer", 1}};
  m.impl_->body_ids = {{"body", 0}};
  return m;
}

Mesh Mesh::from_gmsh(const std::string& path, Geometry g) {
  if (!std::ifstream(path)) throw InputError("fem.mesh", "cannot read the mesh file " + path);
  const std::scoped_lock gmsh_lock(fem_library_lock());
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  try {
    gmsh::open(path);
    Mesh m = from_gmsh_model(g);
    gmsh::finalize();
    return m;
  } catch (const std::string& gmsh_error) { // Gmsh reports its errors as strings
    gmsh::finalize();
    throw InputError("fem.mesh", "Gmsh cannot read " + path + ": " + gmsh_error);
  } catch (...) {
    gmsh::finalize();
    throw;
  }
}

void Mesh::refine_globally(int times) {
  const std::size_t after = cells() * static_cast<std::size_t>(std::pow(2.0, dimension() * times));
  check_memory(estimated_dofs(after, dimension(), 1), dimension(), 1, "fem.refinements");
  if (impl_->tria2) impl_->tria2->refine_global(static_cast<unsigned>(times));
  if (impl_->tria3) impl_->tria3->refine_global(static_cast<unsigned>(times));
  impl_->measures.reset();
}

void Mesh::assign_body(const std::string& name, const std::function<bool(const Point& centre)>& inside) {
  int id = 0;
  if (const auto it = impl_->body_ids.find(name); it != impl_->body_ids.end()) {
    id = it->second;
  } else {
    for (const auto& [n, k] : impl_->body_ids) id = std::max(id, k + 1);
    impl_->body_ids[name] = id;
  }
  const auto apply = [&](auto& tria) {
    for (auto& cell : tria.active_cell_iterators()) {
      const auto c = cell->center();
      Point p{0.0, 0.0, 0.0};
      for (unsigned d = 0; d < c.dimension; ++d) p[d] = c[d];
      if (inside(p)) cell->set_material_id(static_cast<dealii::types::material_id>(id));
    }
  };
  if (impl_->tria2) apply(*impl_->tria2);
  if (impl_->tria3) apply(*impl_->tria3);
  impl_->measures.reset();
  // A body left without cells is dropped: every listed body has a material to find.
  std::map<int, bool> used;
  const auto mark = [&](auto& tria) {
    for (auto& cell : tria.active_cell_iterators()) used[static_cast<int>(cell->material_id())] = true;
  };
  if (impl_->tria2) mark(*impl_->tria2);
  if (impl_->tria3) mark(*impl_->tria3);
  for (auto it = impl_->body_ids.begin(); it != impl_->body_ids.end();)
    it = used.count(it->second) ? std::next(it) : impl_->body_ids.erase(it);
}

namespace {
/// Volume swept by a straight-edged quadrilateral (r, z) about the axis: 2 pi times its first moment about the axis,
/// int r dA, exact by the polygon formula (Pappus). Equal to the solver's Gauss quadrature of 2 pi r over the bilinear
/// cell, so that a source density of power / volume integrates to the power to round-off.
template <class Cell> double revolved_volume(const Cell& cell) {
  if constexpr (Cell::AccessorType::dimension != 2) {
    return cell->measure();
  } else {
    constexpr unsigned polygon[4] = {0, 1, 3, 2}; // deal.II's lexicographic vertex numbering, walked round
    double moment = 0.0;
    for (unsigned k = 0; k < 4; ++k) {
      const auto& a = cell->vertex(polygon[k]);
      const auto& b = cell->vertex(polygon[(k + 1) % 4]);
      moment += (a[0] + b[0]) * (a[0] * b[1] - b[0] * a[1]);
    }
    return 2.0 * constants::pi * std::abs(moment) / 6.0;
  }
}

/// The measures of every body and boundary in one pass over the active cells of whichever triangulation the mesh
/// holds (Pappus for the straight edges of an axisymmetric section: 2 pi times the edge's centroid radius).
Mesh::Impl::Measures measure_all(const Mesh::Impl& m) {
  Mesh::Impl::Measures out;
  const bool axi = m.geometry == Geometry::axisymmetric;
  const auto add = [&](const auto& tria) {
    for (const auto& cell : tria.active_cell_iterators()) {
      out.body[static_cast<int>(cell->material_id())] += axi ? revolved_volume(cell) : cell->measure();
      for (const auto& face : cell->face_iterators())
        if (face->at_boundary())
          out.boundary[static_cast<int>(face->boundary_id())] +=
              face->measure() * (axi ? 2.0 * constants::pi * face->center()[0] : 1.0);
    }
  };
  if (m.tria2) add(*m.tria2);
  if (m.tria3) add(*m.tria3);
  return out;
}

const Mesh::Impl::Measures& measures_of(const Mesh::Impl& m) {
  const std::scoped_lock lock(m.measures_lock);
  if (!m.measures) m.measures = std::make_unique<const Mesh::Impl::Measures>(measure_all(m));
  return *m.measures;
}

double measure_of(const std::map<int, double>& measures, int id) {
  const auto it = measures.find(id);
  return it == measures.end() ? 0.0 : it->second;
}

} // namespace

double Mesh::body_measure(const std::string& name) const {
  const auto it = impl_->body_ids.find(name);
  if (it == impl_->body_ids.end()) throw InputError("fem.bodies", "the mesh has no body \"" + name + "\"");
  return measure_of(measures_of(*impl_).body, it->second);
}

double Mesh::boundary_measure(const std::string& name) const {
  const auto it = impl_->boundary_ids.find(name);
  if (it == impl_->boundary_ids.end()) throw InputError("fem.boundaries", "the mesh has no boundary \"" + name + "\"");
  return measure_of(measures_of(*impl_).boundary, it->second);
}

Geometry Mesh::geometry() const { return impl_->geometry; }
int Mesh::dimension() const { return impl_->tria3 ? 3 : 2; }
std::size_t Mesh::cells() const {
  return impl_->tria3 ? impl_->tria3->n_active_cells() : impl_->tria2->n_active_cells();
}
std::size_t Mesh::vertices() const {
  return impl_->tria3 ? impl_->tria3->n_used_vertices() : impl_->tria2->n_used_vertices();
}
const std::map<std::string, int>& Mesh::boundary_ids() const { return impl_->boundary_ids; }
const std::map<std::string, int>& Mesh::body_ids() const { return impl_->body_ids; }

} // namespace rbsim::fem
