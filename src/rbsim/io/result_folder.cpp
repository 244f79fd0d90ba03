#include "rbsim/io/result_folder.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "rbsim/core/errors.hpp"
#include "rbsim/io/result_writer.hpp"

namespace rbsim {

namespace {

namespace fs = std::filesystem;

/// Names a run may leave in its folder (an earlier run's folder may be replaced as a whole only if it holds these).
bool is_result_entry(const fs::directory_entry& e) {
  const std::string name = e.path().filename().string();
  if (name == "summary.json" || name == "manifest.json" || name == "fem.vtu" || name == "report.html" ||
      name == "report_files" || name == "sweep.journal.jsonl")
    return true;
  if (name.find(".tmp-") != std::string::npos) return true;
  return e.is_regular_file() && name.size() > 4 && name.ends_with(".csv");
}

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

/// ".<name>.staging-<pid>" or ".<name>.old-<pid>" beside the target: the pid, or -1.
long debris_pid(const std::string& entry, const std::string& stem, const char* kind) {
  const std::string prefix = "." + stem + "." + kind + "-";
  if (entry.rfind(prefix, 0) != 0) return -1;
  char* end = nullptr;
  const long pid = std::strtol(entry.c_str() + prefix.size(), &end, 10);
  return end != nullptr && *end == '\0' ? pid : -1;
}

void clean_debris(const fs::path& dir) {
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  const std::string stem = dir.filename().string();
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    const long staging = debris_pid(name, stem, "staging"), old = debris_pid(name, stem, "old");
    if (staging > 0 && !process_alive(staging)) fs::remove_all(e.path(), ec);
    if (old > 0 && !process_alive(old)) {
      // Killed between moving the earlier run aside and moving the new one in (the fallback without an atomic
      // exchange): the earlier run comes back.
      if (!fs::exists(dir))
        fs::rename(e.path(), dir, ec);
      else
        fs::remove_all(e.path(), ec);
    }
  }
}

std::atomic<long> boundaries{0};

} // namespace

void result_file_boundary() {
  static const long kill_after = [] {
    const char* v = std::getenv("RBSIM_TEST_KILL_AFTER_WRITES");
    return v != nullptr ? std::strtol(v, nullptr, 10) : 0L;
  }();
  if (kill_after > 0 && ++boundaries == kill_after) std::raise(SIGKILL);
}

ResultFolder::ResultFolder(fs::path dir) : dir_(std::move(dir)) {
  if (dir_.filename().empty()) dir_ = dir_.parent_path(); // "out/" -> "out"
  if (dir_.empty() || dir_ == "." || dir_ == "..")
    throw InputError("--out", "'" + dir_.string() + "' cannot be replaced by a results folder: name a new folder");
  std::error_code ec;
  const fs::path parent = dir_.parent_path().empty() ? fs::path(".") : dir_.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw InputError("--out", "cannot create directory '" + parent.string() + "': " + ec.message());
  clean_debris(dir_);
  if (fs::exists(dir_)) {
    if (!fs::is_directory(dir_)) throw InputError("--out", "'" + dir_.string() + "' is a file, not a folder");
    for (const fs::directory_entry& e : fs::directory_iterator(dir_, ec))
      if (!is_result_entry(e))
        throw InputError("--out", "'" + dir_.string() + "' holds '" + e.path().filename().string() +
                                      "', which is not an rbsim result: name a new or empty folder (a run replaces "
                                      "its folder as a whole)");
  }
  staging_ = parent / ("." + dir_.filename().string() + ".staging-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_, ec);
  if (ec) throw InputError("--out", "cannot create '" + staging_.string() + "': " + ec.message());
}

ResultFolder::~ResultFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void ResultFolder::commit() {
  nlohmann::json files = nlohmann::json::array();
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(staging_, ec)) files.push_back(e.path().filename());
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const nlohmann::json manifest = {
      {"rbsim_version", RBSIM_VERSION},
      {"run_id", std::to_string(std::chrono::duration_cast<std::chrono::microseconds>(now).count()) + "-" +
                     std::to_string(::getpid())},
      {"files", files},
      {"complete", true}};
  write_file_atomically(staging_ / "manifest.json", manifest.dump(2) + "\n");
  if (!fs::exists(dir_)) {
    fs::rename(staging_, dir_, ec);
    if (ec) throw InputError("--out", "cannot move the results into '" + dir_.string() + "': " + ec.message());
    result_file_boundary();
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
    result_file_boundary();
    fs::remove_all(staging_, ec); // now the earlier run's folder
  } else {
    // No atomic exchange on this file system: move the earlier run aside, the new one in, then drop the earlier.
    const fs::path old = dir_.parent_path() / ("." + dir_.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::rename(dir_, old, ec);
    if (ec) throw InputError("--out", "cannot replace '" + dir_.string() + "': " + ec.message());
    result_file_boundary();
    fs::rename(staging_, dir_, ec);
    if (ec) {
      fs::rename(old, dir_);
      throw InputError("--out", "cannot move the results into '" + dir_.string() + "': " + ec.message());
    }
    fs::remove_all(old, ec);
  }
  committed_ = true;
}

} // namespace rbsim
