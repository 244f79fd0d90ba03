#pragma once
// Reads the [fem] section of a case file (docs/case-file.md).
#include "rbsim/app/case.hpp"
#include "rbsim/core/table_reader.hpp"

namespace rbsim {

FemCase read_fem_section(TableReader& t, const BearingGeometry& bearing);

} // namespace rbsim
