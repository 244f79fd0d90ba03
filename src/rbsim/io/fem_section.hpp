#pragma once
// Reads the [fem] section of a case file (docs/case-file.md).
#include "rbsim/core/table_reader.hpp"
#include "rbsim/model/case.hpp"

namespace rbsim {

FemCase read_fem_section(TableReader& t, const BearingGeometry& bearing);

} // namespace rbsim
