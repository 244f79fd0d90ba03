#pragma once
// Progress of long runs (a sweep's points, a series' samples, dynamics time, coupling iterations, FEM stages),
// reported to whoever asked: the CLI's progress line, a Python callback. A callback is installed for the current
// thread by a ProgressScope; stages report through report_progress(), which does nothing when no one listens and
// passes on at most one event per 0.2 s (and every change of stage, and every completion).
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace rbsim {

struct ProgressEvent {
  std::string stage;      ///< e.g. "sweep", "slip series", "dynamics", "coupling", "fem: solving"
  std::size_t done = 0;   ///< units of work finished (points, samples, per-mille of simulated time, iterations)
  std::size_t total = 0;  ///< units in all (0: not known)
  double elapsed_s = 0.0; ///< since the scope was installed
};

using ProgressCallback = std::function<void(const ProgressEvent&)>;

struct ProgressSink; ///< a callback with its throttle (shared by the worker threads of one run)

/// Installs `callback` for this thread until the scope ends (an empty callback silences the stages under it).
class ProgressScope {
public:
  explicit ProgressScope(ProgressCallback callback);
  /// Installs an existing sink (a worker thread reporting into its caller's progress).
  explicit ProgressScope(std::shared_ptr<ProgressSink> sink);
  ~ProgressScope();
  ProgressScope(const ProgressScope&) = delete;
  ProgressScope& operator=(const ProgressScope&) = delete;

private:
  std::shared_ptr<ProgressSink> previous_;
};

/// This thread's sink (null when no one listens), for worker threads to report into.
std::shared_ptr<ProgressSink> current_progress_sink();

void report_progress(const std::shared_ptr<ProgressSink>& sink, std::string_view stage, std::size_t done,
                     std::size_t total);
/// Reports to this thread's sink.
void report_progress(std::string_view stage, std::size_t done, std::size_t total);

} // namespace rbsim
