#pragma once
// The inputs as used (summary.json `inputs.as_used`, the report's first table): the validated case in SI units with
// the unit in every key, after defaults, catalogue estimates and fits, and the lubricant properties at the
// operating temperature - what the models actually received, not what the case file said.
#include <nlohmann/json.hpp>

#include "rbsim/model/case.hpp"

namespace rbsim {

nlohmann::json inputs_used_json(const Case& c);

} // namespace rbsim
