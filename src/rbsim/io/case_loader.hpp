#pragma once
// Case files (TOML) -> validated Case. Every error is an InputError naming the dotted key and its value.
#include <string>

#include <toml++/toml.h>

#include "rbsim/model/case.hpp"

namespace rbsim {

Case load_case_file(const std::string& path);
Case load_case_string(const std::string& text, const std::string& source_name = "case");
/// From an already parsed TOML document (sweeps modify a copy of the case's table).
Case load_case_table(const toml::table& root);
/// Parses the file's TOML; syntax errors are InputErrors with line and column.
toml::table parse_case_file(const std::string& path);

} // namespace rbsim
