#pragma once
// A loaded, validated case: everything a run needs, in SI units.
#include <string>
#include <vector>

#include "rbsim/geometry/bearing_geometry.hpp"
#include "rbsim/losses/loss_options.hpp"
#include "rbsim/lubricant/lubricant.hpp"
#include "rbsim/mechanics/quasi_static.hpp"

namespace rbsim {

struct Case {
  std::string name;
  std::string description;
  std::vector<std::string> analyses;
  BearingGeometry bearing;
  Lubricant lubricant;
  OperatingPoint operating;
  QuasiStaticOptions options;
  LossOptions losses;
};

/// Analyses this version can run.
const std::vector<std::string>& known_analyses();

} // namespace rbsim
