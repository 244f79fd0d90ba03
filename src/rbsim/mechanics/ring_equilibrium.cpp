#include "rbsim/mechanics/ring_equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbsim {

namespace {

/// Newton on the free unknowns with the homotopy spring k (k = 0: the bearing itself).
RingSolution solve_stage(const RingProblem& p, const Eigen::VectorXd& x0, const Eigen::VectorXd& anchor, double k) {
  const int n = static_cast<int>(x0.size());
  std::vector<int> index;
  for (int i = 0; i < n; ++i)
    if (p.free[i]) index.push_back(i);
  const int m = static_cast<int>(index.size());
  RingSolution out;
  out.x = x0;
  Eigen::VectorXd full_r(n);
  Eigen::MatrixXd full_J(n, n);
  Eigen::VectorXd x = x0;
  if (m == 0) {
    out.converged = p.residual(x, full_r);
    out.report.converged = out.converged;
    return out;
  }
  const auto expand = [&](const Eigen::VectorXd& z) {
    for (int a = 0; a < m; ++a) x[index[a]] = z[a];
  };
  const auto residual = [&](const Eigen::VectorXd& z, Eigen::VectorXd& r) {
    expand(z);
    if (!p.residual(x, full_r)) return false;
    for (int a = 0; a < m; ++a) r[a] = full_r[index[a]] - k * p.spring[index[a]] * (x[index[a]] - anchor[index[a]]);
    return true;
  };
  const auto jacobian = [&](const Eigen::VectorXd& z, Eigen::MatrixXd& J) {
    expand(z);
    if (!p.jacobian(x, full_J)) return false;
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) J(a, b) = full_J(index[a], index[b]);
    for (int a = 0; a < m; ++a) J(a, a) -= k * p.spring[index[a]];
    return true;
  };
  numerics::NewtonOptions o;
  o.max_iterations = p.max_iterations;
  o.residual_tolerance.resize(m);
  o.fd_step = Eigen::VectorXd::Constant(m, 1e-10);
  o.max_step.resize(m);
  Eigen::VectorXd z(m);
  for (int a = 0; a < m; ++a) {
    o.residual_tolerance[a] = p.tolerance[index[a]];
    o.max_step[a] = p.max_step[index[a]];
    z[a] = x0[index[a]];
  }
  numerics::NewtonSolver solver(m);
  out.report = solver.solve(residual, z, o, jacobian);
  expand(z);
  out.x = x;
  out.converged = out.report.converged;
  out.iterations = out.report.iterations;
  out.stages = 1;
  return out;
}

} // namespace

RingSolution solve_ring_direct(const RingProblem& p, const Eigen::VectorXd& x0) { return solve_stage(p, x0, x0, 0.0); }

RingSolution solve_ring_homotopy(const RingProblem& p, const Eigen::VectorXd& x0) {
  if (p.reset_elements) p.reset_elements();
  RingSolution last;
  last.x = x0;
  int iterations = 0, stages = 0;
  // Decades of the spring, then the bearing alone. A stage that fails is retried from the last good state with a
  // spring between the two (at most a few halvings of the decade's exponent); the step grows again only after two
  // successes in a row, so that a failing last stage cannot alternate with the good one before it, and the number
  // of stages is bounded.
  constexpr int max_stages = 48;
  double log_k = 0.0;
  double step = 1.0;
  bool after_failure = false;
  while (true) {
    const double k = log_k <= -8.5 ? 0.0 : std::pow(10.0, log_k);
    RingSolution s = solve_stage(p, last.x, x0, k);
    iterations += s.report.iterations;
    ++stages;
    if (s.converged) {
      last = s;
      if (k == 0.0) break;
      log_k -= step;
      if (!after_failure) step = std::min(1.0, 2.0 * step);
      after_failure = false;
      if (stages >= max_stages) {
        last.converged = false;
        break;
      }
    } else {
      after_failure = true;
      if (stages == 1 || step < 0.124 || stages >= max_stages) {
        last = s;
        last.converged = false;
        break;
      }
      log_k += 0.5 * step;
      step *= 0.5;
    }
  }
  last.iterations = iterations;
  last.stages = stages;
  return last;
}

Eigen::VectorXd well_posed_load_increment(const RingProblem& p, const Eigen::VectorXd& applied,
                                          const std::vector<LoadGroup>& groups, double floor) {
  Eigen::VectorXd increment = Eigen::VectorXd::Zero(applied.size());
  for (const LoadGroup& group : groups) {
    const auto part = applied.segment(group.first, group.count);
    const double size = part.norm();
    if (!(size > 0.0)) continue;
    const double target = std::max(2.0 * size, floor * group.unit);
    increment.segment(group.first, group.count) = part * (target / size - 1.0);
  }
  for (Eigen::Index k = 0; k < increment.size(); ++k)
    if (!p.free[k]) increment[k] = 0.0;
  return increment;
}

RingSolution solve_ring_load_continuation(const RingProblem& p, const Eigen::VectorXd& applied,
                                          const Eigen::VectorXd& increment, const Eigen::VectorXd& x0,
                                          const std::function<bool()>& stop) {
  double lambda = 1.0;
  RingProblem q = p;
  q.residual = [&p, &increment, &lambda](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    if (!p.residual(x, r)) return false;
    r += lambda * increment;
    return true;
  };
  const auto solve = [&](const Eigen::VectorXd& from) {
    RingSolution s = solve_ring_direct(q, from);
    if (!s.converged && !stop()) s = solve_ring_homotopy(q, from);
    return s;
  };
  if (p.reset_elements) p.reset_elements();
  RingSolution at = solve(x0);
  int iterations = at.iterations, stages = at.stages;
  double factor = 0.25, reached = 1.0;
  // At most 200 steps: a path that needs more is not converging (a free 20-decade descent takes 35).
  for (int step = 0; at.converged && reached > 0.0 && !stop(); ++step) {
    if (step == 200) {
      at.converged = false;
      break;
    }
    bool close = true;
    for (Eigen::Index k = 0; k < increment.size(); ++k)
      if (p.free[k])
        close =
            close && reached * factor * std::abs(increment[k]) <= 0.1 * std::max(std::abs(applied[k]), p.tolerance[k]);
    lambda = close ? 0.0 : reached * factor;
    RingSolution trial = solve(at.x);
    iterations += trial.iterations;
    stages += trial.stages;
    if (trial.converged) {
      at = trial;
      reached = lambda;
      factor = 0.25;
    } else if (factor < 0.99) {
      factor = std::sqrt(factor);
    } else {
      at = trial;
      at.converged = false;
    }
  }
  at.converged = at.converged && reached == 0.0;
  at.iterations = iterations;
  at.stages = stages;
  return at;
}

} // namespace rbsim
