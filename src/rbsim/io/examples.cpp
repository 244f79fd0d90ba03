#include "rbsim/io/examples.hpp"

#include <sstream>

#include "rbsim/core/embedded_data.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/io/case_loader.hpp"
#include "rbsim/io/result_writer.hpp"

namespace rbsim {

namespace {

std::string stem(const std::string& file) {
  const std::string name = std::filesystem::path(file).filename().string();
  return name.size() > 5 && name.ends_with(".toml") ? name.substr(0, name.size() - 5) : name;
}

std::optional<std::string> example_data_file(const std::string& file) {
  for (int i = 0; i < embedded::example_file_count; ++i)
    if (file == embedded::example_files[i].name) return std::string(embedded::example_files[i].text);
  return std::nullopt;
}

std::string required_text(const std::string& name) {
  const std::optional<std::string> text = example_text(name);
  if (!text) throw InputError("example", "no example named '" + name + "' (rbsim example lists them)");
  return *text;
}

toml::table parsed(const std::string& name) { return toml::parse(required_text(name), name + ".toml"); }

std::optional<std::string> base_of(const toml::table& t) { return t["case"]["base"].value<std::string>(); }

std::optional<std::string> series_of(const toml::table& t) { return t["slip"]["series"].value<std::string>(); }

} // namespace

std::vector<std::string> example_names() {
  std::vector<std::string> names;
  for (int i = 0; i < embedded::example_count; ++i) names.emplace_back(embedded::examples[i].name);
  return names;
}

std::optional<std::string> example_text(const std::string& name) {
  for (int i = 0; i < embedded::example_count; ++i)
    if (name == embedded::examples[i].name) return std::string(embedded::examples[i].text);
  return std::nullopt;
}

std::string flattened_example(const std::string& name, std::vector<std::string>* reads) {
  toml::table merged = parsed(name);
  if (reads != nullptr)
    if (const auto series = series_of(merged)) reads->push_back(*series);
  if (!base_of(merged)) return required_text(name); // as shipped, comments and all
  std::vector<std::string> chain{name};
  for (std::optional<std::string> base = base_of(merged); base; base = base_of(merged)) {
    if (chain.size() > 8) throw ModelError("example " + name + ": bases nest deeper than 8");
    merged["case"].as_table()->erase("base");
    toml::table lower = parsed(stem(*base));
    merge_into(lower, merged);
    merged = std::move(lower);
    chain.push_back(stem(*base));
  }
  std::ostringstream os;
  os << "# rbsim example " << name;
  if (chain.size() > 1) {
    os << ", with its bases merged in (";
    for (std::size_t i = 1; i < chain.size(); ++i) os << (i > 1 ? ", " : "") << chain[i] << ".toml";
    os << ")";
  }
  os << ". The commented original: rbsim example " << name << " --to DIR\n" << merged << "\n";
  return os.str();
}

std::vector<std::filesystem::path> write_example(const std::string& name, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--to", "cannot create directory '" + dir.string() + "': " + ec.message());
  std::vector<std::filesystem::path> written;
  for (std::string current = name;;) {
    const toml::table t = parsed(current);
    written.push_back(dir / (current + ".toml"));
    write_file_atomically(written.back(), required_text(current));
    if (const auto series = series_of(t)) {
      const std::optional<std::string> data = example_data_file(std::filesystem::path(*series).filename().string());
      if (!data) throw ModelError("example " + current + ": its series " + *series + " is not shipped");
      written.push_back(dir / *series);
      write_file_atomically(written.back(), *data);
    }
    const std::optional<std::string> base = base_of(t);
    if (!base) break;
    current = stem(*base);
    if (written.size() > 16) throw ModelError("example " + name + ": bases nest deeper than 8");
  }
  return written;
}

} // namespace rbsim
