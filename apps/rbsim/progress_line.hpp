#pragma once
// The CLI's progress display: after a run has taken 2 s, one updating line on a terminal (stage, fraction done,
// elapsed, estimate left), plain lines every 10 s when stderr is a file or pipe.
#include "rbsim/core/progress.hpp"

namespace rbsim::cli {

/// A callback writing to stderr; `finish_progress_line()` ends an updating line.
ProgressCallback progress_line();
void finish_progress_line();

} // namespace rbsim::cli
