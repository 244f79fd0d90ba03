#include "rbsim/dynamics/stiff_integrator.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "rbsim/core/errors.hpp"

namespace rbsim {

namespace {
void check(int flag, const char* what) {
  if (flag < 0) {
    std::ostringstream os;
    os << "stiff integrator: " << what << " failed (SUNDIALS flag " << flag << ")";
    throw SolverError(os.str());
  }
}
/// SUNDIALS' KLU set-up refactors with the pivot order of its last full factorisation and, when the refactorisation
/// fails, returns a recoverable failure without factoring from scratch. Observed on the P1 dynamics (condition 5,
/// restarts off): every step attempt failed right after a finite Jacobian, down to h = 1.5e-66 s, and factoring afresh
/// on a failed set-up removed it (likely a retained pivot exactly zero in the later matrix: a pocket or land coupling
/// of the pattern while the contact is open). Defensive today: no test reaches this path
/// (docs/theory/ball_dynamics.md).
int klu_setup_with_fresh_pivots(SUNLinearSolver S, SUNMatrix A) {
  const int flag = SUNLinSolSetup_KLU(S, A);
  if (flag == SUNLS_SUCCESS) return flag;
  if (SUNLinSol_KLUReInit(S, A, SUNSparseMatrix_NNZ(A), SUNKLU_REINIT_PARTIAL) != SUNLS_SUCCESS) return flag;
  return SUNLinSolSetup_KLU(S, A);
}
} // namespace

int StiffIntegrator::cvode_rhs(double t, N_Vector y, N_Vector ydot, void* self) {
  try {
    auto* me = static_cast<StiffIntegrator*>(self);
    return me->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;
  } catch (...) {
    return -1; // exceptions never cross the C boundary
  }
}

int StiffIntegrator::error_weights(N_Vector y, N_Vector w, void* self) {
  auto* me = static_cast<StiffIntegrator*>(self);
  const double* yv = N_VGetArrayPointer(y);
  const double* a = N_VGetArrayPointer(me->atol_.get());
  double* wv = N_VGetArrayPointer(w);
  for (int k = 0; k < me->n_; ++k) {
    const double d = me->rtol_ * std::abs(yv[k]) + a[k];
    if (!(d > 0.0)) return -1;
    wv[k] = 1.0 / d;
  }
  return 0;
}

int StiffIntegrator::cvode_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* self, N_Vector w1,
                                    N_Vector w2, N_Vector /*w3*/) {
  try {
    auto* me = static_cast<StiffIntegrator*>(self);
    const bool sparse = me->options_.sparsity.has_value();
    double* dense = sparse ? me->dense_jacobian_.data() : SM_DATA_D(J);
    if (!me->jacobian_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), dense, N_VGetArrayPointer(w1),
                       N_VGetArrayPointer(w2)))
      return 1;
    if (sparse) {
      // Gather the pattern's entries; CVODE may have compacted the index arrays, so they are rewritten each time.
      const SparsityPattern& p = *me->options_.sparsity;
      sunindextype* start = SM_INDEXPTRS_S(J);
      sunindextype* rows = SM_INDEXVALS_S(J);
      double* values = SM_DATA_S(J);
      const std::size_t n = static_cast<std::size_t>(me->n_);
      for (std::size_t c = 0; c <= n; ++c) start[c] = p.column_start[c];
      for (std::size_t c = 0; c < n; ++c)
        for (int k = p.column_start[c]; k < p.column_start[c + 1]; ++k) {
          rows[k] = p.row_index[k];
          values[k] = dense[c * n + static_cast<std::size_t>(p.row_index[k])];
        }
    }
    return 0;
  } catch (...) { return -1; }
}

StiffIntegrator::StiffIntegrator(int n, Rhs rhs, const StiffIntegratorOptions& o, Describe describe, Jacobian jacobian)
    : n_(n), rhs_(std::move(rhs)), describe_(std::move(describe)), jacobian_(std::move(jacobian)), options_(o) {
  if (static_cast<int>(o.absolute_tolerance.size()) != n)
    throw ModelError("stiff integrator: one absolute tolerance per state is required");
  SUNContext raw = nullptr;
  check(SUNContext_Create(nullptr, &raw), "SUNContext_Create");
  ctx_.reset(raw);
  y_.reset(N_VNew_Serial(n, ctx_.get()));
  atol_.reset(N_VNew_Serial(n, ctx_.get()));
  if (!y_ || !atol_) throw SolverError("stiff integrator: N_VNew_Serial failed");
  for (int k = 0; k < n; ++k) {
    N_VGetArrayPointer(y_.get())[k] = 0.0;
    N_VGetArrayPointer(atol_.get())[k] = o.absolute_tolerance[k];
  }
  mem_.reset(CVodeCreate(CV_BDF, ctx_.get()));
  if (!mem_) throw SolverError("stiff integrator: CVodeCreate failed");
  check(CVodeInit(mem_.get(), cvode_rhs, 0.0, y_.get()), "CVodeInit");
  check(CVodeSetUserData(mem_.get(), this), "CVodeSetUserData");
  // Failures are reported by advance_to with the state and CVODE's own message (which names the step size that
  // failed, not the last one that passed); CVODE's printing to stderr is switched off.
  check(CVodeSetErrHandlerFn(
            mem_.get(),
            [](int code, const char*, const char*, char* message, void* self) {
              // Warnings (code > 0, e.g. "t + h = t") are not the failure's cause: only errors are kept.
              if (code < 0) static_cast<StiffIntegrator*>(self)->last_message_ = message != nullptr ? message : "";
            },
            this),
        "CVodeSetErrHandlerFn");
  // Error weights by our own function, 1/(rtol |y| + atol): the same as CVODE's, but rtol can be tightened for a
  // recovery and restored without touching CVODE's tolerance set-up.
  rtol_ = o.relative_tolerance;
  check(CVodeWFtolerances(mem_.get(), error_weights), "CVodeWFtolerances");
  check(CVodeSetMaxNumSteps(mem_.get(), o.max_steps), "CVodeSetMaxNumSteps");
  if (o.max_step > 0.0) check(CVodeSetMaxStep(mem_.get(), o.max_step), "CVodeSetMaxStep");
  check(CVodeSetMaxNonlinIters(mem_.get(), o.max_nonlinear_iterations), "CVodeSetMaxNonlinIters");
  check(CVodeSetMaxConvFails(mem_.get(), o.max_convergence_failures), "CVodeSetMaxConvFails");
  check(CVodeSetMaxOrd(mem_.get(), o.max_order), "CVodeSetMaxOrd");
  if (o.sparsity && !jacobian_) throw ModelError("stiff integrator: a sparse Newton matrix needs a user Jacobian");
  if (o.band) {
    A_.reset(SUNBandMatrix(n, o.band->first, o.band->second, ctx_.get()));
    LS_.reset(SUNLinSol_Band(y_.get(), A_.get(), ctx_.get()));
  } else if (o.sparsity) {
    const SparsityPattern& p = *o.sparsity;
    if (static_cast<int>(p.column_start.size()) != n + 1 ||
        static_cast<int>(p.row_index.size()) != p.column_start.back())
      throw ModelError("stiff integrator: the sparsity pattern does not match the state size");
    dense_jacobian_.assign(static_cast<std::size_t>(n) * n, 0.0);
    A_.reset(SUNSparseMatrix(n, n, static_cast<sunindextype>(p.row_index.size()), CSC_MAT, ctx_.get()));
    LS_.reset(SUNLinSol_KLU(y_.get(), A_.get(), ctx_.get()));
    if (LS_) LS_->ops->setup = klu_setup_with_fresh_pivots;
  } else {
    A_.reset(SUNDenseMatrix(n, n, ctx_.get()));
    LS_.reset(SUNLinSol_Dense(y_.get(), A_.get(), ctx_.get()));
  }
  if (!A_ || !LS_) throw SolverError("stiff integrator: linear solver creation failed");
  check(CVodeSetLinearSolver(mem_.get(), LS_.get(), A_.get()), "CVodeSetLinearSolver");
  if (jacobian_) {
    if (o.band) throw ModelError("stiff integrator: a user Jacobian is dense; do not ask for a band");
    check(CVodeSetJacFn(mem_.get(), cvode_jacobian), "CVodeSetJacFn");
  }
}

void StiffIntegrator::reset(double t0, const double* y0) {
  for (int k = 0; k < n_; ++k) N_VGetArrayPointer(y_.get())[k] = y0[k];
  saved_.assign(y0, y0 + n_);
  t_ = t0;
  recoveries_ = 0;
  previous_ = StiffIntegratorStats{};
  check(CVodeReInit(mem_.get(), t0, y_.get()), "CVodeReInit");
}

void StiffIntegrator::advance_to(double t, double* y) {
  sunrealtype reached = t_;
  int flag = 0;
  last_message_.clear();
  for (int attempt = 0;; ++attempt) {
    if (options_.stop_at_outputs) check(CVodeSetStopTime(mem_.get(), t), "CVodeSetStopTime");
    flag = CVode(mem_.get(), t, y_.get(), &reached, CV_NORMAL);
    if (flag >= 0 || attempt >= options_.recovery_attempts) break;
    // Restart from the last output with a tighter tolerance (CVODE's counters restart: keep what they held).
    const StiffIntegratorStats so_far = stats();
    previous_ = so_far;
    ++recoveries_;
    rtol_ *= 0.1;
    for (int k = 0; k < n_; ++k) N_VGetArrayPointer(y_.get())[k] = saved_[k];
    check(CVodeReInit(mem_.get(), t_, y_.get()), "CVodeReInit");
  }
  rtol_ = options_.relative_tolerance;
  if (flag < 0) {
    std::ostringstream os;
    double h = 0.0;
    CVodeGetLastStep(mem_.get(), &h);
    char* name = CVodeGetReturnFlagName(flag); // malloc'ed by SUNDIALS
    os << "dynamics: CVODE failed at t = " << reached << " s (flag " << flag << ": " << (name ? name : "?")
       << ", last step " << h << " s";
    if (options_.recovery_attempts > 0)
      os << ", after " << options_.recovery_attempts << " restarts with 10x tighter tolerances";
    os << ")";
    std::free(name);
    if (!last_message_.empty()) os << "; CVODE: " << last_message_;
    if (describe_) os << " from " << describe_(N_VGetArrayPointer(y_.get()));
    throw SolverError(os.str());
  }
  t_ = reached;
  for (int k = 0; k < n_; ++k) y[k] = saved_[k] = N_VGetArrayPointer(y_.get())[k];
}

StiffIntegratorStats StiffIntegrator::stats() const {
  StiffIntegratorStats s;
  CVodeGetNumSteps(mem_.get(), &s.steps);
  CVodeGetNumRhsEvals(mem_.get(), &s.rhs_evaluations);
  long jac = 0, fd = 0;
  CVodeGetNumJacEvals(mem_.get(), &jac);
  CVodeGetNumLinRhsEvals(mem_.get(), &fd);
  s.jacobian_evaluations = jac;
  s.rhs_evaluations += fd;
  CVodeGetNumNonlinSolvConvFails(mem_.get(), &s.nonlinear_failures);
  CVodeGetNumErrTestFails(mem_.get(), &s.error_failures);
  CVodeGetLastOrder(mem_.get(), &s.last_order);
  CVodeGetLastStep(mem_.get(), &s.last_step);
  s.steps += previous_.steps;
  s.rhs_evaluations += previous_.rhs_evaluations;
  s.jacobian_evaluations += previous_.jacobian_evaluations;
  s.nonlinear_failures += previous_.nonlinear_failures;
  s.error_failures += previous_.error_failures;
  s.recoveries = recoveries_;
  return s;
}

} // namespace rbsim
