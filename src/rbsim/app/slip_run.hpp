#pragma once
// The slip stage (docs/theory/slip.md): a steady operating point, or a time series of them run on all cores.
#include <optional>
#include <string>
#include <vector>

#include "rbsim/model/case.hpp"
#include "rbsim/slip/crb_slip.hpp"

namespace rbsim {

struct SlipRun {
  BearingRadialLoad load;
  double oil_temperature_K = 0.0, viscosity_Pa_s = 0.0, pressure_viscosity_per_Pa = 0.0;
  SlipResult result;
  std::optional<SlipResult> harris; ///< Harris's baseline beside the combined model
};

/// Slip at the case's operating point ([operating] speed, [lubricant] temperature, load from [operating] or the shaft).
SlipRun run_slip(const Case& c);

/// One row of operating conditions (SI). Without torque, `radial_load_N` at `load_azimuth_rad` is used.
struct SlipSample {
  double time_s = 0.0, inner_speed_rad_s = 0.0, oil_temperature_K = 0.0;
  bool has_torque = false;
  double torque_Nm = 0.0, bending_y_Nm = 0.0, bending_z_Nm = 0.0;
  double disk_force_N = 0.0; ///< shaft model: downward force at the brake disk added to its weight (brake caliper)
  double radial_load_N = 0.0, load_azimuth_rad = 0.0;
};

struct SlipSeriesRow {
  SlipSample sample;
  BearingRadialLoad load;
  bool ok = false, stationary = false;
  std::string error;
  double cage_slip = 0.0, roller_slip_min = 0.0, roller_slip_max = 0.0, load_zone_half_angle_rad = 0.0;
};

/// Runs every sample (P3 closed-form load distribution for speed unless the case asks for sliced loads), on
/// `threads` workers (0: all cores); a failing sample records its error and does not stop the others.
std::vector<SlipSeriesRow> run_slip_series(const Case& c, const std::vector<SlipSample>& samples, unsigned threads = 0);

} // namespace rbsim
