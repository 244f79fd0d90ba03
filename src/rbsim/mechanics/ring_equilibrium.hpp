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

} // namespace rbsim
