#pragma once
// A results folder written whole or not at all (docs/case-file.md, "Results folders"): every file of a run goes into
// a staging folder beside the target, a manifest (run id, version, files) is written last, and the staging folder
// is swapped into place in one rename (renameat2 RENAME_EXCHANGE), the earlier run's folder then removed. A run
// killed at any point leaves either the complete earlier results or the complete new ones; its debris (staging and
// old folders of a process that no longer exists) is cleaned by the next run into the same folder.
#include <filesystem>
#include <string>

namespace rbsim {

class ResultFolder {
public:
  /// Refuses (InputError "--out") a target that is a file, or a folder holding anything but an earlier rbsim
  /// result; cleans debris of killed runs; creates the staging folder.
  explicit ResultFolder(std::filesystem::path dir);
  ~ResultFolder();
  ResultFolder(const ResultFolder&) = delete;
  ResultFolder& operator=(const ResultFolder&) = delete;

  [[nodiscard]] const std::filesystem::path& staging() const { return staging_; }
  [[nodiscard]] const std::filesystem::path& target() const { return dir_; }

  /// Writes manifest.json into the staging folder and moves the staging folder into place.
  void commit();

private:
  std::filesystem::path dir_, staging_;
  bool committed_ = false;
};

/// Test hook (kill tests): with RBSIM_TEST_KILL_AFTER_WRITES=n the process kills itself (SIGKILL) after its n-th
/// file boundary (each file written, the swap into place). Counts one boundary.
void result_file_boundary();

} // namespace rbsim
