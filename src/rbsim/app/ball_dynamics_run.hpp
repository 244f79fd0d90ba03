#pragma once
// The dynamics stage for ball bearings with a cage (docs/theory/ball_dynamics.md): a time window from the
// quasi-static equilibrium, sampled at output times: cage speed and whirl, contact loads and films, the powers of
// the contacts, and Harris's six-component heat (losses/harris_six) evaluated on each sampled state, as P1 did with
// its ADAMS results; averaged over the window.
#include <map>
#include <string>
#include <vector>

#include "rbsim/dynamics/stiff_integrator.hpp"
#include "rbsim/losses/loss_report.hpp"
#include "rbsim/model/case.hpp"

namespace rbsim {

struct BallDynamicsSample {
  double time_s = 0.0;
  double cage_speed_rad_s = 0.0, cage_centre_y_m = 0.0, cage_centre_z_m = 0.0, land_force_N = 0.0;
  double ring_x_m = 0.0, ring_y_m = 0.0, ring_z_m = 0.0;
  double max_inner_load_N = 0.0, max_outer_load_N = 0.0, min_inner_film_m = 0.0, min_outer_film_m = 0.0;
  double mean_inner_load_N = 0.0, mean_outer_load_N = 0.0; ///< over the balls (inner: both halves summed)
  double max_pocket_force_N = 0.0, drive_torque_Nm = 0.0;
  double raceway_sliding_W = 0.0, spin_W = 0.0, pocket_W = 0.0, land_W = 0.0, drag_W = 0.0; ///< contact powers
  /// Harris's six components on this state (averages: the window mean), by source, surface and contact: the heat the
  /// thermal network takes with `[thermal] heat_model = "dynamics"`.
  LossReport heat;
  double whirl_radius_m = 0.0;    ///< averages: mean |cage centre|
  double whirl_speed_rad_s = 0.0; ///< averages: mean turning rate of the cage centre
};

struct BallDynamicsRun {
  std::vector<BallDynamicsSample> samples;
  double window_start_s = 0.0;
  BallDynamicsSample average;
  double epicyclic_cage_speed_rad_s = 0.0;    ///< omega_i (1 - D cos(alpha_0)/d_m)/2
  double quasi_static_cage_speed_rad_s = 0.0; ///< the race-control kinematics of the quasi-static model
  StiffIntegratorStats stats;
  bool settle_mode = false, settled = false;
  std::vector<double> block_heat_W, block_speed_rad_s;
  std::vector<std::string> warnings;
};

BallDynamicsRun run_ball_dynamics(const Case& c);

} // namespace rbsim
