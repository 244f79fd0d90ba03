#include "rbsim/app/dynamics_run.hpp"

#include <algorithm>
#include <cmath>

#include "rbsim/app/dynamics_window.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/losses/local_models.hpp"
#include "rbsim/losses/loss_context.hpp"
#include "rbsim/mechanics/quasi_static.hpp"

namespace rbsim {

namespace {

/// The diagnostics of one output: extremes over the needles, the set's mean orbit speed, drive torque, sliding powers,
/// and P0's hysteresis and drag (losses/local_models) on this state.
DynamicsSample sample_state(const Case& c, const QuasiStaticResult& q, const double* y,
                            const NeedleDynamicsSnapshot& snap, double t) {
  DynamicsSample s;
  s.time_s = t;
  s.ring_x_m = y[0];
  s.ring_y_m = y[1];
  s.max_inner_load_N = *std::max_element(snap.inner_load_N.begin(), snap.inner_load_N.end());
  s.max_outer_load_N = *std::max_element(snap.outer_load_N.begin(), snap.outer_load_N.end());
  s.min_inner_film_m = s.min_outer_film_m = 0.0;
  for (std::size_t j = 0; j < snap.inner_film_m.size(); ++j) {
    if (snap.inner_film_m[j] > 0.0 && (s.min_inner_film_m == 0.0 || snap.inner_film_m[j] < s.min_inner_film_m))
      s.min_inner_film_m = snap.inner_film_m[j];
    if (snap.outer_film_m[j] > 0.0 && (s.min_outer_film_m == 0.0 || snap.outer_film_m[j] < s.min_outer_film_m))
      s.min_outer_film_m = snap.outer_film_m[j];
  }
  s.max_needle_needle_force_N = *std::max_element(snap.needle_needle_force_N.begin(), snap.needle_needle_force_N.end());
  for (double w : snap.orbit_speed_rad_s)
    s.mean_orbit_speed_rad_s += w / static_cast<double>(snap.orbit_speed_rad_s.size());
  s.drive_torque_Nm = snap.drive_torque_Nm;
  for (std::size_t j = 0; j < snap.tilt_rad.size(); ++j) {
    s.max_tilt_rad = std::max(s.max_tilt_rad, std::abs(snap.tilt_rad[j]));
    s.max_skew_rad = std::max(s.max_skew_rad, std::abs(snap.skew_rad[j]));
    for (const auto* slices : {&snap.inner_slice_loads_N[j], &snap.outer_slice_loads_N[j]})
      for (double load : *slices) s.max_slice_load_N = std::max(s.max_slice_load_N, load);
  }
  s.ring_moment_Nm = std::hypot(snap.ring_moment_x_Nm, snap.ring_moment_y_Nm);
  s.raceway_sliding_power_W = snap.raceway_sliding_power_W;
  s.needle_needle_power_W = snap.needle_needle_power_W;
  // The slice loads of the dynamic state (crown and tilt), the entrainment speeds and the mean orbit speed.
  QuasiStaticResult state = q;
  for (std::size_t j = 0; j < state.elements.size(); ++j) {
    ElementReport& e = state.elements[j];
    e.inner_slice_loads_N = snap.inner_slice_loads_N[j];
    e.outer_slice_loads_N = snap.outer_slice_loads_N[j];
    e.inner.entrainment_speed_m_s = snap.inner_entrainment_m_s[j];
    e.outer.entrainment_speed_m_s = snap.outer_entrainment_m_s[j];
  }
  state.cage_speed_rad_s = s.mean_orbit_speed_rad_s;
  s.heat = p0_needle_losses(LossContext{c.bearing, c.lubricant, c.operating, state, c.losses});
  s.hysteresis_W = s.heat.by_source_W.at("elastic_hysteresis");
  s.oil_drag_W = s.heat.by_source_W.at("oil_drag");
  // The two sliding sources the quasi-static state lacks (eq. 16 and 18), from the dynamics: raceway sliding heat
  // shared 1:1 by raceway and needle as P0 does, needle-needle sliding into the needles.
  s.heat.model = "p0_needle (dynamics)";
  s.heat.warnings.clear();
  for (std::size_t j = 0; j < snap.inner_sliding_power_W.size(); ++j) {
    const double Pi = snap.inner_sliding_power_W[j], Po = snap.outer_sliding_power_W[j];
    s.heat.add("differential_sliding", Surface::inner_raceway, Pi);
    s.heat.add("differential_sliding", Surface::outer_raceway, Po);
    s.heat.element_inner_W[j] += Pi;
    s.heat.element_outer_W[j] += Po;
  }
  s.heat.add("needle_needle_sliding", Surface::rolling_elements, snap.needle_needle_power_W);
  s.heat.finish(std::abs(c.operating.outer_speed_rad_s - c.operating.inner_speed_rad_s));
  return s;
}

/// Means over samples [from, to) (loads, films and needle forces: the extreme over them).
DynamicsSample window_average(const std::vector<DynamicsSample>& samples, std::size_t from, std::size_t to) {
  DynamicsSample avg;
  avg.min_inner_film_m = avg.min_outer_film_m = 1.0;
  for (std::size_t k = from; k < to; ++k) {
    const DynamicsSample& s = samples[k];
    avg.max_inner_load_N = std::max(avg.max_inner_load_N, s.max_inner_load_N);
    avg.max_outer_load_N = std::max(avg.max_outer_load_N, s.max_outer_load_N);
    if (s.min_inner_film_m > 0.0) avg.min_inner_film_m = std::min(avg.min_inner_film_m, s.min_inner_film_m);
    if (s.min_outer_film_m > 0.0) avg.min_outer_film_m = std::min(avg.min_outer_film_m, s.min_outer_film_m);
    avg.max_needle_needle_force_N = std::max(avg.max_needle_needle_force_N, s.max_needle_needle_force_N);
    avg.max_tilt_rad = std::max(avg.max_tilt_rad, s.max_tilt_rad);
    avg.max_skew_rad = std::max(avg.max_skew_rad, s.max_skew_rad);
    avg.max_slice_load_N = std::max(avg.max_slice_load_N, s.max_slice_load_N);
    avg.ring_moment_Nm += s.ring_moment_Nm;
    avg.mean_orbit_speed_rad_s += s.mean_orbit_speed_rad_s;
    avg.drive_torque_Nm += s.drive_torque_Nm;
    avg.raceway_sliding_power_W += s.raceway_sliding_power_W;
    avg.needle_needle_power_W += s.needle_needle_power_W;
    avg.hysteresis_W += s.hysteresis_W;
    avg.oil_drag_W += s.oil_drag_W;
    avg.heat.accumulate(s.heat, 1.0 / static_cast<double>(to - from));
  }
  const double n = static_cast<double>(to - from);
  if (n > 0.0)
    for (double* v : {&avg.ring_moment_Nm, &avg.mean_orbit_speed_rad_s, &avg.drive_torque_Nm,
                      &avg.raceway_sliding_power_W, &avg.needle_needle_power_W, &avg.hysteresis_W, &avg.oil_drag_W})
      *v /= n;
  if (avg.min_inner_film_m == 1.0) avg.min_inner_film_m = 0.0;
  if (avg.min_outer_film_m == 1.0) avg.min_outer_film_m = 0.0;
  return avg;
}

double total_heat_W(const DynamicsSample& a) {
  return a.raceway_sliding_power_W + a.needle_needle_power_W + a.hysteresis_W + a.oil_drag_W;
}

} // namespace

DynamicsRun run_dynamics(const Case& c) {
  const double omega = std::max(std::abs(c.operating.outer_speed_rad_s), std::abs(c.operating.inner_speed_rad_s));
  if (!(omega > 0.0)) throw InputError("operating", "the dynamics analysis needs a rotating ring");
  const DynamicsCase& dc = c.dynamics;
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  NeedleDynamicsModel model(c.bearing, c.lubricant, c.operating, c.losses.traction, dc.model, c.options.film);
  std::vector<double> y = model.initial_state(q);
  StiffIntegrator integ = make_dynamics_integrator(model, dc);
  integ.reset(0.0, y.data());
  DynamicsRun run;
  run.settle_mode = dc.settle;
  run.epicyclic_orbit_speed_rad_s = q.cage_speed_rad_s;
  const double period = 2.0 * constants::pi / omega;
  NeedleDynamicsSnapshot snap;
  DynamicsWindow<DynamicsSample> w = sample_dynamics_window<DynamicsSample>(
      dc, period,
      [&](double t) {
        integ.advance_to(t, y.data());
        model.snapshot(y.data(), snap);
        return sample_state(c, q, y.data(), snap, t);
      },
      window_average, total_heat_W, [](const DynamicsSample& a) { return a.mean_orbit_speed_rad_s; });
  store_dynamics_window(run, std::move(w), window_average);
  warn_if_window_mean_unresolved(
      run, [](const DynamicsSample& s) { return s.drive_torque_Nm; }, "drive torque (N m)");
  warn_if_a_raceway_carried_nothing(run);
  run.stats = integ.stats();
  return run;
}

} // namespace rbsim
