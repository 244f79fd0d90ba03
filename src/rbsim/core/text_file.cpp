#include "rbsim/core/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rbsim/core/errors.hpp"

namespace rbsim {

std::string read_text_file(const std::string& path, std::uintmax_t max_bytes, const std::string& key) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(key, "cannot read '" + path + "': no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(key, "'" + path + "' is not a regular file (a directory, device or pipe)");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(key, "cannot read '" + path + "': " + ec.message());
  if (size > max_bytes)
    throw InputError(key, "'" + path + "' is " + std::to_string(size >> 20) + " MiB, above the limit of " +
                              std::to_string(max_bytes >> 20) + " MiB for this kind of file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(key, "cannot read '" + path + "'");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (!in) throw InputError(key, "cannot read '" + path + "' (it changed while being read?)");
  return text;
}

} // namespace rbsim
