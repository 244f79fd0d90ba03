// rbsim command line: run, check and example. No physics here; exit codes 0 ok, 2 input error, 3 model/solver error.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "rbsim/app/pipeline.hpp"
#include "rbsim/core/embedded_data.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/io/case_loader.hpp"
#include "rbsim/io/result_writer.hpp"
#include "rbsim/io/slip_series.hpp"
#include "rbsim/io/study.hpp"
#include "rbsim/io/sweep.hpp"

namespace {

constexpr int exit_input_error = 2;
constexpr int exit_model_error = 3;

/// The slip series a case names (read before any computing, so that a bad file fails fast).
std::vector<rbsim::SlipSample> case_series(const rbsim::Case& c) {
  if (c.slip.series_file.empty()) return {};
  return rbsim::read_slip_series(rbsim::resolve_case_path(c, c.slip.series_file), c.slip.from_shaft);
}

/// A case with a [study]: every variant at every operating point (slip), written as two CSV tables and a summary.
int study_command(const rbsim::Case& c, const toml::table& root, const std::filesystem::path& dir, bool quiet) {
  const std::vector<rbsim::StudyPoint> points = rbsim::run_study(root);
  nlohmann::json list = nlohmann::json::array();
  for (const rbsim::StudyPoint& p : points) {
    nlohmann::json j = {{"variant", p.variant}, {"operating", p.operating}, {"ok", p.ok}};
    if (p.ok) {
      j["radial_load_N"] = p.run.load.magnitude_N;
      j["cage_slip"] = p.run.result.cage_slip;
      j["roller_slip_min"] = p.run.result.roller_slip_min;
      j["roller_slip_max"] = p.run.result.roller_slip_max;
    } else {
      j["error"] = p.error;
    }
    list.push_back(std::move(j));
  }
  const nlohmann::json summary = {{"case", {{"name", c.name}, {"analyses", {"study"}}}}, {"study", list}};
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw rbsim::InputError("--out", "cannot create directory '" + dir.string() + "': " + ec.message());
  rbsim::write_file_atomically(dir / "study_summary.csv", rbsim::study_summary_csv(points));
  rbsim::write_file_atomically(dir / "study_orbits.csv", rbsim::study_orbits_csv(points));
  rbsim::write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
  if (!quiet) {
    std::cout << "rbsim: study '" << c.name << "', " << points.size() << " variant x operating pairs\n";
    for (const rbsim::StudyPoint& p : points)
      std::cout << "  " << p.variant << " @ " << p.operating << ": "
                << (p.ok ? "cage slip " + std::to_string(100.0 * p.run.result.cage_slip) + " %, roller slip max " +
                               std::to_string(100.0 * p.run.result.roller_slip_max) + " %"
                         : "failed: " + p.error)
                << "\n";
    std::cout << "results written to " << dir.string() << "/\n";
  }
  return 0;
}

int run_command(const std::string& case_path, const std::string& out_dir, bool quiet) {
  const rbsim::Case c = rbsim::load_case_file(case_path);
  {
    const toml::table root = rbsim::parse_case_file(case_path);
    if (rbsim::has_study(root))
      return study_command(
          c, root, out_dir.empty() ? std::filesystem::path("results") / c.name : std::filesystem::path(out_dir), quiet);
  }
  const std::vector<rbsim::SlipSample> series = case_series(c);
  rbsim::Results r = rbsim::run_case(c);
  if (!series.empty()) r.slip_series = rbsim::run_slip_series(c, series);
  const std::filesystem::path dir =
      out_dir.empty() ? std::filesystem::path("results") / c.name : std::filesystem::path(out_dir);
  rbsim::write_results(dir, c, r);
  if (!quiet) std::cout << rbsim::console_table(c, r) << "results written to " << dir.string() << "/\n";
  return 0;
}

int check_command(const std::string& case_path) {
  const rbsim::Case c = rbsim::load_case_file(case_path);
  (void)case_series(c);
  std::cout << "case '" << c.name << "' is valid (" << rbsim::to_string(c.bearing.type) << ", "
            << c.bearing.element_count << " elements)\n";
  return 0;
}

int compare_losses_command(const std::string& case_path) {
  const rbsim::Case c = rbsim::load_case_file(case_path);
  const std::vector<rbsim::LossReport> reports = rbsim::compare_losses(c);
  std::cout << "rbsim: case '" << c.name << "', every applicable loss model on its operating point\n"
            << rbsim::losses_table(reports);
  return 0;
}

int sweep_command(const std::string& case_path, const std::vector<std::string>& vary, const std::string& out_dir,
                  unsigned threads) {
  const toml::table base = rbsim::parse_case_file(case_path);
  const rbsim::Case c = rbsim::load_case_table(base); // the base case must be valid itself
  std::vector<rbsim::SweepAxis> axes;
  for (const std::string& v : vary) axes.push_back(rbsim::parse_sweep_axis(v, base));
  const auto points = rbsim::run_sweep(base, axes, threads);
  const std::filesystem::path dir =
      out_dir.empty() ? std::filesystem::path("results") / c.name : std::filesystem::path(out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw rbsim::InputError("--out", "cannot create directory '" + dir.string() + "': " + ec.message());
  rbsim::write_file_atomically(dir / "sweep.csv", rbsim::sweep_csv(axes, points));
  std::size_t failed = 0;
  for (const auto& p : points) failed += p.ok ? 0 : 1;
  std::cout << "rbsim: sweep of '" << c.name << "': " << points.size() << " points, " << failed
            << " failed; written to " << (dir / "sweep.csv").string() << "\n";
  if (failed > 0 && failed == points.size()) {
    // Nothing was computed: a script must not take an all-failed table for results (exit 3, a model/solver failure).
    std::cerr << "rbsim: every point of the sweep failed; the first error: " << points.front().error << "\n";
    return 3;
  }
  return 0;
}

int example_command(const std::string& name) {
  for (int i = 0; i < rbsim::embedded::example_count; ++i) {
    if (name == rbsim::embedded::examples[i].name) {
      std::cout << rbsim::embedded::examples[i].text;
      return 0;
    }
  }
  if (!name.empty()) std::cerr << "rbsim: no example named '" << name << "'\n";
  std::cerr << "examples:";
  for (int i = 0; i < rbsim::embedded::example_count; ++i) std::cerr << " " << rbsim::embedded::examples[i].name;
  std::cerr << "\n";
  return name.empty() ? 0 : exit_input_error;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"rbsim - rolling-element bearing simulator"};
  app.require_subcommand(1);
  std::string case_path, out_dir, example_name;
  bool quiet = false;
  CLI::App* run = app.add_subcommand("run", "run the analyses a case names and write results");
  run->add_option("case", case_path, "case file (TOML)")->required();
  run->add_option("--out", out_dir, "output directory (default results/<case name>/)");
  run->add_flag("--quiet,-q", quiet, "no console table");
  CLI::App* check = app.add_subcommand("check", "validate a case file without running it");
  check->add_option("case", case_path, "case file (TOML)")->required();
  CLI::App* compare = app.add_subcommand("compare-losses", "every applicable loss model, side by side");
  compare->add_option("case", case_path, "case file (TOML)")->required();
  std::vector<std::string> vary;
  unsigned threads = 0;
  CLI::App* sweep = app.add_subcommand("sweep", "run a grid of cases in parallel and write sweep.csv");
  sweep->add_option("case", case_path, "case file (TOML)")->required();
  sweep->add_option("--vary", vary, "KEY=START:STOP:COUNT[ UNIT], repeatable (grid)")->required();
  sweep->add_option("--out", out_dir, "output directory (default results/<case name>/)");
  sweep->add_option("--threads", threads, "worker threads (default: all cores)");
  CLI::App* example = app.add_subcommand("example", "print a shipped example case (no name: list them)");
  example->add_option("name", example_name, "example name");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : exit_input_error;
  }
  try {
    if (run->parsed()) return run_command(case_path, out_dir, quiet);
    if (check->parsed()) return check_command(case_path);
    if (compare->parsed()) return compare_losses_command(case_path);
    if (sweep->parsed()) return sweep_command(case_path, vary, out_dir, threads);
    if (example->parsed()) return example_command(example_name);
  } catch (const rbsim::InputError& e) {
    std::cerr << "rbsim: input error: " << e.what() << "\n";
    return exit_input_error;
  } catch (const rbsim::SolverError& e) {
    std::cerr << "rbsim: solver failure: " << e.what() << "\n";
    return exit_model_error;
  } catch (const rbsim::ModelError& e) {
    std::cerr << "rbsim: model error: " << e.what() << "\n";
    return exit_model_error;
  } catch (const std::exception& e) {
    std::cerr << "rbsim: internal error: " << e.what() << "\n";
    return exit_model_error;
  }
  return 0;
}
