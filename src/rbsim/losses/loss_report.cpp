#include "rbsim/losses/loss_report.hpp"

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

} // namespace rbsim
