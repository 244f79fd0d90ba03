#pragma once
// Pieces of the `dynamics` object of summary.json shared by the needle and the ball-bearing analyses.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rbsim/dynamics/stiff_integrator.hpp"
#include "rbsim/model/case.hpp"

namespace rbsim {

/// `integrator`: CVODE's counters (accumulated over restarts) and the number of restarts.
nlohmann::json integrator_json(const StiffIntegratorStats& s);

/// `settle`: the settle-mode blocks, each with its mean heat and its mean speed under `speed_key` (rpm).
nlohmann::json settle_json(const DynamicsCase& dc, bool settled, const std::vector<double>& block_heat_W,
                           const std::vector<double>& block_speed_rad_s, const std::string& speed_key);

} // namespace rbsim
