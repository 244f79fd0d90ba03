#pragma once
// Loss-model dispatch: a model chosen by name, or every model that applies to the bearing.
#include <string>
#include <vector>

#include "rbsim/losses/loss_context.hpp"

namespace rbsim {

LossReport evaluate_losses(const std::string& model, const LossContext& c);

/// Models that can run on this bearing and options (e.g. SKF needs a deep-groove bearing with a series).
std::vector<std::string> applicable_loss_models(const BearingGeometry& g, const LossOptions& o);

} // namespace rbsim
