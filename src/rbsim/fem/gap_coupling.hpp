#pragma once
// The gap layers of a heat problem (heat_problem.hpp, GapLayer) on a deal.II mesh: every face quadrature point of a
// layer's side a with its closest point on side b, found once per solve (docs/theory/fem.md, "Contact layers"). Only
// the solver (heat_solver.cpp) includes it.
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

/// Closest point to x on face `f` of `cell`, as a unit-cell point: x taken to the unit cell, onto the face's
/// reference plane and into its square (exact for affine cells; the layers are thin against the cells).
template <int dim>
bool closest_on_face(const dealii::Mapping<dim>& mapping, const Face<dim>& f, const dealii::Point<dim>& x,
                     dealii::Point<dim>& unit, double& distance) {
  try {
    unit = mapping.transform_real_to_unit_cell(f.cell, x);
  } catch (const typename dealii::Mapping<dim>::ExcTransformationFailed&) { return false; }
  for (int d = 0; d < dim; ++d) unit[d] = std::clamp(unit[d], 0.0, 1.0);
  unit[f.number / 2] = static_cast<double>(f.number % 2);
  distance = x.distance(mapping.transform_unit_to_real_cell(f.cell, unit));
  return std::isfinite(distance);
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
      for (unsigned q = 0; q < face_quad.size(); ++q) {
        const dealii::Point<dim>& x = values.quadrature_point(q);
        const gap::Face<dim>* best = nullptr;
        dealii::Point<dim> best_unit, unit;
        double best_distance = std::numeric_limits<double>::infinity(), distance = 0.0;
        for (const gap::Face<dim>* b : near)
          if (gap::closest_on_face(mapping, *b, x, unit, distance) && distance < best_distance)
            best = b, best_unit = unit, best_distance = distance;
        if (best == nullptr || best_distance > layer.max_gap_m) {
          std::ostringstream os;
          os << "fem: gap layer \"" << name << "\": the point (";
          for (int d = 0; d < dim; ++d) os << (d > 0 ? ", " : "") << x[d];
          os << ") m of its side a is "
             << (best == nullptr ? std::string("not near") : std::to_string(best_distance) + " m from") << " \""
             << layer.opposite << "\" (max_gap " << layer.max_gap_m << " m)";
          throw ModelError(os.str());
        }
        best->cell->get_dof_indices(dofs_b);
        GapPoint p;
        p.layer = index;
        p.weight = values.JxW(q) * (axisymmetric ? x[0] : 1.0);
        p.dofs = dofs_a;
        p.dofs.insert(p.dofs.end(), dofs_b.begin(), dofs_b.end());
        p.shape.resize(2 * per_cell);
        for (unsigned i = 0; i < per_cell; ++i) {
          p.shape[i] = values.shape_value(i, q);
          p.shape[per_cell + i] = fe.shape_value(i, best_unit);
        }
        out.points.push_back(std::move(p));
      }
    }
  }
  return out;
}

} // namespace rbsim::fem::detail
