#include "rbsim/io/ball_dynamics_output.hpp"

#include <fmt/format.h>
#include <iomanip>
#include <sstream>

#include "rbsim/core/constants.hpp"
#include "rbsim/io/dynamics_json.hpp"

namespace rbsim {

namespace {
double rpm(double rad_s) { return rad_s / constants::rpm_to_rad_per_s; }
} // namespace

nlohmann::json ball_dynamics_json(const Case& c, const BallDynamicsRun& d) {
  const BallDynamicsSample& a = d.average;
  nlohmann::json heat = nlohmann::json::object();
  double total = 0.0;
  for (const auto& [source, W] : a.heat.by_source_W) {
    heat[source] = W;
    total += W;
  }
  nlohmann::json j = {
      {"model", "ball_cage"},
      {"simulated_time_s", d.samples.empty() ? 0.0 : d.samples.back().time_s},
      {"window_start_s", d.window_start_s},
      {"window",
       {{"cage_speed_rpm", rpm(a.cage_speed_rad_s)},
        {"epicyclic_cage_speed_rpm", rpm(d.epicyclic_cage_speed_rad_s)},
        {"quasi_static_cage_speed_rpm", rpm(d.quasi_static_cage_speed_rad_s)},
        {"cage_slip",
         d.epicyclic_cage_speed_rad_s != 0.0 ? 1.0 - a.cage_speed_rad_s / d.epicyclic_cage_speed_rad_s : 0.0},
        {"whirl_radius_m", a.whirl_radius_m},
        {"whirl_speed_rpm", rpm(a.whirl_speed_rad_s)},
        {"max_inner_load_N", a.max_inner_load_N},
        {"max_outer_load_N", a.max_outer_load_N},
        {"mean_inner_load_N", a.mean_inner_load_N},
        {"mean_outer_load_N", a.mean_outer_load_N},
        {"min_inner_film_m", a.min_inner_film_m},
        {"min_outer_film_m", a.min_outer_film_m},
        {"max_pocket_force_N", a.max_pocket_force_N},
        {"max_land_force_N", a.land_force_N},
        {"mean_drive_torque_Nm", a.drive_torque_Nm},
        {"ring_displacement_m", {a.ring_x_m, a.ring_y_m, a.ring_z_m}},
        {"heat_W", heat},
        {"total_heat_W", total},
        {"heat_by_surface_W", a.heat.by_surface_W},
        {"contact_powers_W",
         {{"raceway_sliding", a.raceway_sliding_W},
          {"spin", a.spin_W},
          {"pocket", a.pocket_W},
          {"land", a.land_W},
          {"drag", a.drag_W}}}}},
      {"integrator", integrator_json(d.stats)}};
  if (d.settle_mode)
    j["settle"] = settle_json(c.dynamics, d.settled, d.block_heat_W, d.block_speed_rad_s, "cage_speed_rpm");
  if (!d.warnings.empty()) j["warnings"] = d.warnings;
  return j;
}

std::string ball_dynamics_history_csv(const BallDynamicsRun& d) {
  std::ostringstream os;
  os << std::setprecision(10)
     << "time_s,cage_speed_rpm,cage_centre_y_m,cage_centre_z_m,land_force_N,ring_x_m,ring_y_m,ring_z_m,"
        "max_inner_load_N,max_outer_load_N,min_inner_film_m,min_outer_film_m,max_pocket_force_N,drive_torque_Nm,"
        "raceway_sliding_W,spin_W,pocket_W,land_W,drag_W";
  if (!d.samples.empty())
    for (const auto& [source, W] : d.samples.front().heat.by_source_W) os << ",harris_" << source << "_W";
  os << "\n";
  for (const BallDynamicsSample& s : d.samples) {
    os << s.time_s << "," << rpm(s.cage_speed_rad_s) << "," << s.cage_centre_y_m << "," << s.cage_centre_z_m << ","
       << s.land_force_N << "," << s.ring_x_m << "," << s.ring_y_m << "," << s.ring_z_m << "," << s.max_inner_load_N
       << "," << s.max_outer_load_N << "," << s.min_inner_film_m << "," << s.min_outer_film_m << ","
       << s.max_pocket_force_N << "," << s.drive_torque_Nm << "," << s.raceway_sliding_W << "," << s.spin_W << ","
       << s.pocket_W << "," << s.land_W << "," << s.drag_W;
    for (const auto& [source, W] : s.heat.by_source_W) os << "," << W;
    os << "\n";
  }
  return os.str();
}

std::string ball_dynamics_console(const BallDynamicsRun& d) {
  const BallDynamicsSample& a = d.average;
  double total = 0.0;
  for (const auto& [source, W] : a.heat.by_source_W) total += W;
  std::string out = fmt::format(
      "dynamics ({:.4f} s simulated, {} steps; window from {:.4f} s): cage {:.1f} rpm (epicyclic {:.1f}, "
      "quasi-static {:.1f}), whirl radius {:.1f} um, max contact force inner/outer {:.1f} / {:.1f} N, max pocket "
      "force {:.1f} N, six-component heat {:.1f} W\n",
      d.samples.empty() ? 0.0 : d.samples.back().time_s, d.stats.steps, d.window_start_s, rpm(a.cage_speed_rad_s),
      rpm(d.epicyclic_cage_speed_rad_s), rpm(d.quasi_static_cage_speed_rad_s), a.whirl_radius_m * 1e6,
      a.max_inner_load_N, a.max_outer_load_N, a.max_pocket_force_N, total);
  for (const auto& [source, W] : a.heat.by_source_W) out += fmt::format("  {}: {:.2f} W\n", source, W);
  if (d.settle_mode)
    out += fmt::format("  window {} after {} blocks\n", d.settled ? "settled" : "NOT settled", d.block_heat_W.size());
  for (const std::string& w : d.warnings) out += "  warning: " + w + "\n";
  return out;
}

} // namespace rbsim
