#pragma once
// Reads the [slip] section of a case file (docs/case-file.md).
#include "rbsim/core/table_reader.hpp"
#include "rbsim/model/case.hpp"

namespace rbsim {

/// `bearing` is the already read bearing (the slip model needs a cylindrical roller bearing).
SlipCase read_slip_section(TableReader& t, const BearingGeometry& bearing);

} // namespace rbsim
