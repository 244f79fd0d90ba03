#include "rbsim/core/newton.hpp"

#include <cmath>
#include <limits>

namespace rbsim::numerics {

NewtonSolver::NewtonSolver(int size)
    : n_(size), r_(size), r_trial_(size), x_trial_(size), dx_(size), r_fd_(size), b_(size), inv_tol_(size),
      jacobian_(size, size), a_(size, size), ata_(size, size), lu_(size, size), ldlt_(size) {}

double NewtonSolver::scaled_norm(const Eigen::VectorXd& r, const Eigen::VectorXd& tol) const {
  double m = 0.0;
  for (int k = 0; k < n_; ++k) m = std::max(m, std::abs(r[k]) / tol[k]);
  return m;
}

NewtonReport NewtonSolver::solve(const ResidualFunction& residual, Eigen::VectorXd& x, const NewtonOptions& options,
                                 const JacobianFunction& jacobian) {
  NewtonReport report;
  if (!residual(x, r_)) {
    report.residual = Eigen::VectorXd::Constant(n_, std::nan(""));
    report.residual_norm = std::numeric_limits<double>::infinity();
    return report;
  }
  double norm = scaled_norm(r_, options.residual_tolerance);
  double lambda = 0.0; // Levenberg regularisation, raised only when a Newton step fails
  for (int it = 0; it < options.max_iterations; ++it) {
    report.iterations = it;
    if (norm <= 1.0) {
      report.converged = true;
      break;
    }
    const bool analytic = jacobian && jacobian(x, jacobian_);
    for (int j = 0; j < n_ && !analytic; ++j) {
      x_trial_ = x;
      x_trial_[j] += options.fd_step[j];
      if (!residual(x_trial_, r_fd_)) {
        x_trial_[j] = x[j] - options.fd_step[j];
        residual(x_trial_, r_fd_);
        jacobian_.col(j) = (r_ - r_fd_) / options.fd_step[j];
      } else {
        jacobian_.col(j) = (r_fd_ - r_) / options.fd_step[j];
      }
    }
    // Row scaling by the tolerances keeps forces and moments commensurate.
    inv_tol_ = options.residual_tolerance.cwiseInverse();
    a_.noalias() = inv_tol_.asDiagonal() * jacobian_;
    b_ = -(inv_tol_.asDiagonal() * r_);
    bool accepted = false;
    for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
      if (lambda > 0.0) {
        ata_.noalias() = a_.transpose() * a_;
        const double scale = ata_.diagonal().maxCoeff();
        ata_.diagonal().array() += lambda * scale;
        ldlt_.compute(ata_);
        r_fd_.noalias() = a_.transpose() * b_;
        dx_ = ldlt_.solve(r_fd_);
      } else {
        lu_.compute(a_);
        if (lu_.rank() < n_) {
          lambda = 1e-8;
          continue;
        }
        dx_ = lu_.solve(b_);
      }
      // Cap the step so that a poor linearisation (contact onset) cannot throw the state far away.
      double cap = 1.0;
      for (int k = 0; k < n_; ++k)
        if (std::abs(dx_[k]) > options.max_step[k]) cap = std::min(cap, options.max_step[k] / std::abs(dx_[k]));
      dx_ *= cap;
      double t = 1.0;
      for (int ls = 0; ls < 30; ++ls) {
        x_trial_ = x + t * dx_;
        if (residual(x_trial_, r_trial_)) {
          const double trial = scaled_norm(r_trial_, options.residual_tolerance);
          if (trial < norm * (1.0 - 1e-4 * t) || trial <= 1.0) {
            x = x_trial_;
            r_ = r_trial_;
            norm = trial;
            accepted = true;
            lambda = lambda > 0.0 ? lambda * 0.1 : 0.0;
            if (lambda < 1e-12) lambda = 0.0;
            break;
          }
        }
        t *= 0.5;
      }
      if (!accepted) lambda = lambda > 0.0 ? lambda * 100.0 : 1e-6;
    }
    if (!accepted) {
      report.iterations = it + 1;
      break;
    }
    report.iterations = it + 1;
  }
  report.converged = norm <= 1.0;
  report.residual_norm = norm;
  report.residual = r_;
  return report;
}

} // namespace rbsim::numerics
