#pragma once
// Equilibrium of a bearing's inner ring (docs/theory/quasi_static_ball.md "Solution"): the unknowns are the ring's
// displacements and tilts (plus a pair's spring-preload offset); some may be held at given values. A damped Newton
// from the start value is tried first; when it fails, the same problem is solved along a homotopy in which a linear
// spring ties the ring to its start (k(u - u0) added to the residual) and k is lowered to zero in decades, each stage
// starting from the last. The spring makes every stage well posed: a ring floating in its clearance (zero Jacobian),
// a moment with no force, a start on the wrong side of a contact onset.
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "rbsim/core/newton.hpp"

namespace rbsim {

struct RingProblem {
  /// r = applied + reaction(x) for all unknowns (size n); false if x is outside the model's domain.
  std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& r)> residual;
  /// J = d(reaction)/dx at the x of the last successful residual call (n x n).
  std::function<bool(const Eigen::VectorXd& x, Eigen::MatrixXd& J)> jacobian;
  /// Forget the elements' warm starts (a new start of the ring).
  std::function<void()> reset_elements;
  std::vector<bool> free;    ///< unknowns solved for; the others stay at their start value (held)
  Eigen::VectorXd tolerance; ///< per unknown, on the residual (N or N m)
  Eigen::VectorXd max_step;  ///< per unknown and Newton iteration (m or rad)
  Eigen::VectorXd spring;    ///< homotopy spring per unknown at its first stage (N/m or N m/rad)
  int max_iterations = 200;
};

struct RingSolution {
  bool converged = false;
  Eigen::VectorXd x;             ///< all unknowns
  numerics::NewtonReport report; ///< of the last stage (free unknowns only)
  int iterations = 0;            ///< Newton iterations over all stages
  int stages = 0;                ///< 1: direct; more: homotopy stages
};

/// Direct damped Newton from x0 (all unknowns; the held ones keep their value).
RingSolution solve_ring_direct(const RingProblem& p, const Eigen::VectorXd& x0);
/// Spring homotopy from x0: k = spring, spring/10, ..., spring*1e-8, then 0.
RingSolution solve_ring_homotopy(const RingProblem& p, const Eigen::VectorXd& x0);

/// A group of load components scaled together (a radial load's or a moment's two components, an axial load).
struct LoadGroup {
  int first = 0, count = 1;
  double unit = 1.0; ///< the group's floor is floor * unit (moments: a lever, m)
};

/// What a load continuation adds to the applied loads at its start: each group that is not zero is doubled and
/// raised to at least floor * unit, in its own direction. Zero groups stay zero (their symmetry holds the ring), and
/// so do held unknowns. Size n, zero beyond the groups.
Eigen::VectorXd well_posed_load_increment(const RingProblem& p, const Eigen::VectorXd& applied,
                                          const std::vector<LoadGroup>& groups, double floor);

/// Load continuation: the problem with the applied loads moved by lambda * increment (added to the residual), from
/// lambda = 1 (solved from x0, directly or by the homotopy) towards 0, lambda falling by a factor 4 per step (after a
/// failed step, the square root of the last factor), each step from the last equilibrium. The step to lambda = 0 is
/// taken once the change left in every free component is below a tenth of its applied value or of its tolerance, so
/// that tiny loads are approached geometrically to the end. `stop` ends it early (a work bound), and so do 200 steps.
/// Converged only at lambda = 0.
RingSolution solve_ring_load_continuation(const RingProblem& p, const Eigen::VectorXd& applied,
                                          const Eigen::VectorXd& increment, const Eigen::VectorXd& x0,
                                          const std::function<bool()>& stop);

} // namespace rbsim
