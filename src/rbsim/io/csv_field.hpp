#pragma once
// One CSV field as RFC 4180 writes it: quoted (with its quotes doubled) when it holds a comma, a quote or a line
// break, as is otherwise. Output names come from the model (a network's sink "oil convection, elements"), so a
// header written without this would split such a name into two columns and shift every value after it.
#include <string>
#include <string_view>

namespace rbsim {

inline std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

} // namespace rbsim
