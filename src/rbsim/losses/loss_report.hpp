#pragma once
// Result of a loss model: power per source and per receiving surface, and per-contact heat
// (docs/theory/losses.md). Every watt added is booked to exactly one source and one surface, so the two
// breakdowns sum to the same total.
#include <map>
#include <string>
#include <vector>

namespace rbsim {

enum class Surface { inner_raceway, outer_raceway, rolling_elements, cage, oil };
const char* to_string(Surface s);

struct LossReport {
  std::string model;
  double total_W = 0.0;
  double torque_Nm = 0.0; ///< total_W / |omega_inner - omega_outer|
  std::map<std::string, double> by_source_W;
  std::map<std::string, double> by_surface_W;
  /// Heat generated at each element's inner and outer contact (all sources located at that contact), W.
  std::vector<double> element_inner_W, element_outer_W;
  std::vector<std::string> warnings;

  void add(const std::string& source, Surface surface, double watts);
  /// Sets torque_Nm from the relative ring speed.
  void finish(double relative_speed_rad_s);
  /// Adds `weight` times another report (a window mean of sampled states: weight 1/n each): powers, breakdowns,
  /// per-element heats and torque; warnings are merged without repeats.
  void accumulate(const LossReport& other, double weight);
};

} // namespace rbsim
