#pragma once
// A case document as JSON and back (Python's dict view of a case: Case.from_dict, Case.to_dict). TOML values map to
// JSON one to one; dates and times, which no case key uses, become their TOML text.
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

namespace rbsim {

nlohmann::json case_table_to_json(const toml::table& root);
/// Throws InputError naming the dotted key of a null, or of a value at the top level that is not a table.
toml::table case_table_from_json(const nlohmann::json& root);

} // namespace rbsim
