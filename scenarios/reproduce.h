// `swarm3d reproduce`: runs the thesis's experiments over seeded trials and writes REPORT.md with
// each thesis table beside ours (rounds and seconds), plus gnuplot plots.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm3d::scenarios {

struct ReproduceSpec {
  std::string scenario_dir;  ///< where the thesis scenarios live (the source tree's scenarios/)
  std::string out_dir = "out/reproduce";
  uint64_t trials = 50;  ///< per case (Experiment::trials_scale times more for some)
  unsigned jobs = 1;
  std::vector<std::string> only;  ///< experiment ids to run (empty = all)
  /// Keep the trials a killed or interrupted reproduce left in BatchesDir(out_dir), or a
  /// finished one in out_dir/batches/, for the cases whose file, sets and trials match, and run
  /// only the missing ones. Without it every trial runs, and a BatchesDir left by an unfinished
  /// reproduce is refused (it is not thrown away unasked).
  bool resume = false;
  /// When set and it becomes true, the running case stops at its next tick (what it did is
  /// kept in BatchesDir for resume) and RunReproduce throws ReproduceInterrupted.
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const std::string& line)> progress;
};

/// Thrown by RunReproduce when spec.interrupt stopped it.
struct ReproduceInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Where a reproduce writing out_dir keeps each case's batch folder (batch.json, trials.csv,
/// summary.json) while it runs: beside out_dir, so a kill leaves them; once the report is
/// written they move into it as out_dir/batches/.
std::filesystem::path BatchesDir(const std::filesystem::path& out_dir);

/// Ids and titles of the experiments, in report order.
std::vector<std::pair<std::string, std::string>> ReproduceExperiments();

/// Runs the experiments and writes DIR/REPORT.md, DIR/plots/*.png (when gnuplot is installed),
/// DIR/results.json and DIR/batches/<experiment>/<NN-case>/ (every case's trials). Returns the
/// report text. Throws on a bad scenario or unwritable DIR.
std::string RunReproduce(const ReproduceSpec& spec);

}  // namespace swarm3d::scenarios
