#include "rbsim/app/pipeline.hpp"

#include <algorithm>

namespace rbsim {

const std::vector<std::string>& known_analyses() {
  static const std::vector<std::string> names = {"quasi_static"};
  return names;
}

Results run_case(const Case& c) {
  Results r;
  const auto wants = [&](const char* name) {
    return std::find(c.analyses.begin(), c.analyses.end(), name) != c.analyses.end();
  };
  if (wants("quasi_static")) r.quasi_static = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  return r;
}

} // namespace rbsim
