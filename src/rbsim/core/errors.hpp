#pragma once
// Error types of rbsim. The CLI maps InputError to exit code 2 and ModelError/SolverError to exit code 3.
#include <stdexcept>
#include <string>

namespace rbsim {

/// A case-file value is missing, malformed or physically inadmissible. `key` is the dotted case-file path.
class InputError : public std::runtime_error {
public:
  InputError(std::string key, const std::string& message)
      : std::runtime_error(key.empty() ? message : key + ": " + message), key_(std::move(key)) {}
  [[nodiscard]] const std::string& key() const noexcept { return key_; }

private:
  std::string key_;
};

/// The physics has no admissible state for valid inputs (e.g. the bearing cannot carry the load).
class ModelError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A numerical solver failed; the message carries the last residual and the state it started from.
class SolverError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace rbsim
