#pragma once
// The stage pipeline: Case -> Results. Stages are pure functions; nothing here reads files or prints.
#include <optional>

#include "rbsim/app/case.hpp"

namespace rbsim {

struct Results {
  std::optional<QuasiStaticResult> quasi_static;
};

Results run_case(const Case& c);

} // namespace rbsim
