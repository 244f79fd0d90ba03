#pragma once
// The dynamics stage (docs/theory/dynamics.md): a time window from the quasi-static equilibrium, sampled at output
// times, with averages over the last revolutions — a fixed window, or blocks of `average_revolutions` until two
// consecutive blocks' averages agree to a tolerance.
#include <string>
#include <vector>

#include "rbsim/dynamics/stiff_integrator.hpp"
#include "rbsim/losses/loss_report.hpp"
#include "rbsim/model/case.hpp"

namespace rbsim {

struct DynamicsSample {
  double time_s = 0.0, ring_x_m = 0.0, ring_y_m = 0.0;
  double max_inner_load_N = 0.0, max_outer_load_N = 0.0, min_inner_film_m = 0.0, min_outer_film_m = 0.0;
  double max_needle_needle_force_N = 0.0, mean_orbit_speed_rad_s = 0.0, drive_torque_Nm = 0.0;
  double raceway_sliding_power_W = 0.0, needle_needle_power_W = 0.0;
  double hysteresis_W = 0.0, oil_drag_W = 0.0;   ///< P0's local models (eq. 14-17) on the dynamic state
  double max_tilt_rad = 0.0, max_skew_rad = 0.0; ///< largest |needle slope| towards the axis and along the orbit
  double max_slice_load_N = 0.0;                 ///< largest slice load of any raceway contact (edge loading)
  double ring_moment_Nm = 0.0;                   ///< moment the misaligned ring's support carries (averages: mean)
  /// All four P0 sources on this state, by source, surface and contact (averages: the window mean), the heat the
  /// thermal network takes with `[thermal] heat_model = "dynamics"`.
  LossReport heat;
};

struct DynamicsRun {
  std::vector<DynamicsSample> samples;
  double window_start_s = 0.0; ///< averages over samples from here
  DynamicsSample average;      ///< means over the window (maxima and minima: the extreme over the window)
  double epicyclic_orbit_speed_rad_s = 0.0;
  StiffIntegratorStats stats;
  bool settle_mode = false;                            ///< run until the block averages settle
  bool settled = false;                                ///< settle mode: the last two blocks agreed to the tolerance
  std::vector<double> block_heat_W, block_speed_rad_s; ///< per averaging block (settle mode)
  std::vector<std::string> warnings;
};

DynamicsRun run_dynamics(const Case& c);

} // namespace rbsim
