#pragma once
// Reading a file a case names (a case file, its base, a series): it must be a regular file of bounded size, so that
// a directory, /dev/zero or a FIFO is an input error naming the key, not an empty case or a read until memory ends.
#include <cstdint>
#include <string>

namespace rbsim {

/// The whole file as text; InputError(`key`) when it is missing, not a regular file, or larger than `max_bytes`.
std::string read_text_file(const std::string& path, std::uintmax_t max_bytes, const std::string& key);

inline constexpr std::uintmax_t max_case_file_bytes = 16u << 20;                 ///< 16 MiB: a case is a few kB
inline constexpr std::uintmax_t max_series_file_bytes = std::uintmax_t{4} << 30; ///< 4 GiB: years of 1 Hz data

} // namespace rbsim
