#pragma once
// Damped Newton solver for small dense systems (quasi-static equilibria): forward-difference or user Jacobian,
// backtracking line search on the residual norm, Levenberg-style regularisation when the Jacobian is singular.
// The workspace is allocated once per solver; iterations do not allocate.
#include <Eigen/Dense>
#include <functional>
#include <string>

namespace rbsim::numerics {

struct NewtonOptions {
  int max_iterations = 100;
  /// Converged when every |r_k| <= residual_tolerance[k] (absolute, per equation).
  Eigen::VectorXd residual_tolerance;
  /// Forward-difference step per unknown (absolute).
  Eigen::VectorXd fd_step;
  /// Largest step per unknown and iteration (absolute); limits the first steps from a poor start.
  Eigen::VectorXd max_step;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  double residual_norm = 0.0; ///< max_k |r_k| / tol_k at exit
  Eigen::VectorXd residual;   ///< last residual
};

/// residual(x, r) fills r; returns false if x is outside the model's domain (the step is then shortened).
using ResidualFunction = std::function<bool(const Eigen::VectorXd&, Eigen::VectorXd&)>;
/// jacobian(x, J) fills dr/dx at x; without it the Jacobian is formed by forward differences.
using JacobianFunction = std::function<bool(const Eigen::VectorXd&, Eigen::MatrixXd&)>;

class NewtonSolver {
public:
  explicit NewtonSolver(int size);
  /// Solves residual(x) = 0 starting from x (updated in place).
  NewtonReport solve(const ResidualFunction& residual, Eigen::VectorXd& x, const NewtonOptions& options,
                     const JacobianFunction& jacobian = nullptr);

private:
  double scaled_norm(const Eigen::VectorXd& r, const Eigen::VectorXd& tol) const;
  int n_;
  Eigen::VectorXd r_, r_trial_, x_trial_, dx_, r_fd_, b_, inv_tol_;
  Eigen::MatrixXd jacobian_, a_, ata_;
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

} // namespace rbsim::numerics
