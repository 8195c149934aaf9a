// An output folder as a unit: a run writes into a fresh staging folder beside --out and swaps
// it into place only once everything is written, so after any exit, kill or crash --out holds
// either the complete previous run or the complete new one, never files of two runs.
#pragma once

#include <filesystem>
#include <string>

namespace swarm3d::scenarios {

/// A folder as messages show it: normalized, ending in '/'.
std::string DisplayDir(const std::filesystem::path& dir);

class StagedOutputDir {
 public:
  /// Prepares the staging folder for final_dir: checks final_dir is new, empty or a folder of
  /// swarm3d outputs (it will be replaced whole, so nothing else may be in it), removes staging
  /// folders that killed runs left beside it, and creates a fresh one. Throws
  /// std::runtime_error naming the folder and the reason.
  explicit StagedOutputDir(std::filesystem::path final_dir);
  /// Removes the staging folder unless Commit succeeded.
  ~StagedOutputDir();
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;

  /// Where to write the run's files now.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& final_dir() const { return final_; }

  /// Swaps the staging folder into final_dir in one atomic step (renameat2 RENAME_EXCHANGE when
  /// final_dir exists, else a rename), then removes the previous run's folder. Throws
  /// std::runtime_error on failure, leaving final_dir as it was.
  void Commit();

  /// Names a folder may hold and still be replaced: what run and batch write.
  static bool IsSwarm3dOutputEntry(const std::string& name);

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace swarm3d::scenarios
