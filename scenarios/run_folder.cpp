#include "scenarios/run_folder.h"

#include "scenarios/output.h"
#include "scenarios/plot.h"

namespace swarm3d::scenarios {

std::filesystem::path RunFolderPath(const Scenario& scenario, const std::string& out) {
  if (!out.empty()) return out;
  if (!scenario.output.dir.empty()) return scenario.output.dir;
  return std::filesystem::path("out") / scenario.name;
}

RunFolder::RunFolder(const std::filesystem::path& dir) : staged_(dir) {}

RunOptions RunFolder::Options(RunOptions options) const {
  options.frames_dir = (staged_.staging() / "frames").string();
  options.video_path = (staged_.staging() / "run.mp4").string();
  options.contact_sheet_path = (staged_.staging() / "frames.png").string();
  return options;
}

std::string RunFolder::Commit(const Scenario& scenario, const RunResult& result) {
  const std::filesystem::path& stage = staged_.staging();
  if (scenario.output.metrics) {
    WriteFileAtomic(stage / "metrics.csv", MetricsCsv(result.columns, result.rows));
  }
  WriteFileAtomic(stage / "summary.json", SummaryJson(result.summary));
  // a plot that cannot be drawn is said, and the run's numbers are kept
  std::string why;
  if (scenario.render.plot) why = PlotRun(result, scenario.name, stage / "metrics.png");
  staged_.Commit();
  return why;
}

}  // namespace swarm3d::scenarios
