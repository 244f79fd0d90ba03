#include "progress_line.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

#include <fmt/format.h>

namespace rbsim::cli {

namespace {
bool line_open = false;
double last_plain_s = -1e9;
constexpr double default_quiet_start_s = 2.0; // short runs print nothing

/// RBSIM_PROGRESS_DELAY (seconds) overrides the quiet start (0: report from the first event; tests use it).
double quiet_start_s() {
  const char* given = std::getenv("RBSIM_PROGRESS_DELAY");
  if (given == nullptr || *given == '\0') return default_quiet_start_s;
  char* end = nullptr;
  const double v = std::strtod(given, &end);
  return end != given && *end == '\0' && v >= 0.0 ? v : default_quiet_start_s;
}
constexpr double plain_interval_s = 10.0;

std::string describe(const ProgressEvent& e) {
  std::string text = "rbsim: " + e.stage;
  if (e.total > 0) {
    const double f = static_cast<double>(e.done) / static_cast<double>(e.total);
    text += fmt::format(" {}/{} ({:.0f} %), {:.0f} s", e.done, e.total, 100.0 * f, e.elapsed_s);
    if (f > 0.0 && f < 1.0) text += fmt::format(", about {:.0f} s left", e.elapsed_s * (1.0 - f) / f);
  } else {
    text += fmt::format(", {:.0f} s", e.elapsed_s);
  }
  return text;
}
} // namespace

ProgressCallback progress_line() {
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const double start_s = quiet_start_s();
  return [terminal, start_s](const ProgressEvent& e) {
    if (e.elapsed_s < start_s) return;
    if (terminal) {
      std::fprintf(stderr, "\r\033[K%s", describe(e).c_str());
      line_open = true;
    } else if (e.elapsed_s - last_plain_s >= plain_interval_s) {
      std::fprintf(stderr, "%s\n", describe(e).c_str());
      last_plain_s = e.elapsed_s;
    }
    std::fflush(stderr);
  };
}

void finish_progress_line() {
  if (line_open) std::fprintf(stderr, "\r\033[K");
  line_open = false;
}

} // namespace rbsim::cli
