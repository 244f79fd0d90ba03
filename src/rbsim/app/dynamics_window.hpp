#pragma once
// The time window of a dynamics analysis (docs/theory/dynamics.md, "Window"): outputs at equal steps from the
// initial state, averaged over a fixed last part, or in settle mode over blocks until two consecutive blocks'
// mean heat and mean speed agree to a tolerance. Shared by the needle and the ball-bearing runs.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "rbsim/core/errors.hpp"
#include "rbsim/core/progress.hpp"
#include "rbsim/dynamics/stiff_integrator.hpp"
#include "rbsim/model/case.hpp"

namespace rbsim {

/// CVODE on a dynamics model (`rhs`, `jacobian`, `jacobian_pattern`, `absolute_tolerances`, `describe`) with the
/// case's tolerance and linear solver.
template <class Model> StiffIntegrator make_dynamics_integrator(Model& model, const DynamicsCase& dc) {
  StiffIntegratorOptions io;
  io.relative_tolerance = dc.relative_tolerance;
  io.absolute_tolerance = model.absolute_tolerances();
  io.max_order = dc.max_order;
  if (dc.linear_solver == DynamicsLinearSolver::sparse) io.sparsity = model.jacobian_pattern();
  return StiffIntegrator(
      model.layout().size(), [&model](double t, const double* s, double* d) { return model.rhs(t, s, d); }, io,
      [&model](const double* s) { return model.describe(s); },
      [&model](double t, const double* s, const double* f, double* J, double* w1, double* w2) {
        return model.jacobian(t, s, f, J, w1, w2);
      });
}

template <class Sample> struct DynamicsWindow {
  std::vector<Sample> samples;
  std::size_t window_from = 0; ///< first sample of the averaging window
  bool settled = false;
  std::vector<double> block_heat_W, block_speed_rad_s;
  std::vector<std::string> warnings;
};

/// `advance(t)` integrates to t and returns the Sample there; `average(samples, from, to)` forms a window's
/// average; `heat(a)` and `speed(a)` are the settle criteria of an average.
template <class Sample, class Advance, class Average, class Heat, class Speed>
DynamicsWindow<Sample> sample_dynamics_window(const DynamicsCase& dc, double period_s, Advance advance, Average average,
                                              Heat heat, Speed speed) {
  DynamicsWindow<Sample> w;
  const int outputs = static_cast<int>(std::ceil(dc.revolutions * dc.outputs_per_revolution));
  const auto per_block =
      static_cast<std::size_t>(std::max(1L, std::lround(dc.average_revolutions * dc.outputs_per_revolution)));
  for (int k = 1; k <= outputs; ++k) {
    const double t = dc.revolutions * period_s * k / outputs;
    w.samples.push_back(advance(t));
    report_progress("dynamics", static_cast<std::size_t>(k), static_cast<std::size_t>(outputs));
    if (!dc.settle || w.samples.size() % per_block != 0) continue;
    const std::size_t end = w.samples.size();
    const Sample block = average(w.samples, end - per_block, end);
    w.block_heat_W.push_back(heat(block));
    w.block_speed_rad_s.push_back(speed(block));
    w.window_from = end - per_block;
    const std::size_t b = w.block_heat_W.size();
    if (b < 2) continue;
    const auto changed = [&](const std::vector<double>& v) {
      return std::abs(v[b - 1] - v[b - 2]) > dc.settle_tolerance * std::abs(v[b - 1]);
    };
    if (!changed(w.block_heat_W) && !changed(w.block_speed_rad_s)) {
      w.settled = true;
      break;
    }
  }
  if (!dc.settle) {
    const double start = (dc.revolutions - dc.average_revolutions) * period_s;
    while (w.window_from < w.samples.size() && w.samples[w.window_from].time_s < start - 1e-12) ++w.window_from;
  } else if (!w.settled) {
    w.warnings.push_back("dynamics: the block averages did not settle to " + std::to_string(dc.settle_tolerance) +
                         " within max_revolutions = " + std::to_string(dc.max_revolutions) +
                         "; the last block is reported");
  }
  if (w.window_from >= w.samples.size()) throw ModelError("dynamics: the averaging window holds no output");
  return w;
}

/// Moves a sampled window into a run (DynamicsRun, BallDynamicsRun): samples, settle report, warnings, the window's
/// start (its first averaged sample) and its average over [window_from, end) with the window's duration.
template <class Run, class Sample, class Average>
void store_dynamics_window(Run& run, DynamicsWindow<Sample>&& w, Average average) {
  run.samples = std::move(w.samples);
  run.settled = w.settled;
  run.block_heat_W = std::move(w.block_heat_W);
  run.block_speed_rad_s = std::move(w.block_speed_rad_s);
  run.warnings = std::move(w.warnings);
  run.window_start_s = run.samples[w.window_from].time_s;
  run.average = average(run.samples, w.window_from, run.samples.size());
  run.average.time_s = run.samples.back().time_s - (w.window_from > 0 ? run.samples[w.window_from - 1].time_s : 0.0);
}

/// A window mean is only a result if it stands out of its samples' scatter: the P0 example's sampled drive torque
/// scatters by twice its mean over a quarter revolution (docs/theory/dynamics.md, "What the window resolves"). A mean
/// of `value(sample)` over the run's window within two standard errors (the scatter over sqrt n) of zero is said so
/// in the run's warnings, naming it as `what`.
template <class Run, class Value> void warn_if_window_mean_unresolved(Run& run, Value value, const std::string& what) {
  const double from = run.window_start_s - 1e-12;
  double sum = 0.0, sum2 = 0.0, n = 0.0;
  for (const auto& s : run.samples)
    if (s.time_s >= from) {
      const double v = value(s);
      sum += v, sum2 += v * v, n += 1.0;
    }
  if (n < 2.0) return;
  const double mean = sum / n, spread = std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1.0)));
  const double standard_error = spread / std::sqrt(n);
  if (std::abs(mean) >= 2.0 * standard_error) return;
  std::ostringstream os;
  os << "dynamics: the window's mean " << what << " (" << mean << ") lies within two standard errors ("
     << standard_error << " over " << static_cast<int>(n)
     << " outputs) of zero: the sampled states do not resolve it; do not quote it (docs/theory/dynamics.md)";
  run.warnings.push_back(os.str());
}

/// The window's minimum films are over the loaded contacts; a raceway that no element touched in the window has
/// none, and its `min_*_film_m` reads 0. Says so, so that the 0 is not taken for a film that has collapsed.
template <class Run> void warn_if_a_raceway_carried_nothing(Run& run) {
  for (const auto& [film, raceway] :
       {std::pair{run.average.min_inner_film_m, "inner"}, std::pair{run.average.min_outer_film_m, "outer"}})
    if (!(film > 0.0))
      run.warnings.push_back(std::string("dynamics: no rolling element touched the ") + raceway +
                             " raceway in the window: min_" + raceway +
                             "_film_m = 0 stands for no loaded contact, not for a film that has collapsed");
}

} // namespace rbsim
