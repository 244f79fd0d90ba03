#pragma once
// The energy ledger of a thermal stage (network or FEM): what heat it was given, where that heat entered, and where
// it left (docs/theory/heat_placement.md). Tests assert that it closes; it is written under thermal.energy and
// fem.energy in summary.json.
#include <map>
#include <string>

namespace rbsim {

struct EnergyLedger {
  std::string loss_model;          ///< the loss model whose heat the stage took
  double loss_model_total_W = 0.0; ///< that model's total at the state the stage ended on
  double heat_in_W = 0.0;          ///< heat the stage put into its nodes or cells (sum of sources)
  double heat_out_W = 0.0;         ///< heat that left through the stage's boundaries, at its final temperatures
  std::map<std::string, double> heat_out_by_sink_W; ///< the same, per sink (ambient, oil, drive, a boundary name)
  std::map<std::string, double> heat_in_by_body_W;  ///< where the heat entered (inner ring, elements, films, ...)
  /// Transient: heat going into storage at the final time (heat_in - heat_out); steady: the residual.
  [[nodiscard]] double stored_W() const { return heat_in_W - heat_out_W; }
};

} // namespace rbsim
