// Fuzz target of the case parser and validation (`rbsim check` without the series file): any bytes, as case text,
// must end in a case or in an rbsim error (InputError, ModelError, SolverError) - never a crash, a hang, an
// uncaught std:: exception or sanitizer report. Built two ways: with clang's libFuzzer (preset "fuzz",
// docs/reliability.md), and as a plain replay driver (fuzz_case_replay) that the test suite runs over the seed
// corpus, the regression corpus and a fixed set of mutations of them.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rbsim/core/errors.hpp"
#include "rbsim/io/case_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // Relative bases resolve in a folder that does not exist: only absolute paths reach the file system.
    const toml::table root = rbsim::parse_case_text(text, "/nonexistent-rbsim-fuzz");
    (void)rbsim::load_case_table(root);
  } catch (const rbsim::InputError&) {
  } catch (const rbsim::ModelError&) {
  } catch (const rbsim::SolverError&) {}
  return 0;
}
