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

namespace {

constexpr int exit_input_error = 2;
constexpr int exit_model_error = 3;

int run_command(const std::string& case_path, const std::string& out_dir, bool quiet) {
  const rbsim::Case c = rbsim::load_case_file(case_path);
  const rbsim::Results r = rbsim::run_case(c);
  const std::filesystem::path dir =
      out_dir.empty() ? std::filesystem::path("results") / c.name : std::filesystem::path(out_dir);
  rbsim::write_results(dir, c, r);
  if (!quiet) std::cout << rbsim::console_table(c, r) << "results written to " << dir.string() << "/\n";
  return 0;
}

int check_command(const std::string& case_path) {
  const rbsim::Case c = rbsim::load_case_file(case_path);
  std::cout << "case '" << c.name << "' is valid (" << rbsim::to_string(c.bearing.type) << ", "
            << c.bearing.element_count << " elements)\n";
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
