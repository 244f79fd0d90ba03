#pragma once
// Reads the [dynamics] section of a case file (docs/case-file.md).
#include "rbsim/core/table_reader.hpp"
#include "rbsim/model/case.hpp"

namespace rbsim {

DynamicsCase read_dynamics_section(TableReader& t, const BearingGeometry& bearing);

} // namespace rbsim
