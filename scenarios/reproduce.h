// `swarm3d reproduce`: runs the thesis's experiments over seeded trials and writes REPORT.md with
// each thesis table beside ours (rounds and seconds), plus gnuplot plots.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace swarm3d::scenarios {

struct ReproduceSpec {
  std::string scenario_dir;  ///< where the thesis scenarios live (the source tree's scenarios/)
  std::string out_dir = "out/reproduce";
  uint64_t trials = 50;  ///< per case (Experiment::trials_scale times more for some)
  unsigned jobs = 1;
  std::vector<std::string> only;  ///< experiment ids to run (empty = all)
  std::function<void(const std::string& line)> progress;
};

/// Ids and titles of the experiments, in report order.
std::vector<std::pair<std::string, std::string>> ReproduceExperiments();

/// Runs the experiments and writes DIR/REPORT.md, DIR/plots/*.png (when gnuplot is installed)
/// and DIR/results.json. Returns the report text. Throws on a bad scenario or unwritable DIR.
std::string RunReproduce(const ReproduceSpec& spec);

}  // namespace swarm3d::scenarios
