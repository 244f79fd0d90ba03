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

/// How a series was solved, and the table's error measured against exact solves of a random subset.
struct SlipSeriesMethodReport {
  std::string method = "exact";                  ///< "exact" or "table"
  std::size_t tabulated = 0, solved_exactly = 0; ///< checked samples count as tabulated
  std::size_t table_nodes = 0, failed_nodes = 0, accepted_cells = 0, unresolved_cells = 0;
  int deepest_level = 0;
  bool budget_reached = false; ///< automatic: the table stopped refining at one node per two samples
  std::size_t active_dims = 0;
  double tolerance = 0.0;    ///< refinement tolerance on slip (fraction)
  double check_bound = 1e-3; ///< what the check must show: 0.1 percentage point
  std::size_t check_samples = 0, check_over_bound = 0;
  /// Largest |table - exact| over the check subset: cage slip, minimum and maximum roller slip (fractions), load-zone
  /// half angle (rad).
  double max_error_cage_slip = 0.0, max_error_roller_slip_min = 0.0, max_error_roller_slip_max = 0.0,
         max_error_half_angle_rad = 0.0;
};

/// Runs every sample (P3 closed-form load distribution for speed unless the case asks for sliced loads), on
/// `threads` workers (0: all cores); a failing sample records its error and does not stop the others. Long series
/// (or `[slip] series_method = "table"`) are interpolated from an adaptive table of exact solves; the check subset's
/// samples keep their exact values.
std::vector<SlipSeriesRow> run_slip_series(const Case& c, const std::vector<SlipSample>& samples, unsigned threads = 0,
                                           SlipSeriesMethodReport* report = nullptr);

} // namespace rbsim
