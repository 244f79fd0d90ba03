#pragma once
// Parameter sweeps (in io/ because it edits and loads case tables before running the pipeline): a grid of
// operating points, or any case keys, run in parallel; a failing point records its error and does not stop the
// others (rbsim sweep).
#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace rbsim {

struct SweepAxis {
  std::string key;                 ///< dotted case-file key, e.g. operating.outer_ring_speed
  std::vector<std::string> values; ///< case-file values, e.g. "4000 rpm"
};

/// Parses "key=start:stop:count[ unit]". Without a unit the unit of the key's value in `base` is used.
SweepAxis parse_sweep_axis(const std::string& spec, const toml::table& base);

struct SweepPoint {
  std::vector<std::string> values; ///< one per axis
  bool ok = false;
  std::string error;
  std::map<std::string, double> outputs;
};

/// Runs the cartesian product of the axes on `threads` workers (0: all cores).
std::vector<SweepPoint> run_sweep(const toml::table& base, const std::vector<SweepAxis>& axes, unsigned threads = 0);

/// CSV text: axis columns, status, error, then every output column that any point produced.
std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points);

} // namespace rbsim
