#include "rbsim/io/study.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <iomanip>
#include <set>
#include <sstream>
#include <thread>

#include "rbsim/core/progress.hpp"
#include "rbsim/core/workers.hpp"

#include "rbsim/app/pipeline.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/io/case_loader.hpp"
#include "rbsim/io/csv_field.hpp"
#include "rbsim/io/result_writer.hpp"
#include "rbsim/io/scalar_outputs.hpp"
#include "rbsim/io/toml_edit.hpp"

namespace rbsim {

namespace {

std::vector<StudyEntry> read_entries(const toml::table& study, const char* key) {
  const std::string where = std::string("study.") + key;
  const toml::array* list = study[key].as_array();
  if (list == nullptr || list->empty())
    throw InputError(where, "needs a non-empty array of { name = \"...\", set = { \"dotted.key\" = value, ... } }");
  std::vector<StudyEntry> entries;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    const toml::table* e = (*list)[i].as_table();
    if (e == nullptr) throw InputError(at, "must be a table { name = \"...\", set = { ... } }");
    for (const auto& [k, v] : *e)
      if (k.str() != "name" && k.str() != "set")
        throw InputError(at + "." + std::string(k.str()), "is not a study key (name, set)");
    const std::optional<std::string> name = (*e)["name"].value<std::string>();
    if (!name || name->empty()) throw InputError(at + ".name", "required: a non-empty name");
    StudyEntry entry{*name, {}};
    if (const toml::table* set = (*e)["set"].as_table()) entry.set = *set;
    entries.push_back(std::move(entry));
  }
  return entries;
}

std::string csv_text(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '"') c = ';';
  return s;
}

} // namespace

bool has_study(const toml::table& root) { return root.contains("study"); }

std::vector<StudyPoint> run_study(const toml::table& root, unsigned threads) {
  const toml::table* study = root["study"].as_table();
  if (study == nullptr) throw InputError("study", "must be a table with the arrays 'variant' and 'operating'");
  for (const auto& [k, v] : *study)
    if (k.str() != "variant" && k.str() != "operating" && k.str() != "analyses")
      throw InputError("study." + std::string(k.str()), "is not a study key (variant, operating, analyses)");
  // study.analyses: what each pair runs; the default is the slip analysis (its orbit table).
  toml::array analyses{"slip"};
  if (study->contains("analyses")) {
    const toml::array* given = (*study)["analyses"].as_array();
    if (given == nullptr || given->empty() || !given->is_homogeneous(toml::node_type::string))
      throw InputError("study.analyses", "must be a non-empty array of analysis names");
    analyses = *given;
  }
  const bool slip_only = analyses.size() == 1 && analyses[0].value<std::string>() == "slip";
  const std::vector<StudyEntry> variants = read_entries(*study, "variant"),
                                operating = read_entries(*study, "operating");
  // Build every case first: a bad key in any entry is an input error before anything runs.
  std::vector<Case> cases;
  std::vector<StudyPoint> points;
  for (const StudyEntry& v : variants)
    for (const StudyEntry& o : operating) {
      toml::table t = root;
      t.erase("study");
      if (toml::table* slip = t["slip"].as_table()) slip->erase("series");
      for (const StudyEntry* e : {&v, &o})
        for (const auto& [key, value] : e->set) {
          const std::string dotted(key.str()); // (a structured binding is not capturable in clang 14)
          value.visit([&](const auto& node) { set_at(t, dotted, node, "study"); });
        }
      set_at(t, "case.analyses", analyses, "study");
      try {
        cases.push_back(load_case_table(t));
      } catch (const InputError& err) {
        throw InputError("study", "variant \"" + v.name + "\" at operating point \"" + o.name + "\": " + err.what());
      }
      StudyPoint p;
      p.variant = v.name;
      p.operating = o.name;
      points.push_back(std::move(p));
    }
  std::atomic<std::size_t> next{0}, finished{0};
  const std::shared_ptr<ProgressSink> progress = current_progress_sink();
  const auto work = [&] {
    for (std::size_t i = next++; i < points.size(); i = next++) {
      try {
        if (slip_only) {
          points[i].run = run_slip(cases[i]);
        } else {
          const Results r = run_case(cases[i]);
          points[i].outputs = scalar_outputs(summary_json(cases[i], r, SummaryScope::scalar_outputs));
        }
        points[i].ok = true;
      } catch (const std::exception& e) { points[i].error = e.what(); }
      report_progress(progress, "study", ++finished, points.size());
    }
  };
  run_workers(threads, points.size(), work);
  return points;
}

namespace {
/// A study of other analyses: variant, operating, status, error and every scalar result (as sweep.csv).
std::string outputs_csv(const std::vector<StudyPoint>& points) {
  std::set<std::string> columns;
  for (const StudyPoint& p : points)
    for (const auto& [k, v] : p.outputs) columns.insert(k);
  std::ostringstream os;
  os << std::setprecision(17) << "variant,operating,status,error";
  for (const std::string& c : columns) os << "," << csv_field(c);
  os << "\n";
  for (const StudyPoint& p : points) {
    os << csv_text(p.variant) << "," << csv_text(p.operating) << "," << (p.ok ? "ok" : "failed") << ","
       << csv_text(p.error);
    for (const std::string& c : columns) {
      os << ",";
      const auto it = p.outputs.find(c);
      if (p.ok && it != p.outputs.end() && std::isfinite(it->second)) os << it->second;
    }
    os << "\n";
  }
  return os.str();
}
} // namespace

std::string study_summary_csv(const std::vector<StudyPoint>& points) {
  for (const StudyPoint& p : points)
    if (!p.outputs.empty()) return outputs_csv(points);
  std::ostringstream os;
  os << std::setprecision(8)
     << "variant,operating,radial_load_N,load_azimuth_deg,cage_slip,roller_slip_min,roller_slip_max,"
        "load_zone_half_angle_deg,harris_cage_slip,harris_roller_slip_min,harris_roller_slip_max,status,error\n";
  const double deg = 180.0 / constants::pi;
  for (const StudyPoint& p : points) {
    if (!p.ok) { // a failed pair's results are empty, never numbers
      os << csv_text(p.variant) << "," << csv_text(p.operating) << ",,,,,,,,,,failed," << csv_text(p.error) << "\n";
      continue;
    }
    const SlipResult& r = p.run.result;
    os << csv_text(p.variant) << "," << csv_text(p.operating) << "," << p.run.load.magnitude_N << ","
       << p.run.load.azimuth_rad * deg << "," << r.cage_slip << "," << r.roller_slip_min << "," << r.roller_slip_max
       << "," << r.load_zone_half_angle_rad * deg << ",";
    if (p.run.harris)
      os << p.run.harris->cage_slip << "," << p.run.harris->roller_slip_min << "," << p.run.harris->roller_slip_max;
    else
      os << ",,";
    os << "," << (p.ok ? "ok" : "failed") << "," << csv_text(p.error) << "\n";
  }
  return os.str();
}

std::string study_orbits_csv(const std::vector<StudyPoint>& points) {
  std::ostringstream os;
  os << std::setprecision(6) << "azimuth_deg";
  std::size_t n = 0;
  for (const StudyPoint& p : points) {
    os << "," << csv_text(p.variant + " @ " + p.operating);
    if (p.ok) n = std::max(n, p.run.result.azimuth_rad.size());
  }
  os << "\n";
  const StudyPoint* reference = nullptr;
  for (const StudyPoint& p : points)
    if (p.ok && p.run.result.azimuth_rad.size() == n) reference = &p;
  for (std::size_t k = 0; reference != nullptr && k < n; ++k) {
    os << reference->run.result.azimuth_rad[k] * 180.0 / constants::pi;
    for (const StudyPoint& p : points) {
      os << ",";
      if (p.ok && k < p.run.result.roller_slip.size()) os << p.run.result.roller_slip[k];
    }
    os << "\n";
  }
  return os.str();
}

} // namespace rbsim
