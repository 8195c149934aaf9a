// The folder `swarm3d run` writes, as one unit: the run's frames and video go into a staging
// folder beside it, metrics.csv, summary.json and metrics.png follow, and the whole folder is
// swapped into place at the end (scenarios/output_dir.h). The CLI and the Python module share it.
#pragma once

#include <filesystem>
#include <string>

#include "scenarios/output_dir.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"

namespace swarm3d::scenarios {

/// The folder a run writes: `out` when given, else the scenario's output.dir, else out/<name>/.
std::filesystem::path RunFolderPath(const Scenario& scenario, const std::string& out);

class RunFolder {
 public:
  /// Prepares the staging folder; throws std::runtime_error naming the folder and the reason.
  explicit RunFolder(const std::filesystem::path& dir);
  /// The options a run into this folder needs (frames and video in the staging folder).
  RunOptions Options(RunOptions options) const;
  /// Writes the run's files and swaps the folder into place; throws std::runtime_error when a
  /// file cannot be written (the folder then keeps its previous run). Returns why the plot the
  /// scenario asked for could not be drawn, or "".
  std::string Commit(const Scenario& scenario, const RunResult& result);
  const std::filesystem::path& dir() const { return staged_.final_dir(); }

 private:
  StagedOutputDir staged_;
};

}  // namespace swarm3d::scenarios
