#include "rbsim/losses/loss_report.hpp"

#include <algorithm>
#include <cmath>

namespace rbsim {

const char* to_string(Surface s) {
  switch (s) {
  case Surface::inner_raceway:
    return "inner_raceway";
  case Surface::outer_raceway:
    return "outer_raceway";
  case Surface::rolling_elements:
    return "rolling_elements";
  case Surface::cage:
    return "cage";
  case Surface::oil:
    return "oil";
  }
  return "unknown";
}

void LossReport::add(const std::string& source, Surface surface, double watts) {
  by_source_W[source] += watts;
  by_surface_W[to_string(surface)] += watts;
  total_W += watts;
}

void LossReport::finish(double relative_speed_rad_s) {
  const double w = std::abs(relative_speed_rad_s);
  torque_Nm = w > 0.0 ? total_W / w : 0.0;
}

void LossReport::accumulate(const LossReport& other, double weight) {
  if (model.empty()) model = other.model;
  total_W += weight * other.total_W;
  torque_Nm += weight * other.torque_Nm;
  for (const auto& [k, w] : other.by_source_W) by_source_W[k] += weight * w;
  for (const auto& [k, w] : other.by_surface_W) by_surface_W[k] += weight * w;
  const auto add_elements = [weight](std::vector<double>& to, const std::vector<double>& from) {
    if (to.size() < from.size()) to.resize(from.size(), 0.0);
    for (std::size_t j = 0; j < from.size(); ++j) to[j] += weight * from[j];
  };
  add_elements(element_inner_W, other.element_inner_W);
  add_elements(element_outer_W, other.element_outer_W);
  for (const std::string& w : other.warnings)
    if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
}

} // namespace rbsim
