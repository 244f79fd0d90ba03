#pragma once
// Results -> summary.json, elements.csv and a console table. Every file is written whole or not at all.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rbsim/app/pipeline.hpp"
#include "rbsim/model/case.hpp"

namespace rbsim {

/// What summary.json holds: everything, or only what scalar_outputs() reads (sweeps and studies): no "inputs"
/// section and per-contact records cut to the quantities it summarises — the same scalar outputs, faster.
enum class SummaryScope { full, scalar_outputs };

nlohmann::json summary_json(const Case& c, const Results& r, SummaryScope scope = SummaryScope::full);
/// How a slip series was solved (summary.json `slip.series.{method, table, warnings}`).
nlohmann::json slip_series_method_json(const SlipSeriesMethodReport& m);
std::string elements_csv(const Case& c, const QuasiStaticResult& q, const LossReport* heat = nullptr);
/// Time history of every node temperature, the oil heat and the losses.
std::string thermal_history_csv(const ThermalRunResult& t);
/// Sampled history of a dynamics run.
std::string dynamics_history_csv(const DynamicsRun& d);
/// Side-by-side table of loss models (one column per model).
std::string losses_table(const std::vector<LossReport>& reports);
std::string console_table(const Case& c, const Results& r);

/// The CSV files of a run (name, content), in writing order; summary.json and fem.vtu are not among them.
std::vector<std::pair<std::string, std::string>> result_files(const Case& c, const Results& r);

/// Writes summary.json (+ elements.csv) into dir atomically (temporary files renamed into place).
/// Throws ModelError if any value is not finite: nothing is written then.
void write_results(const std::filesystem::path& dir, const Case& c, const Results& r);

/// Writes `content` to `path` through a temporary file in the same directory and a rename.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

} // namespace rbsim
