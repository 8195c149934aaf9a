// Runs one scenario: builds the World and one Agent per vehicle, ticks to the stop rule, and
// collects the per-round metrics, the summary and the final state hash. Re-entrant (no globals),
// so trials can run in threads; writes nothing unless frames are asked for.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controllers/algorithm.h"
#include "scenarios/scenario.h"

namespace swarm3d::engine {
class World;
}

namespace swarm3d::scenarios {

/// Where a run is, for progress lines.
struct RunProgress {
  uint64_t rounds = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
};

struct RunOptions {
  /// Render frames when the scenario's render.enabled is set; false: the run writes nothing.
  bool allow_frames = true;
  std::string frames_dir;  ///< folder for frame_NNNNNN.png (required when frames are rendered)
  std::string video_path;  ///< where render.video writes the MP4 ("" = no video)
  /// where render.contact_sheet writes its sheet of 12 frames ("" = no sheet)
  std::string contact_sheet_path;
  /// Called about every progress_interval_s of wall time (may be empty).
  std::function<void(const RunProgress&)> progress;
  double progress_interval_s = 0.5;
  /// Threads the agents' decisions run on (engine::World); the results are the same for any
  /// count. 1 for agents that must stay on the calling thread.
  unsigned threads = 1;
  /// false: the ticks run on all `threads` even where one thread measures faster (tests that
  /// must exercise the pool); see engine::World::set_measured_threads.
  bool measured_threads = true;
  /// When set and it becomes true (a SIGINT or SIGTERM handler), the run stops after the tick
  /// in progress with stop_reason "interrupted" and returns a complete result.
  const std::atomic<bool>* interrupt = nullptr;
};

/// Everything a run produced, in memory.
struct RunResult {
  std::vector<std::string> columns;  ///< metrics.csv header: common columns, then the algorithm's
  std::vector<std::vector<double>> rows;  ///< one per recorded round
  controllers::Summary summary;  ///< summary.json entries: common keys, then the algorithm's
  bool success = false;
  uint64_t rounds = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  /// finished | all_done | no_live_vehicles | too_few_live_vehicles | max_rounds | max_seconds |
  /// no_progress | interrupted | stopped (ScenarioRun::Finish before the stop rule)
  std::string stop_reason;
  uint64_t state_hash = 0;  ///< World::StateHash() at the end
  int frames_written = 0;
  std::string video_message;  ///< what became of the video, when one was asked for
  std::string sheet_message;  ///< why there is no contact sheet, when one was asked for ("" = made)
  controllers::Headline headline;  ///< what the run's plot shows
};

/// The metrics.csv columns every run has, before the algorithm's own.
const std::vector<std::string>& CommonColumns();

/// The summary.json entries every run has, before the algorithm's own: keys in order, each with
/// a value of its type (the values themselves mean nothing).
const controllers::Summary& CommonSummaryPrototype();
/// What the scenario's algorithm is told about its run (the loader builds it the same way).
controllers::RunContext RunContextOf(const Scenario& scenario);

/// Makes the agent that drives vehicle id in place of the algorithm's own, or nullptr to keep
/// the algorithm's (a Python controller, a test double). The run calls Reset on it.
using AgentOverride = std::function<std::unique_ptr<controllers::Agent>(engine::VehicleId id)>;

/// A run in progress, tick by tick: RunScenario drives one to its stop rule; a caller that steps
/// the world itself (the Python module) holds one. Not copyable; one thread at a time.
class ScenarioRun {
 public:
  /// Builds the algorithm, the World and one agent per vehicle (override first), and captures
  /// the first frame when frames are on. Throws like RunScenario.
  explicit ScenarioRun(const Scenario& scenario, const RunOptions& options = {},
                       const AgentOverride& agents = {});
  ~ScenarioRun();
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  /// One tick and what follows it: the round's metrics row, a frame when due, the stop rule.
  /// Returns true once the run has stopped (then stop_reason() is set and Tick does nothing).
  bool Tick();
  bool stopped() const;
  /// "" while running; else as RunResult::stop_reason.
  const std::string& stop_reason() const;
  const engine::World& world() const;
  const controllers::Algorithm& algorithm() const;
  /// The metrics.csv header and the rows recorded so far.
  const std::vector<std::string>& columns() const;
  const std::vector<std::vector<double>>& rows() const;

  /// Ends the run where it is (stop_reason "stopped" when its stop rule was not met): the last
  /// frame, the video, the summary. Call once; the run is over afterwards.
  RunResult Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs the scenario to its stop rule. Throws std::runtime_error (or ParamError) on failure.
RunResult RunScenario(const Scenario& scenario, const RunOptions& options = {});

/// The threads a run's ticks get when the user names none (`swarm3d run`, swarm3d.run): the
/// machine's cores, one fewer when frames are drawn. The renderer keeps a core busy (llvmpipe
/// rasterizes on every core, and on the coverage demo frames cost about what the run does), and a
/// second simulation thread then only competes with it: on 2 cores, the demo with frames took
/// 3.00 s with 2 simulation threads and 2.82 s with 1 (bench_frames).
unsigned DefaultRunThreads(bool frames);

}  // namespace swarm3d::scenarios
