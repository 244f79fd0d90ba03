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
/// Overlays `top` on `base` ([case] base): tables merge key by key (recursively), any other value replaces the base's.
void merge_into(toml::table& base, const toml::table& top);
/// Parses case text (Python's Case.from_toml); a `[case] base` is relative to `folder`.
toml::table parse_case_text(const std::string& text, const std::string& folder);

} // namespace rbsim
