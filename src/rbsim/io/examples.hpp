#pragma once
// The shipped example cases (compiled in from examples/) as a user gets them: `rbsim example NAME` prints one with
// its bases merged in, so that it runs wherever it is saved; `--to DIR` writes the case as shipped with its base
// cases and the series files it reads.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rbsim {

std::vector<std::string> example_names();

/// The example's text as shipped, or nullopt.
std::optional<std::string> example_text(const std::string& name);

/// The example with its `[case] base` chain merged (TOML text with a header comment); `reads` receives the data
/// files it still names (a slip series), which only `write_example` provides.
std::string flattened_example(const std::string& name, std::vector<std::string>* reads = nullptr);

/// Writes NAME.toml, its bases and its series files into `dir`; returns the paths written. InputError for an
/// unknown name or a directory that cannot be written.
std::vector<std::filesystem::path> write_example(const std::string& name, const std::filesystem::path& dir);

} // namespace rbsim
