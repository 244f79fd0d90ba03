#include "rbsim/io/sweep_journal.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "rbsim/core/errors.hpp"
#include "rbsim/io/case_json.hpp"

namespace rbsim {

namespace {

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

long kill_after_points() {
  static const long n = [] {
    const char* v = std::getenv("RBSIM_TEST_KILL_AFTER_POINTS");
    return v != nullptr ? std::strtol(v, nullptr, 10) : 0L;
  }();
  return n;
}

void write_all(int fd, const std::string& text, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) throw ModelError("sweep journal '" + path.string() + "': write failed");
    done += static_cast<std::size_t>(n);
  }
}

} // namespace

std::string sweep_fingerprint(const toml::table& base, const std::vector<SweepAxis>& axes) {
  std::string text = case_table_to_json(base).dump();
  for (const SweepAxis& a : axes) {
    text += "\n" + a.key;
    for (const std::string& v : a.values) text += "|" + v;
  }
  std::ostringstream os;
  os << std::hex << std::hash<std::string>{}(text) << "-" << text.size();
  return os.str();
}

SweepJournal::SweepJournal(std::filesystem::path path, const std::string& fingerprint, bool resume)
    : path_(std::move(path)) {
  if (resume && std::filesystem::exists(path_)) {
    std::ifstream in(path_, std::ios::binary);
    std::string line;
    std::getline(in, line);
    nlohmann::json head = nlohmann::json::parse(line, nullptr, false);
    if (head.is_discarded() || head.value("fingerprint", "") != fingerprint)
      throw InputError("--resume", "'" + path_.string() +
                                       "' is the journal of a different sweep (another case or "
                                       "other axes): run without --resume to start afresh");
    while (std::getline(in, line)) {
      if (in.eof()) break; // no newline: torn by the kill, the point runs again
      const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.contains("i")) continue;
      SweepPoint p;
      p.ok = j.value("ok", false);
      p.error = j.value("error", "");
      // a non-finite output was written as null (and is an empty cell in sweep.csv)
      const nlohmann::json outputs = j.value("outputs", nlohmann::json::object()); // kept alive for the loop
      for (const auto& [k, v] : outputs.items())
        p.outputs[k] = v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
      done_[j["i"].get<std::size_t>()] = std::move(p);
    }
    fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  } else {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ >= 0) write_all(fd_, nlohmann::json{{"fingerprint", fingerprint}}.dump() + "\n", path_);
  }
  if (fd_ < 0) throw InputError("--out", "cannot write the sweep journal '" + path_.string() + "'");
  last_sync_s_ = now_s();
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) {
    ::fdatasync(fd_);
    ::close(fd_);
  }
}

void SweepJournal::append(std::size_t index, const SweepPoint& point) {
  nlohmann::json j = {{"i", index}, {"ok", point.ok}};
  if (!point.ok) j["error"] = point.error;
  if (!point.outputs.empty()) j["outputs"] = point.outputs;
  const std::string line = j.dump() + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  write_all(fd_, line, path_);
  if (now_s() - last_sync_s_ > 0.2) {
    ::fdatasync(fd_);
    last_sync_s_ = now_s();
  }
  if (kill_after_points() > 0 && ++appended_ == kill_after_points()) std::raise(SIGKILL);
}

} // namespace rbsim
