#include "scenarios/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "controllers/registry.h"
#include "engine/world.h"
#ifdef SWARM3D_HAVE_RENDER
#include "render/contact_sheet.h"
#include "render/frame_recorder.h"
#include "render/video.h"
#endif

namespace swarm3d::scenarios {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Ticks in t_s simulated seconds, rounded up (a stop or cadence never fires early), at least
/// one; a duration longer than a 64-bit tick count holds saturates (no limit in practice)
/// instead of overflowing the cast (a cadence of 0 ticks then divided by zero).
uint64_t TicksIn(double t_s, double dt_s) {
  const double ticks = std::ceil(t_s / dt_s - 1e-9);
  if (!(ticks < 1.0e19)) return std::numeric_limits<uint64_t>::max();
  return static_cast<uint64_t>(std::max(1.0, ticks));
}

}  // namespace

// named (not anonymous): ScenarioRun::Impl holds one
namespace run_detail {

/// Records frames at the render cadence; without a renderer in the build it refuses frames.
class Frames {
 public:
  Frames(const Scenario& scenario, const RunOptions& options)
      : render_(scenario.render), dt_s_(scenario.world.dt_s) {
    if (!scenario.render.enabled || !options.allow_frames) return;
    if (options.frames_dir.empty()) throw std::invalid_argument("RunScenario: frames_dir is empty");
#ifdef SWARM3D_HAVE_RENDER
    render_.medium = scenario.world.profile.medium;
    render_.vehicle_label = scenario.world.profile.name;
    recorder_ = std::make_unique<render::FrameRecorder>(render_, options.frames_dir, scenario.name);
    frames_dir_ = options.frames_dir;
    video_path_ = options.video_path;
    sheet_path_ = options.contact_sheet_path;
    scenario_name_ = scenario.name;
#else
    throw std::runtime_error(
        "this swarm3d was built without the renderer (SWARM3D_BUILD_RENDER=OFF); no frames");
#endif
  }

  bool active() const {
#ifdef SWARM3D_HAVE_RENDER
    return recorder_ != nullptr;
#else
    return false;
#endif
  }

  /// Whether the tick just taken is due a frame.
  bool Due(uint64_t tick, bool round_ended, uint64_t rounds) const {
    if (render_.every_seconds > 0) return tick % TicksIn(render_.every_seconds, dt_s_) == 0;
    return round_ended && render_.every_rounds > 0 && rounds % render_.every_rounds == 0;
  }

  void Capture(const engine::Snapshot& snapshot, const controllers::Algorithm& algorithm) {
#ifdef SWARM3D_HAVE_RENDER
    if (!recorder_) return;
    recorder_->Capture(snapshot, algorithm.Draw(snapshot));
    last_tick_ = snapshot.tick;
#else
    (void)snapshot;
    (void)algorithm;
#endif
  }
  uint64_t last_tick() const { return last_tick_; }

  /// Waits for the writes; encodes the video when asked. Returns frames written.
  int Finish(std::string& video_message, std::string& sheet_message) {
#ifdef SWARM3D_HAVE_RENDER
    if (!recorder_) return 0;
    const int frames = recorder_->Finish();
    if (render_.video && !video_path_.empty()) {
      // time-based frames play in real time; round-based ones at a steady 25 fps
      const double fps =
          render_.every_seconds > 0 ? std::clamp(1.0 / render_.every_seconds, 1.0, 60.0) : 25.0;
      render::EncodeVideo(frames_dir_, video_path_, fps, video_message);
    }
    // like the video, a sheet that cannot be made is said and the run is kept
    if (render_.contact_sheet && !sheet_path_.empty()) {
      try {
        render::WriteContactSheet(frames_dir_, recorder_->Captions(), frames, scenario_name_,
                                  sheet_path_);
      } catch (const std::exception& e) {
        sheet_message = std::string("no contact sheet: ") + e.what();
      }
    }
    return frames;
#else
    (void)video_message;
    (void)sheet_message;
    return 0;
#endif
  }

 private:
  RenderSpec render_;
  double dt_s_;
  uint64_t last_tick_ = 0;
#ifdef SWARM3D_HAVE_RENDER
  std::unique_ptr<render::FrameRecorder> recorder_;
  std::string frames_dir_;
  std::string video_path_;
  std::string sheet_path_;
  std::string scenario_name_;
#endif
};

}  // namespace run_detail

const std::vector<std::string>& CommonColumns() {
  static const std::vector<std::string> kColumns = {"round", "time_s", "live", "path_length_m",
                                                    "collisions"};
  return kColumns;
}

controllers::RunContext RunContextOf(const Scenario& scenario) {
  controllers::RunContext run;
  run.world = scenario.world;
  const engine::TargetsConfig& t = scenario.world.targets;
  run.targets_total = t.static_count + t.moving_count + t.intruder_count;
  run.max_grid_vertices = scenario.limits.grid_vertices;
  return run;
}

const controllers::Summary& CommonSummaryPrototype() {
  // the keys RunScenario writes below, in its order (runner_test holds the two together)
  static const controllers::Summary kPrototype = {
      {"scenario", std::string()},
      {"seed", int64_t{0}},
      {"trial", int64_t{0}},
      {"version", std::string()},
      {"success", false},
      {"rounds", int64_t{0}},
      {"sim_time_s", 0.0},
      {"wall_time_s", 0.0},
      {"path_length_m", 0.0},
      {"collisions", int64_t{0}},
      {"wall_contacts", int64_t{0}},
      {"min_separation_m", 0.0},
      {"round_timeouts", int64_t{0}},
      {"stop_reason", std::string()},
  };
  return kPrototype;
}

struct ScenarioRun::Impl {
  Impl(const Scenario& s, const RunOptions& o, const AgentOverride& override_agent)
      : scenario(s),
        options(o),
        wall_start(Clock::now()),
        info(controllers::FindAlgorithm(s.algorithm.name)),
        algorithm(MakeAlgorithm(s, info)),
        world(s.world, algorithm->Rounds(), o.threads),
        frames(s, o),
        max_ticks(TicksIn(s.stop.max_seconds, s.world.dt_s)),
        last_progress(wall_start) {
    world.set_measured_threads(o.measured_threads);
    const engine::WorldConfig& config = scenario.world;
    // one agent per vehicle, bound to its vehicle: the override's where it makes one
    for (uint32_t i = 0; i < config.vehicle_count; ++i) {
      const engine::VehicleId id{i};
      std::unique_ptr<controllers::Agent> agent = override_agent ? override_agent(id) : nullptr;
      if (!agent) agent = algorithm->MakeAgent(id);
      controllers::AgentContext context;
      context.id = id;
      context.vehicle_count = config.vehicle_count;
      context.profile = config.profile;
      context.region = config.region;
      context.sensing_range_m = config.sensing.range_m;
      context.comm_range_m = config.comms.range_m;
      context.dt_s = config.dt_s;
      context.seed = config.seed;
      context.trial = config.trial;
      context.avoidance = config.avoidance;
      agent->Reset(context);
      agents.push_back(agent.get());
      owned.push_back(std::move(agent));
    }
    columns = CommonColumns();
    algorithm_columns = algorithm->MetricColumns();
    columns.insert(columns.end(), algorithm_columns.begin(), algorithm_columns.end());
    frames.Capture(world.snapshot(), *algorithm);
  }

  static std::unique_ptr<controllers::Algorithm> MakeAlgorithm(
      const Scenario& s, const controllers::AlgorithmInfo* info) {
    if (info == nullptr) throw std::runtime_error("unknown algorithm " + s.algorithm.name);
    std::unique_ptr<controllers::Algorithm> made = info->make(s.algorithm.params, RunContextOf(s));
    if (!made) throw std::runtime_error("algorithm " + info->name + " made nothing");
    return made;
  }

  /// The round's metrics row, when the tick ended a round.
  void RecordRound(const engine::Snapshot& snapshot) {
    algorithm_row.clear();
    algorithm->EndRound(snapshot, agents, algorithm_row);
    const double progress = algorithm->Progress();
    if (!std::isnan(progress) &&
        (std::isnan(best_progress) ||
         progress > best_progress + 1e-9 * std::max(1.0, std::abs(best_progress)))) {
      best_progress = progress;
      best_progress_at_s = snapshot.time_s;
    }
    if (algorithm_row.size() != algorithm_columns.size()) {
      throw std::logic_error("algorithm " + info->name + " filled " +
                             std::to_string(algorithm_row.size()) + " metric values for " +
                             std::to_string(algorithm_columns.size()) + " columns");
    }
    if (!algorithm->RowDue()) return;
    double path_length_m = 0.0;
    for (const auto& v : snapshot.vehicles) path_length_m += v.path_length_m;
    std::vector<double> row = {static_cast<double>(world.rounds_completed()), snapshot.time_s,
                               static_cast<double>(world.live_count()), path_length_m,
                               static_cast<double>(snapshot.collisions)};
    row.insert(row.end(), algorithm_row.begin(), algorithm_row.end());
    rows.push_back(std::move(row));
  }

  /// Why the run stops after this tick, or "" to go on.
  std::string StopReason() const {
    if (algorithm->Finished()) return "finished";
    if (world.all_done()) return "all_done";
    if (world.live_count() == 0) return "no_live_vehicles";
    if (world.live_count() < algorithm->MinLiveVehicles()) return "too_few_live_vehicles";
    if (world.rounds_completed() >= scenario.stop.max_rounds) return "max_rounds";
    if (world.tick() >= max_ticks) return "max_seconds";
    if (scenario.stop.no_progress_s > 0.0 && !std::isnan(best_progress) &&
        world.time_s() - best_progress_at_s >= scenario.stop.no_progress_s) {
      return "no_progress";
    }
    if (options.interrupt != nullptr && options.interrupt->load(std::memory_order_relaxed)) {
      return "interrupted";
    }
    return {};
  }

  // tick until the algorithm finishes, every agent is done, or a limit is hit
  bool Tick() {
    if (!stop_reason.empty()) return true;
    world.Tick(agents);
    const engine::Snapshot& snapshot = world.snapshot();
    algorithm->EndTick(snapshot, agents);
    if (world.round_ended()) RecordRound(snapshot);
    // intruders that wait for full coverage set off in the round after it is reached
    if (intruders_waiting && world.round_ended() && algorithm->Success()) {
      world.ReleaseIntruders();
      intruders_waiting = false;
    }
    if (frames.active() &&
        frames.Due(world.tick(), world.round_ended(), world.rounds_completed())) {
      frames.Capture(snapshot, *algorithm);
    }
    stop_reason = StopReason();
    if (!stop_reason.empty()) return true;
    if (options.progress && SecondsSince(last_progress) >= options.progress_interval_s) {
      last_progress = Clock::now();
      options.progress({world.rounds_completed(), world.time_s(), SecondsSince(wall_start)});
    }
    return false;
  }

  RunResult Finish() {
    if (finished) throw std::logic_error("ScenarioRun::Finish called twice");
    finished = true;
    if (stop_reason.empty()) stop_reason = "stopped";
    RunResult result;
    result.columns = columns;
    result.rows = std::move(rows);
    result.stop_reason = stop_reason;
    // the final state always makes the last frame
    if (frames.active() && frames.last_tick() != world.tick()) {
      frames.Capture(world.snapshot(), *algorithm);
    }
    result.frames_written = frames.Finish(result.video_message, result.sheet_message);

    const engine::WorldConfig& config = scenario.world;
    const engine::Snapshot& end = world.snapshot();
    double path_length_m = 0.0;
    for (const auto& v : end.vehicles) path_length_m += v.path_length_m;
    result.success = algorithm->Success();
    result.rounds = world.rounds_completed();
    result.sim_time_s = world.time_s();
    result.wall_time_s = SecondsSince(wall_start);
    result.state_hash = world.StateHash();

    // no two vehicles ever within proximity range: the range less two radii bounds the gap
    const double no_pair_m = (config.sensing.proximity_range_m > 0.0
                                  ? config.sensing.proximity_range_m
                                  : engine::DefaultProximityRange(
                                        config.profile, config.avoidance.separation_margin_m)) -
                             2.0 * config.profile.radius_m;
    // summary.json: the common keys of DESIGN.md, then the algorithm's
    result.summary = {
        {"scenario", scenario.name},
        {"seed", static_cast<int64_t>(config.seed)},
        {"trial", static_cast<int64_t>(config.trial)},
        {"version", std::string(SWARM3D_VERSION)},
        {"success", result.success},
        {"rounds", static_cast<int64_t>(result.rounds)},
        {"sim_time_s", result.sim_time_s},
        {"wall_time_s", result.wall_time_s},
        {"path_length_m", path_length_m},
        {"collisions", static_cast<int64_t>(end.collisions)},
        {"wall_contacts", static_cast<int64_t>(end.wall_contacts)},
        {"min_separation_m",
         std::isfinite(end.min_separation_m) ? end.min_separation_m : no_pair_m},
        {"round_timeouts", static_cast<int64_t>(end.round_timeouts)},
        {"stop_reason", result.stop_reason},
    };
    for (auto& entry : algorithm->Summarize()) result.summary.push_back(std::move(entry));
    result.headline = algorithm->HeadlineMetric();
    return result;
  }

  const Scenario scenario;  // a copy: the run outlives the caller's scenario (Python)
  RunOptions options;
  Clock::time_point wall_start;
  const controllers::AlgorithmInfo* info;
  std::unique_ptr<controllers::Algorithm> algorithm;
  engine::World world;
  std::vector<std::unique_ptr<controllers::Agent>> owned;
  std::vector<controllers::Agent*> agents;
  run_detail::Frames frames;
  uint64_t max_ticks;
  std::vector<std::string> columns;
  std::vector<std::string> algorithm_columns;
  std::vector<std::vector<double>> rows;
  std::vector<double> algorithm_row;
  Clock::time_point last_progress;
  // the best progress seen and when: a run that has not improved on it for no_progress_s is
  // hopeless (a livelock, a network cut in two, a loss rate the rule cannot work through)
  double best_progress = std::numeric_limits<double>::quiet_NaN();
  double best_progress_at_s = 0.0;
  bool intruders_waiting = scenario.world.targets.intruders_wait;
  std::string stop_reason;
  bool finished = false;
};

ScenarioRun::ScenarioRun(const Scenario& scenario, const RunOptions& options,
                         const AgentOverride& agents)
    : impl_(std::make_unique<Impl>(scenario, options, agents)) {}
ScenarioRun::~ScenarioRun() = default;
bool ScenarioRun::Tick() { return impl_->Tick(); }
bool ScenarioRun::stopped() const { return !impl_->stop_reason.empty(); }
const std::string& ScenarioRun::stop_reason() const { return impl_->stop_reason; }
const engine::World& ScenarioRun::world() const { return impl_->world; }
const controllers::Algorithm& ScenarioRun::algorithm() const { return *impl_->algorithm; }
const std::vector<std::string>& ScenarioRun::columns() const { return impl_->columns; }
const std::vector<std::vector<double>>& ScenarioRun::rows() const { return impl_->rows; }
RunResult ScenarioRun::Finish() { return impl_->Finish(); }

unsigned DefaultRunThreads(bool frames) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return frames && cores > 1 ? cores - 1 : cores;
}

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  ScenarioRun run(scenario, options);
  while (!run.Tick()) {
  }
  return run.Finish();
}

}  // namespace swarm3d::scenarios
