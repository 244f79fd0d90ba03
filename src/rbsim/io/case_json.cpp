#include "rbsim/io/case_json.hpp"

#include <sstream>
#include <string>

#include "rbsim/core/errors.hpp"

namespace rbsim {

namespace {

nlohmann::json node_to_json(const toml::node& n) {
  if (const auto* t = n.as_table()) return case_table_to_json(*t);
  if (const auto* a = n.as_array()) {
    nlohmann::json list = nlohmann::json::array();
    for (const toml::node& e : *a) list.push_back(node_to_json(e));
    return list;
  }
  if (const auto* s = n.as_string()) return s->get();
  if (const auto* i = n.as_integer()) return i->get();
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* b = n.as_boolean()) return b->get();
  std::ostringstream os; // dates and times
  if (const auto* d = n.as_date()) os << *d;
  if (const auto* t = n.as_time()) os << *t;
  if (const auto* dt = n.as_date_time()) os << *dt;
  return os.str();
}

toml::table table_from(const std::string& path, const nlohmann::json& object);
toml::array array_from(const std::string& path, const nlohmann::json& list);

/// Adds `v` by `add(value)`: one place for the JSON-to-TOML rules of tables and arrays. (The recursion runs through
/// table_from and array_from, so that this template has two instantiations, not one per depth.)
template <class Add> void add_value(const std::string& path, const nlohmann::json& v, Add add) {
  if (v.is_null()) throw InputError(path, "null is not a case-file value");
  if (v.is_object()) {
    add(table_from(path, v));
  } else if (v.is_array()) {
    add(array_from(path, v));
  } else if (v.is_string()) {
    add(v.get<std::string>());
  } else if (v.is_boolean()) {
    add(v.get<bool>());
  } else if (v.is_number_integer() && !v.is_number_unsigned()) {
    add(v.get<std::int64_t>());
  } else if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(INT64_MAX)) throw InputError(path, "integer above 2^63 - 1");
    add(static_cast<std::int64_t>(u));
  } else {
    add(v.get<double>());
  }
}

toml::table table_from(const std::string& path, const nlohmann::json& object) {
  toml::table t;
  for (const auto& item : object.items()) {
    const std::string k = item.key();
    const nlohmann::json& e = item.value();
    add_value(path.empty() ? k : path + "." + k, e,
              [&t, &k](auto&& x) { t.insert_or_assign(k, std::forward<decltype(x)>(x)); });
  }
  return t;
}

toml::array array_from(const std::string& path, const nlohmann::json& list) {
  toml::array a;
  for (std::size_t i = 0; i < list.size(); ++i)
    add_value(path + "[" + std::to_string(i) + "]", list[i],
              [&a](auto&& x) { a.push_back(std::forward<decltype(x)>(x)); });
  return a;
}

} // namespace

nlohmann::json case_table_to_json(const toml::table& root) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : root) j[std::string(k.str())] = node_to_json(v);
  return j;
}

toml::table case_table_from_json(const nlohmann::json& root) {
  if (!root.is_object()) throw InputError("", "a case is a table of sections ([case], [bearing], ...)");
  return table_from("", root);
}

} // namespace rbsim
