#pragma once
// Design studies of the slip model (docs/case-file.md, [study]): a case with named variants (bearing, cage, oil,
// clearance changes) run at named operating points, each pair giving its roller-slip-vs-azimuth table.
#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "rbsim/app/slip_run.hpp"

namespace rbsim {

struct StudyEntry {
  std::string name;
  toml::table set; ///< dotted case key -> value, applied over the case
};

struct StudyPoint {
  std::string variant, operating;
  bool ok = false;
  std::string error;
  SlipRun run;                           ///< the slip study (default)
  std::map<std::string, double> outputs; ///< study.analyses other than slip: every scalar result (scalar_outputs)
};

/// True if the parsed case has a [study] table.
bool has_study(const toml::table& root);

/// Builds every (variant, operating) case first (an input error names the entry), then runs them on `threads`
/// workers (0: all cores); a solver failure is recorded for its pair and does not stop the others.
std::vector<StudyPoint> run_study(const toml::table& root, unsigned threads = 0);

/// One row per pair: the load, cage slip, min/max roller slip, status.
std::string study_summary_csv(const std::vector<StudyPoint>& points);
/// The roller slip over the orbit: one row per azimuth node, one column per pair.
std::string study_orbits_csv(const std::vector<StudyPoint>& points);

} // namespace rbsim
