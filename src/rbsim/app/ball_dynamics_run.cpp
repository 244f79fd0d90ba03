#include "rbsim/app/ball_dynamics_run.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "rbsim/app/dynamics_window.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/dynamics/ball_dynamics.hpp"
#include "rbsim/losses/harris_six.hpp"
#include "rbsim/losses/loss_context.hpp"
#include "rbsim/mechanics/quasi_static.hpp"

namespace rbsim {

namespace {

ContactReport contact_report(const BallDynamicsSnapshot::ContactState& s) {
  ContactReport r;
  r.loaded = s.loaded;
  r.load_N = s.load_N;
  r.contact_angle_rad = s.contact_angle_rad;
  r.max_pressure_Pa = s.max_pressure_Pa;
  r.half_width_m = s.semi_minor_m;
  r.half_length_m = s.semi_major_m;
  r.film_central_m = s.film_central_m;
  r.film_min_m = s.film_min_m;
  r.lambda = s.lambda;
  r.entrainment_speed_m_s = s.entrainment_m_s;
  r.spin_rad_s = s.spin_rad_s;
  r.roll_rad_s = s.roll_rad_s;
  r.spin_to_roll = s.roll_rad_s > 0.0 ? s.spin_rad_s / s.roll_rad_s : 0.0;
  return r;
}

/// Harris's six components on the sampled state: the quasi-static result carries the dynamic contact loads, angles,
/// ellipses, films, speeds and spins, the ball speeds relative to the cage and the cage speed.
LossReport harris_six_on(const Case& c, QuasiStaticResult state, const BallDynamicsSnapshot& s, const double* y) {
  for (std::size_t j = 0; j < state.elements.size(); ++j) {
    const BallDynamicsSnapshot::Ball& b = s.balls[j];
    ElementReport& e = state.elements[j];
    const int main = b.inner[1].load_N > b.inner[0].load_N ? 1 : 0;
    e.inner = contact_report(b.inner[main]);
    e.inner_second = contact_report(b.inner[1 - main]);
    e.outer = contact_report(b.outer);
    const double* w = y + BallDynamicsLayout::ball(static_cast<int>(j)) + 6;
    e.spin_speed_rad_s =
        std::sqrt((w[0] - s.cage_speed_rad_s) * (w[0] - s.cage_speed_rad_s) + w[1] * w[1] + w[2] * w[2]);
    e.orbital_speed_rad_s = b.orbit_speed_rad_s;
  }
  state.cage_speed_rad_s = s.cage_speed_rad_s;
  return harris_six_losses(LossContext{c.bearing, c.lubricant, c.operating, state, c.losses});
}

BallDynamicsSample sample_state(const Case& c, const QuasiStaticResult& q, const double* y,
                                const BallDynamicsSnapshot& s, double t) {
  BallDynamicsSample a;
  a.time_s = t;
  a.cage_speed_rad_s = s.cage_speed_rad_s;
  a.cage_centre_y_m = s.cage_centre_y_m;
  a.cage_centre_z_m = s.cage_centre_z_m;
  a.land_force_N = s.cage_land_force_N;
  a.ring_x_m = y[0], a.ring_y_m = y[1], a.ring_z_m = y[2];
  a.min_inner_film_m = a.min_outer_film_m = 0.0;
  const auto min_film = [](double& m, const BallDynamicsSnapshot::ContactState& k) {
    if (k.loaded && k.film_min_m > 0.0 && (m == 0.0 || k.film_min_m < m)) m = k.film_min_m;
  };
  for (const BallDynamicsSnapshot::Ball& b : s.balls) {
    a.max_inner_load_N = std::max({a.max_inner_load_N, b.inner[0].load_N, b.inner[1].load_N});
    a.max_outer_load_N = std::max(a.max_outer_load_N, b.outer.load_N);
    min_film(a.min_inner_film_m, b.inner[0]);
    min_film(a.min_inner_film_m, b.inner[1]);
    min_film(a.min_outer_film_m, b.outer);
    a.max_pocket_force_N = std::max(a.max_pocket_force_N, b.pocket_force_N);
    const double share = 1.0 / static_cast<double>(s.balls.size());
    a.mean_inner_load_N += (b.inner[0].load_N + b.inner[1].load_N) * share;
    a.mean_outer_load_N += b.outer.load_N * share;
  }
  a.drive_torque_Nm = s.drive_torque_Nm;
  a.raceway_sliding_W = s.raceway_sliding_power_W;
  a.spin_W = s.spin_power_W;
  a.pocket_W = s.pocket_power_W;
  a.land_W = s.land_power_W;
  a.drag_W = s.drag_power_W;
  a.heat = harris_six_on(c, q, s, y);
  a.whirl_radius_m = std::hypot(a.cage_centre_y_m, a.cage_centre_z_m);
  return a;
}

BallDynamicsSample window_average(const std::vector<BallDynamicsSample>& samples, std::size_t from, std::size_t to) {
  BallDynamicsSample avg;
  avg.min_inner_film_m = avg.min_outer_film_m = 1.0;
  const double n = static_cast<double>(to - from);
  double turned = 0.0;
  for (std::size_t k = from; k < to; ++k) {
    const BallDynamicsSample& s = samples[k];
    avg.max_inner_load_N = std::max(avg.max_inner_load_N, s.max_inner_load_N);
    avg.max_outer_load_N = std::max(avg.max_outer_load_N, s.max_outer_load_N);
    if (s.min_inner_film_m > 0.0) avg.min_inner_film_m = std::min(avg.min_inner_film_m, s.min_inner_film_m);
    if (s.min_outer_film_m > 0.0) avg.min_outer_film_m = std::min(avg.min_outer_film_m, s.min_outer_film_m);
    avg.max_pocket_force_N = std::max(avg.max_pocket_force_N, s.max_pocket_force_N);
    avg.land_force_N = std::max(avg.land_force_N, s.land_force_N);
    for (auto [sum, value] :
         {std::pair{&avg.cage_speed_rad_s, s.cage_speed_rad_s}, std::pair{&avg.drive_torque_Nm, s.drive_torque_Nm},
          std::pair{&avg.raceway_sliding_W, s.raceway_sliding_W}, std::pair{&avg.spin_W, s.spin_W},
          std::pair{&avg.pocket_W, s.pocket_W}, std::pair{&avg.land_W, s.land_W}, std::pair{&avg.drag_W, s.drag_W},
          std::pair{&avg.whirl_radius_m, s.whirl_radius_m}, std::pair{&avg.ring_x_m, s.ring_x_m},
          std::pair{&avg.ring_y_m, s.ring_y_m}, std::pair{&avg.ring_z_m, s.ring_z_m},
          std::pair{&avg.mean_inner_load_N, s.mean_inner_load_N},
          std::pair{&avg.mean_outer_load_N, s.mean_outer_load_N}})
      *sum += value / n;
    avg.heat.accumulate(s.heat, 1.0 / n);
    if (k > from) {
      // Whirl: the turning of the cage centre between samples (the shorter way round).
      const BallDynamicsSample& p = samples[k - 1];
      turned += std::remainder(std::atan2(s.cage_centre_z_m, s.cage_centre_y_m) -
                                   std::atan2(p.cage_centre_z_m, p.cage_centre_y_m),
                               2.0 * constants::pi);
    }
  }
  if (to > from + 1) avg.whirl_speed_rad_s = turned / (samples[to - 1].time_s - samples[from].time_s);
  if (avg.min_inner_film_m == 1.0) avg.min_inner_film_m = 0.0;
  if (avg.min_outer_film_m == 1.0) avg.min_outer_film_m = 0.0;
  return avg;
}

double total_heat_W(const BallDynamicsSample& a) { return a.heat.total_W; }

/// The smallest film parameter of the loaded contacts of state y.
double smallest_film_parameter(BallDynamicsModel& model, const std::vector<double>& y) {
  BallDynamicsSnapshot s;
  model.snapshot(0.0, y.data(), s);
  double smallest = std::numeric_limits<double>::infinity();
  for (const BallDynamicsSnapshot::Ball& b : s.balls)
    for (const BallDynamicsSnapshot::ContactState* k : {&b.inner[0], &b.inner[1], &b.outer})
      if (k->loaded && k->load_N > 1.0) smallest = std::min(smallest, k->lambda);
  return smallest;
}

} // namespace

BallDynamicsRun run_ball_dynamics(const Case& c) {
  const double omega = std::abs(c.operating.inner_speed_rad_s);
  if (!(omega > 0.0))
    throw InputError("operating.inner_ring_speed", "the ball-bearing dynamics needs the inner ring turning");
  const DynamicsCase& dc = c.dynamics;
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  BallDynamicsOptions o = dc.ball;
  o.oil_volume_fraction = c.losses.oil_volume_fraction;
  BallDynamicsModel model(c.bearing, c.lubricant, c.operating, c.losses.traction, o);
  std::vector<double> y = model.initial_state(q);
  // In mixed lubrication the balls' tangential dynamics turn stick-slip and the steps collapse (docs/theory/
  // ball_dynamics.md, "Known limitation: low speed"; P1's bearing: Lambda 1.4-1.7 at 1000 rpm took up to 2.7e6 steps
  // per revolution, Lambda ~1 at 500 rpm stalled). Said up front in the result and in a failure's message.
  const double lambda_start = smallest_film_parameter(model, y);
  std::string slow_hint;
  if (lambda_start < 2.0) {
    std::ostringstream os;
    os << "the film parameter at the start is " << std::setprecision(3) << lambda_start
       << " (mixed lubrication): the ball dynamics there can need 1e5-1e6 steps per revolution or stall (low speed "
          "or thin oil; docs/theory/ball_dynamics.md)";
    slow_hint = os.str();
  }
  StiffIntegrator integ = make_dynamics_integrator(model, dc);
  integ.reset(0.0, y.data());
  BallDynamicsRun run;
  run.settle_mode = dc.settle;
  run.epicyclic_cage_speed_rad_s = model.epicyclic_cage_speed_rad_s();
  run.quasi_static_cage_speed_rad_s = q.cage_speed_rad_s;
  BallDynamicsSnapshot snap;
  DynamicsWindow<BallDynamicsSample> w = sample_dynamics_window<BallDynamicsSample>(
      dc, 2.0 * constants::pi / omega,
      [&](double t) {
        try {
          integ.advance_to(t, y.data());
        } catch (const SolverError& e) {
          if (slow_hint.empty()) throw;
          throw SolverError(std::string(e.what()) + "; " + slow_hint);
        }
        model.snapshot(t, y.data(), snap);
        return sample_state(c, q, y.data(), snap, t);
      },
      window_average, total_heat_W, [](const BallDynamicsSample& a) { return a.cage_speed_rad_s; });
  store_dynamics_window(run, std::move(w), window_average);
  if (!slow_hint.empty()) run.warnings.push_back("dynamics: " + slow_hint);
  warn_if_window_mean_unresolved(
      run, [](const BallDynamicsSample& s) { return s.drive_torque_Nm; }, "drive torque (N m)");
  warn_if_a_raceway_carried_nothing(run);
  run.stats = integ.stats();
  return run;
}

} // namespace rbsim
