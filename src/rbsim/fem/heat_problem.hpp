#pragma once
// Steady heat conduction by finite elements (docs/theory/fem.md): the problem as plain data, free of deal.II so that
// case readers and the pipeline do not compile its headers. Units SI; temperatures in K. Planar 2D problems are per
// metre of depth (W/m), axisymmetric ones (x = r, y = z) per full revolution (W), 3D ones in W.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rbsim::fem {

enum class Geometry { planar, axisymmetric, solid };
const char* to_string(Geometry g);

using Point = std::array<double, 3>;
/// A field over the domain (unused coordinates are 0).
using Field = std::function<double(const Point&)>;

struct BoundaryCondition {
  enum class Kind { temperature, convection, heat_flux };
  Kind kind = Kind::convection;
  double temperature_K = 293.15;          ///< temperature: the value; convection: the far-field temperature
  Field temperature_field;                ///< if set, replaces temperature_K (manufactured solutions)
  double heat_transfer_W_per_m2K = 0.0;   ///< convection: h
  std::function<double(double)> h_of_T_K; ///< convection: h(surface temperature), iterated (Newton) if set
  double emissivity = 0.0;                ///< convection: grey-body radiation to temperature_K as well
  double heat_flux_W_per_m2 = 0.0;        ///< heat_flux: into the body
  Field heat_flux_field;                  ///< if set, replaces heat_flux_W_per_m2
};

struct Material {
  double conductivity_W_per_mK = 0.0;
  double heat_W_per_m3 = 0.0;           ///< volumetric source
  Field heat_field;                     ///< if set, replaces heat_W_per_m3
  double heat_capacity_J_per_m3K = 0.0; ///< rho c (transient problems only)
};

/// How Mesh::extruded makes a solid of hexahedra of a planar section (docs/theory/fem.md, "Geometry").
struct Extrusion {
  double length_m = 0.0; ///< every body over 0 <= z <= length_m
  int layers = 1;        ///< element layers over length_m
  /// Bodies longer than length_m: beyond both ends by this much, in layers of about length_m / layers.
  std::map<std::string, double> overhang_m;
  std::string end_faces = "end_faces"; ///< the surface of every face of constant z (each column's two ends)
  /// The surface of a body's side beyond 0 <= z <= length_m, from the body and its section edge's surface ("" for an
  /// edge inside the section, exposed where the neighbour's body ends); within it a side keeps its edge's surface.
  std::function<std::string(const std::string& body, const std::string& section_surface)> beyond;
  std::map<std::string, int> added_boundaries; ///< names and ids of the surfaces the section does not have
  std::string size_key = "fem.size";           ///< the case-file key named when the solid would not fit in memory
};

/// Element layers of an overhang beyond one end of an extruded solid (Mesh::extruded; also the case loader's cell
/// estimate): of about the common layers' thickness length_m / layers, at least one; none without overhang.
inline int overhang_layers(double length_m, int layers, double overhang_m) {
  return overhang_m > 0.0 ? std::max(1, static_cast<int>(std::lround(overhang_m / (length_m / layers)))) : 0;
}

/// A triangulated domain with named bodies (material ids) and named boundaries (boundary ids); built by the
/// generators below or read from a Gmsh model (fem/gmsh_geometry).
class Mesh {
public:
  Mesh();
  ~Mesh();
  Mesh(Mesh&&) noexcept;
  Mesh& operator=(Mesh&&) noexcept;

  /// Rectangle [x0, x1] x [y0, y1] split into nx x ny cells; boundaries "left", "right", "bottom", "top"; body
  /// "body". Axisymmetric: x is the radius (x0 >= 0).
  static Mesh rectangle(Geometry g, double x0, double x1, double y0, double y1, int nx, int ny);
  /// Box [0, a] x [0, b] x [0, c], n cells per edge; boundaries "x0", "x1", "y0", "y1", "z0", "z1".
  static Mesh box(double a, double b, double c, int n);
  /// Planar annulus r_i < r < r_o, boundaries "inner", "outer" (curved: a polar manifold), `cells` around.
  static Mesh annulus(double inner_radius, double outer_radius, int cells_around, int cells_radial);
  /// Reads a Gmsh .msh file with physical groups: surfaces (2D) or volumes (3D) are the bodies, curves (2D) or
  /// surfaces (3D) the boundaries, by their physical names. Quadrilateral or hexahedral elements only.
  static Mesh from_gmsh(const std::string& path, Geometry g);
  /// The meshed model of the current Gmsh session, taken from memory (no file): as from_gmsh. The caller holds
  /// fem_library_lock() and the session (fem/gmsh_session.hpp).
  static Mesh from_gmsh_model(Geometry g);
  /// The planar `section` extruded along z into a solid of hexahedra, each body over its own extent (Extrusion);
  /// bodies keep their names, the sides their edges' surfaces.
  static Mesh extruded(const Mesh& section, const Extrusion& e);

  void refine_globally(int times);
  /// Moves the cells whose centre satisfies `inside` into the body `name` (a new body, or an existing one).
  void assign_body(const std::string& name, const std::function<bool(const Point& centre)>& inside);
  [[nodiscard]] Geometry geometry() const;
  [[nodiscard]] int dimension() const;
  [[nodiscard]] std::size_t cells() const;
  [[nodiscard]] std::size_t vertices() const; ///< the mesh's nodes
  [[nodiscard]] const std::map<std::string, int>& boundary_ids() const;
  [[nodiscard]] const std::map<std::string, int>& body_ids() const;
  /// Volume of a body as meshed (m^3; planar: area per metre of depth, m^2; axisymmetric: the solid of revolution),
  /// for heat densities that integrate exactly to the intended power.
  [[nodiscard]] double body_measure(const std::string& name) const;
  /// Area of a boundary as meshed (m^2; planar: length per metre of depth, m; axisymmetric: the surface of
  /// revolution), for fluxes that integrate exactly to the intended power on faces that only approximate a curve.
  [[nodiscard]] double boundary_measure(const std::string& name) const;

  struct Impl;
  [[nodiscard]] Impl& impl() const { return *impl_; }

private:
  std::unique_ptr<Impl> impl_;
};

/// A thin layer that is not meshed - a contact's oil film - between a surface of the mesh (side a) and the nearby
/// surface of another body (side b): each point x of side a couples to its closest point P(x) on side b through the
/// layer's conductance, q_a = h (T_b(P(x)) - T_a(x)), and the heat released in the layer goes half to each side (the
/// exact face fluxes of a uniformly heated slab; docs/theory/fem.md, "Contact layers").
struct GapLayer {
  std::string opposite;               ///< boundary name of side b
  double conductance_W_per_m2K = 0.0; ///< h = k / t of the layer, > 0
  double heat_W_per_m2 = 0.0;         ///< released in the layer, per area of side a
  double max_gap_m = 0.0;             ///< a point of side a farther than this from side b is an error
};

struct Problem {
  std::map<std::string, Material> materials;           ///< by body name; every body needs one
  std::map<std::string, BoundaryCondition> boundaries; ///< by boundary name; absent: insulated
  std::map<std::string, GapLayer> gaps; ///< by the boundary name of side a (which takes no boundary condition)
};

struct Options {
  int degree = 1; ///< Lagrange elements Q1 or Q2
  enum class Solver { cg_ssor, cg_amg, direct } solver = Solver::cg_amg;
  double relative_tolerance = 1e-12; ///< CG: residual / right-hand side
  int max_picard = 50;               ///< Newton steps for a temperature-dependent h and radiation (name kept)
  double picard_tolerance_K = 1e-6;
};

/// Memory (bytes) the solve of `dofs` unknowns needs: the two matrices on the element's stencil, the AMG hierarchy
/// and the vectors (docs/theory/fem.md, "Limits").
double estimated_memory_bytes(std::size_t dofs, int dimension, int degree);
/// Unknowns of Lagrange elements of `degree` on `cells` quadrilaterals/hexahedra (structured estimate).
std::size_t estimated_dofs(std::size_t cells, int dimension, int degree);
/// Refuses (InputError naming `key`) a problem whose estimate exceeds 80 % of this machine's physical memory.
void check_memory(std::size_t dofs, int dimension, int degree, const std::string& key);

struct RangeStats {
  double min_K = 0.0, max_K = 0.0, mean_K = 0.0;
};

/// The solved field and what was measured on it. It refers to the mesh it was solved on: keep that mesh alive (and
/// unmoved: moving a Mesh keeps its triangulation in place) while the solution is used.
class Solution {
public:
  Solution();
  ~Solution();
  Solution(Solution&&) noexcept;
  Solution& operator=(Solution&&) noexcept;

  std::size_t dofs = 0, cells = 0;
  int linear_iterations = 0, picard_iterations = 0;
  double heat_generated_W = 0.0;                    ///< volumetric sources and the gap layers' heat
  double heat_flux_in_W = 0.0;                      ///< through heat_flux boundaries
  std::map<std::string, double> boundary_outflow_W; ///< convection/radiation and fixed-temperature boundaries
  double heat_stored_W = 0.0;                       ///< transient: rate of heat stored over the last step
  double energy_imbalance_relative = 0.0;           ///< |in - out - stored| / the largest heat flow
  std::map<std::string, RangeStats> bodies, surfaces;
  /// Per gap layer: the layer's own temperature (the uniformly heated slab between its two faces), min and max over
  /// its thickness and side a, mean over both.
  std::map<std::string, RangeStats> gap_layers;
  double setup_s = 0.0, assemble_s = 0.0, solve_s = 0.0;

  /// Temperature at a point of the domain (throws ModelError outside it).
  [[nodiscard]] double at(const Point& p) const;
  /// L2 norm of (T - exact) over the domain (unweighted, also for axisymmetric problems).
  [[nodiscard]] double l2_error(const Field& exact) const;
  /// ParaView file: temperature (K and degC) and body ids.
  void write_vtu(const std::string& path) const;
  /// The mesh's vertices with their temperatures, the cells (vertex numbers in deal.II's lexicographic order, body
  /// id) and the boundary faces (cell, face number, boundary id), as JSON: for an independent solver on the same mesh
  /// (tests/fem/calculix_crosscheck.py).
  void write_exchange(const std::string& path) const;

  struct Impl;
  std::unique_ptr<Impl> impl;
};

/// Gmsh (a process-wide singleton) and MPI/Trilinos (started single-threaded) are not thread-safe: every use in
/// rbsim holds this lock, so that parallel sweeps of FEM cases run their FEM stages one at a time.
std::mutex& fem_library_lock();

/// Steady conduction -div(k grad T) = q with the boundary conditions; Newton iterations when h depends on T or
/// radiation is on. Throws InputError for a body without material or a boundary name the mesh lacks, SolverError if
/// CG or the Newton iteration does not converge.
Solution solve_steady(const Mesh& mesh, const Problem& problem, const Options& options = {});

/// Transient conduction rho c dT/dt = div(k grad T) + q from a uniform `initial_K`, by implicit (backward) Euler:
/// `steps` steps of `step_s`, each the steady problem with the storage term rho c (T - T_old) / dt (Newton iterations
/// within a step when h depends on T). Every body needs heat_capacity_J_per_m3K > 0. Returns the field after every
/// `every`-th step and after the last (each refers to `mesh`); the energy balance of each includes the stored heat.
std::vector<Solution> solve_transient(const Mesh& mesh, const Problem& problem, double initial_K, double step_s,
                                      int steps, int every, const Options& options = {});

} // namespace rbsim::fem
