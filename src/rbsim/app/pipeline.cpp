#include "rbsim/app/pipeline.hpp"

#include <algorithm>

#include "rbsim/losses/losses.hpp"

namespace rbsim {

const std::vector<std::string>& known_analyses() {
  static const std::vector<std::string> names = {"quasi_static", "losses"};
  return names;
}

Results run_case(const Case& c) {
  Results r;
  const auto wants = [&](const char* name) {
    return std::find(c.analyses.begin(), c.analyses.end(), name) != c.analyses.end();
  };
  // Losses are evaluated on the quasi-static state, so asking for losses runs the mechanics too.
  if (wants("quasi_static") || wants("losses"))
    r.quasi_static = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  if (wants("losses")) {
    const LossContext ctx{c.bearing, c.lubricant, c.operating, *r.quasi_static, c.losses};
    const std::vector<std::string> models =
        c.losses.models.empty() ? std::vector<std::string>{applicable_loss_models(c.bearing, c.losses).front()}
                                : c.losses.models;
    for (const std::string& m : models) r.losses.push_back(evaluate_losses(m, ctx));
  }
  return r;
}

std::vector<LossReport> compare_losses(const Case& c) {
  const QuasiStaticResult qs = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  const LossContext ctx{c.bearing, c.lubricant, c.operating, qs, c.losses};
  std::vector<LossReport> out;
  for (const std::string& m : applicable_loss_models(c.bearing, c.losses)) out.push_back(evaluate_losses(m, ctx));
  return out;
}

} // namespace rbsim
