#pragma once
// The stage pipeline: Case -> Results. Stages are pure functions; nothing here reads files or prints.
#include <optional>
#include <vector>

#include "rbsim/app/case.hpp"
#include "rbsim/losses/loss_report.hpp"

namespace rbsim {

struct Results {
  std::optional<QuasiStaticResult> quasi_static;
  /// Loss models in the order the case names them; the first is the primary result (`losses.` in summary.json).
  std::vector<LossReport> losses;
};

/// Every applicable loss model on the case's operating point (rbsim compare-losses).
std::vector<LossReport> compare_losses(const Case& c);

Results run_case(const Case& c);

} // namespace rbsim
