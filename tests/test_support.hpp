#pragma once
// Helpers shared by the tests: load a shipped example and run its quasi-static analysis.
#include <string>

#include "rbsim/app/pipeline.hpp"
#include "rbsim/io/case_loader.hpp"

namespace rbsim::test {

inline Case example_case(const std::string& name) {
  return load_case_file(std::string(RBSIM_SOURCE_DIR) + "/examples/" + name + ".toml");
}

} // namespace rbsim::test
