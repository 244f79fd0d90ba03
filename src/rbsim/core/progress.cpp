#include "rbsim/core/progress.hpp"

#include <chrono>
#include <mutex>

namespace rbsim {

struct ProgressSink {
  ProgressCallback callback;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last{};
  std::string last_stage;
  std::mutex mutex;
};

namespace {
thread_local std::shared_ptr<ProgressSink> installed;
constexpr std::chrono::milliseconds min_interval{200};
} // namespace

ProgressScope::ProgressScope(ProgressCallback callback) : previous_(installed) {
  if (callback) {
    installed = std::make_shared<ProgressSink>();
    installed->callback = std::move(callback);
  } else {
    installed = nullptr;
  }
}

ProgressScope::ProgressScope(std::shared_ptr<ProgressSink> sink) : previous_(installed) { installed = std::move(sink); }

ProgressScope::~ProgressScope() { installed = std::move(previous_); }

std::shared_ptr<ProgressSink> current_progress_sink() { return installed; }

void report_progress(const std::shared_ptr<ProgressSink>& sink, std::string_view stage, std::size_t done,
                     std::size_t total) {
  if (!sink) return;
  const std::lock_guard<std::mutex> lock(sink->mutex);
  const auto now = std::chrono::steady_clock::now();
  const bool finished = total > 0 && done >= total;
  if (!finished && stage == sink->last_stage && now - sink->last < min_interval) return;
  sink->last = now;
  sink->last_stage = stage;
  sink->callback({std::string(stage), done, total, std::chrono::duration<double>(now - sink->start).count()});
}

void report_progress(std::string_view stage, std::size_t done, std::size_t total) {
  report_progress(installed, stage, done, total);
}

} // namespace rbsim
