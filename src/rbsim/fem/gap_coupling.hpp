#pragma once
// The gap layers of a heat problem (heat_problem.hpp, GapLayer) on a deal.II mesh: every face quadrature point of a
// layer's side a with its closest point on side b, found once per solve (docs/theory/fem.md, "Contact layers"). Only
// the solver (heat_solver.cpp) includes it.
#include <deal.II/base/array_view.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "rbsim/core/errors.hpp"
#include "rbsim/fem/heat_problem.hpp"

namespace rbsim::fem::detail {

/// One quadrature point x of a layer's side a, coupled to its closest point P(x) on side b.
struct GapPoint {
  int layer = 0;                                     ///< index into GapCoupling::layers
  double weight = 0.0;                               ///< the face's JxW at x (times r for axisymmetric problems)
  std::vector<dealii::types::global_dof_index> dofs; ///< cell a's, then cell b's
  std::vector<double> shape;                         ///< phi_a(x), then phi_b(P(x)): in the order of dofs
};

struct GapCoupling {
  std::vector<std::string> names;
  std::vector<const GapLayer*> layers;
  std::vector<GapPoint> points;
};

namespace gap {

template <int dim> using Cell = typename dealii::DoFHandler<dim>::active_cell_iterator;

template <int dim> struct Face {
  Cell<dim> cell;
  unsigned number = 0;
  dealii::Point<dim> low, high; ///< bounding box of its vertices
};

template <int dim> Face<dim> face_of(const Cell<dim>& cell, unsigned f) {
  Face<dim> out{cell, f, cell->face(f)->vertex(0), cell->face(f)->vertex(0)};
  for (unsigned v = 1; v < cell->face(f)->n_vertices(); ++v)
    for (int d = 0; d < dim; ++d) {
      out.low[d] = std::min(out.low[d], cell->face(f)->vertex(v)[d]);
      out.high[d] = std::max(out.high[d], cell->face(f)->vertex(v)[d]);
    }
  return out;
}

template <int dim> bool boxes_meet(const Face<dim>& a, const Face<dim>& b, double margin) {
  for (int d = 0; d < dim; ++d)
    if (a.low[d] - margin > b.high[d] || b.low[d] - margin > a.high[d]) return false;
  return true;
}

template <int dim> bool box_holds(const Face<dim>& b, const dealii::Point<dim>& x, double margin) {
  for (int d = 0; d < dim; ++d)
    if (x[d] < b.low[d] - margin || x[d] > b.high[d] + margin) return false;
  return true;
}

/// Closest points to the points x on face `f` of `cell`, as unit-cell points: each x taken to the unit cell, onto the
/// face's reference plane and into its square (exact for affine cells; the layers are thin against the cells). The
/// points in one call: the mapping's batched inverse (vectorised Newton, no exception where it fails - a failed point
/// has distance infinity; the one-point inverse threw, with a backtrace, where it failed).
template <int dim>
void closest_on_face(const dealii::Mapping<dim>& mapping, const Face<dim>& f, const std::vector<dealii::Point<dim>>& x,
                     std::vector<dealii::Point<dim>>& unit, std::vector<double>& distance) {
  unit.resize(x.size());
  distance.assign(x.size(), std::numeric_limits<double>::infinity());
  mapping.transform_points_real_to_unit_cell(f.cell, dealii::make_array_view(x), dealii::make_array_view(unit));
  for (std::size_t q = 0; q < x.size(); ++q) {
    if (!std::isfinite(unit[q][0])) continue;
    for (int d = 0; d < dim; ++d) unit[q][d] = std::clamp(unit[q][d], 0.0, 1.0);
    unit[q][f.number / 2] = static_cast<double>(f.number % 2);
    const double r = x[q].distance(mapping.transform_unit_to_real_cell(f.cell, unit[q]));
    if (std::isfinite(r)) distance[q] = r;
  }
}

} // namespace gap

/// The coupling points of every gap layer. Throws InputError for a layer whose surfaces the mesh lacks or that also
/// has a boundary condition, ModelError for a point of side a farther than max_gap from side b.
template <int dim>
GapCoupling couple_gaps(const dealii::DoFHandler<dim>& dof, const dealii::Mapping<dim>& mapping,
                        const dealii::FiniteElement<dim>& fe, const dealii::Quadrature<dim - 1>& face_quad,
                        const Mesh& mesh, const Problem& problem, bool axisymmetric) {
  GapCoupling out;
  if (problem.gaps.empty()) return out;
  const auto id_of = [&](const std::string& name, const std::string& key) {
    const auto it = mesh.boundary_ids().find(name);
    if (it == mesh.boundary_ids().end()) throw InputError(key, "the mesh has no surface \"" + name + "\"");
    return it->second;
  };
  std::map<int, std::vector<gap::Face<dim>>> faces; // boundary id -> its faces
  for (const auto& [name, layer] : problem.gaps) {
    const std::string key = "fem.gaps." + name;
    if (!(layer.conductance_W_per_m2K > 0.0 && std::isfinite(layer.conductance_W_per_m2K)))
      throw InputError(key + ".conductance", "must be positive");
    if (!std::isfinite(layer.heat_W_per_m2)) throw InputError(key + ".heat", "must be finite");
    if (!(layer.max_gap_m > 0.0)) throw InputError(key + ".max_gap", "must be positive");
    if (problem.boundaries.count(name) != 0)
      throw InputError(key, "side a of a gap layer takes no boundary condition of its own");
    faces[id_of(name, key)];
    faces[id_of(layer.opposite, key + ".opposite")];
  }
  for (const auto& cell : dof.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        if (auto it = faces.find(static_cast<int>(cell->face(f)->boundary_id())); it != faces.end())
          it->second.push_back(gap::face_of<dim>(cell, f));

  dealii::FEFaceValues<dim> values(
      mapping, fe, face_quad, dealii::update_values | dealii::update_quadrature_points | dealii::update_JxW_values);
  const unsigned per_cell = fe.n_dofs_per_cell();
  std::vector<dealii::types::global_dof_index> dofs_a(per_cell), dofs_b(per_cell);
  std::vector<dealii::Point<dim>> x, x_tried, unit, best_unit; // one side-a face's points, as above
  std::vector<unsigned> tried;
  std::vector<double> distance, best_distance;
  std::vector<const gap::Face<dim>*> best;
  for (const auto& [name, layer] : problem.gaps) {
    const int index = static_cast<int>(out.names.size());
    out.names.push_back(name);
    out.layers.push_back(&layer);
    const auto& side_b = faces.at(mesh.boundary_ids().at(layer.opposite));
    std::vector<const gap::Face<dim>*> near;
    for (const gap::Face<dim>& a : faces.at(mesh.boundary_ids().at(name))) {
      near.clear();
      for (const gap::Face<dim>& b : side_b)
        if (gap::boxes_meet(a, b, layer.max_gap_m)) near.push_back(&b);
      values.reinit(a.cell, a.number);
      a.cell->get_dof_indices(dofs_a);
      x = values.get_quadrature_points();
      best.assign(x.size(), nullptr);
      best_distance.assign(x.size(), std::numeric_limits<double>::infinity());
      best_unit.resize(x.size());
      // Each face of side b near a's face is tried for the points of a within max_gap of its bounding box only
      // (a point farther from the box is farther than max_gap from the face: faces lie in their vertices' box, as
      // boxes_meet assumes too).
      for (const gap::Face<dim>* b : near) {
        tried.clear(), x_tried.clear();
        for (unsigned q = 0; q < x.size(); ++q)
          if (gap::box_holds(*b, x[q], layer.max_gap_m)) tried.push_back(q), x_tried.push_back(x[q]);
        if (tried.empty()) continue;
        gap::closest_on_face(mapping, *b, x_tried, unit, distance);
        for (std::size_t k = 0; k < tried.size(); ++k)
          if (const unsigned q = tried[k]; distance[k] < best_distance[q])
            best[q] = b, best_unit[q] = unit[k], best_distance[q] = distance[k];
      }
      for (unsigned q = 0; q < face_quad.size(); ++q) {
        if (best[q] == nullptr || best_distance[q] > layer.max_gap_m) {
          std::ostringstream os;
          os << "fem: gap layer \"" << name << "\": the point (";
          for (int d = 0; d < dim; ++d) os << (d > 0 ? ", " : "") << x[q][d];
          os << ") m of its side a is "
             << (best[q] == nullptr ? std::string("not near") : std::to_string(best_distance[q]) + " m from") << " \""
             << layer.opposite << "\" (max_gap " << layer.max_gap_m << " m)";
          throw ModelError(os.str());
        }
        best[q]->cell->get_dof_indices(dofs_b);
        GapPoint p;
        p.layer = index;
        p.weight = values.JxW(q) * (axisymmetric ? x[q][0] : 1.0);
        p.dofs = dofs_a;
        p.dofs.insert(p.dofs.end(), dofs_b.begin(), dofs_b.end());
        p.shape.resize(2 * per_cell);
        for (unsigned i = 0; i < per_cell; ++i) {
          p.shape[i] = values.shape_value(i, q);
          p.shape[per_cell + i] = fe.shape_value(i, best_unit[q]);
        }
        out.points.push_back(std::move(p));
      }
    }
  }
  return out;
}

} // namespace rbsim::fem::detail
