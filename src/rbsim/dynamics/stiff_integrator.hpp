#pragma once
// Stiff ODE integration on SUNDIALS CVODE (BDF, variable order 1-5 and variable step: the modern form of ADAMS'
// GSTIFF) with a Newton iteration on a dense or banded Jacobian formed by CVODE's difference quotients, or a
// user Jacobian factored dense or sparse (KLU on a given pattern) (docs/theory/dynamics.md). Failures are SolverErrors
// naming the time and, through `describe`, the state.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rbsim/core/sundials.hpp"

namespace rbsim {

/// Non-zero structure of a Jacobian in compressed-sparse-column form (every diagonal entry included).
struct SparsityPattern {
  std::vector<int> column_start; ///< size n + 1
  std::vector<int> row_index;    ///< rows of column c at [column_start[c], column_start[c + 1]), ascending
};

struct StiffIntegratorOptions {
  double relative_tolerance = 1e-3;       ///< P0 uses 1e-3
  std::vector<double> absolute_tolerance; ///< per state (required)
  double max_step = 0.0;                  ///< 0: none
  long max_steps = 200000; ///< per call of advance_to (an output interval): a stalled run fails instead of hanging
  /// Newton iterations per step attempt and failed attempts per step before CVODE gives up (CVODE: 3 and 10).
  /// Contact onsets (cage on its land, a ball into its pocket wall) need more than CVODE's defaults.
  int max_nonlinear_iterations = 3;
  /// Highest BDF order (CVODE: 5). Orders above 2 are not A-stable: lightly damped stiff oscillations (contacts)
  /// near the imaginary axis can make them fail; 2 is the safe choice for such models.
  int max_order = 5;
  /// On a CVODE failure, restart from the last output state with the relative tolerance 10x tighter, up to this
  /// many times per output interval (the tolerance is restored afterwards); 0: fail at once.
  int recovery_attempts = 2;
  int max_convergence_failures = 100;
  std::optional<std::pair<int, int>> band; ///< upper, lower half-bandwidth; none: dense
  /// With a user Jacobian: factor the Newton matrix as sparse (KLU) on this pattern instead of dense LU.
  std::optional<SparsityPattern> sparsity;
  /// advance_to(t) ends on a step at t (CVODE's stop time) instead of interpolating the step that passed it, so the
  /// state returned is a converged corrector solution. Interpolated states of a stiff model carry force errors far
  /// above the tolerance: in the P0 needle test with traction (fluid elastic limit, k_e ~ 1e5 N s/m) the friction
  /// power sampled on interpolated states was 10^4 times that on step states (docs/theory/dynamics.md).
  bool stop_at_outputs = true;
};

struct StiffIntegratorStats {
  long steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0, nonlinear_failures = 0, error_failures = 0;
  long recoveries = 0; ///< restarts with a tighter tolerance after a failure (recovery_attempts)
  int last_order = 0;
  double last_step = 0.0;
};

class StiffIntegrator {
public:
  /// dy/dt = f(t, y): `rhs(t, y, ydot)` must not throw for states it cannot evaluate: return false (CVODE then
  /// retries with a smaller step). `describe(y)` turns a state into text for error messages.
  using Rhs = std::function<bool(double t, const double* y, double* ydot)>;
  using Describe = std::function<std::string(const double* y)>;
  /// Dense Jacobian d(ydot)/dy, column-major, given f = ydot(t, y) and two scratch vectors of the state size.
  using Jacobian = std::function<bool(double t, const double* y, const double* f, double* J, double* w1, double* w2)>;

  StiffIntegrator(int size, Rhs rhs, const StiffIntegratorOptions& options, Describe describe = nullptr,
                  Jacobian jacobian = nullptr);

  /// Restarts from (t0, y0).
  void reset(double t0, const double* y0);
  /// Integrates to t (CV_NORMAL: interpolated at t) and copies the state to y.
  void advance_to(double t, double* y);
  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] StiffIntegratorStats stats() const;

private:
  static int cvode_rhs(double t, N_Vector y, N_Vector ydot, void* self);
  static int error_weights(N_Vector y, N_Vector w, void* self);
  static int cvode_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* self, N_Vector w1, N_Vector w2,
                            N_Vector w3);
  int n_;
  Rhs rhs_;
  Describe describe_;
  Jacobian jacobian_;
  StiffIntegratorOptions options_;
  double t_ = 0.0;
  sundials::Context ctx_;
  sundials::Vector y_, atol_;
  std::vector<double> saved_; ///< the state at t_ (last output), for recoveries
  long recoveries_ = 0;
  double rtol_ = 0.0; ///< the relative tolerance in force (tightened during a recovery)
  /// Accumulated over restarts (CVodeReInit zeroes CVODE's counters).
  StiffIntegratorStats previous_;
  sundials::Matrix A_;
  sundials::LinearSolver LS_;
  sundials::Cvode mem_;
  std::vector<double> dense_jacobian_; ///< the user's dense Jacobian before it is gathered into the sparse pattern
  std::string last_message_;           ///< CVODE's last error message (its error handler)
};

} // namespace rbsim
