#pragma once
// Case files (TOML) -> validated Case. Every error is an InputError naming the dotted key and its value.
#include <string>

#include "rbsim/app/case.hpp"

namespace rbsim {

Case load_case_file(const std::string& path);
Case load_case_string(const std::string& text, const std::string& source_name = "case");

} // namespace rbsim
