#pragma once
// Every scalar result of a run as one flat table (sweep columns, Python data frames): the numbers of summary.json
// by dotted path, and summaries of its per-element arrays (extremes of contact angle, load, pressure, film and Λ per
// raceway, the stiffness diagonal). One definition for the CLI and Python, so both give the same columns.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace rbsim {

/// Flattens the result sections of `summary` (not "case", "inputs" or the version): numbers and booleans (as 0/1)
/// by dotted path; short numeric lists (at most 4 entries, e.g. a pair's preloads) as path.0, path.1, ...;
/// per-element lists as min/max over the loaded contacts; the stiffness matrix as its diagonal.
std::map<std::string, double> scalar_outputs(const nlohmann::json& summary);

} // namespace rbsim
