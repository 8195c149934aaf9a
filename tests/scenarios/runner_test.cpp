#include "scenarios/runner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/loader.h"

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

/// The shipped demo scenario with overrides.
Scenario Rendezvous(const std::vector<std::string>& sets = {}) {
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  if (root == nullptr) throw std::runtime_error("SWARM3D_SOURCE_DIR is not set (run via ctest)");
  Warnings warnings;
  return LoadScenarioFile(std::string(root) + "/scenarios/rendezvous.yaml", sets, &warnings);
}

/// Value of a summary key, or fails the test.
const controllers::SummaryValue& At(const controllers::Summary& summary, const std::string& key) {
  for (const auto& [k, v] : summary) {
    if (k == key) return v;
  }
  throw std::runtime_error("summary has no " + key);
}

TEST(Runner, RendezvousMeetsOnSeededTrials) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const RunResult r = RunScenario(Rendezvous({"seed=" + std::to_string(seed)}));
    EXPECT_TRUE(r.success) << "seed " << seed;
    EXPECT_EQ(r.stop_reason, "finished") << "seed " << seed;
    // the vehicles actually moved to meet: the last row has them within meet_radius_m
    ASSERT_FALSE(r.rows.empty());
    EXPECT_LE(r.rows.back()[6], 5.0) << "seed " << seed;  // max_to_centroid_m
    EXPECT_GT(r.rows.back()[3], 100.0) << "seed " << seed;  // path_length_m
  }
}

TEST(Runner, DisconnectedVehiclesNeverMeet) {
  // two vehicles 80 m apart with R_c = 10 m hear nothing, so their estimates never agree
  const RunResult r = RunScenario(Rendezvous(
      {"vehicles.count=2", "vehicles.placement={positions: [[10, 50, 50], [90, 50, 50]]}",
       "comms.range=10", "stop.max_seconds=20"}));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.stop_reason, "max_seconds");
  EXPECT_DOUBLE_EQ(r.sim_time_s, 20.0);
}

TEST(Runner, AHopelessRunStopsForNoProgress) {
  // the same two vehicles never draw together: once their spread has not shrunk for 30 s the
  // run ends, long before its time limit; with the rule off it runs to the limit
  const std::vector<std::string> apart = {
      "vehicles.count=2", "vehicles.placement={positions: [[10, 50, 50], [90, 50, 50]]}",
      "comms.range=10", "stop.max_seconds=500"};
  std::vector<std::string> sets = apart;
  sets.push_back("stop.no_progress_s=30");
  const RunResult r = RunScenario(Rendezvous(sets));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.stop_reason, "no_progress");
  EXPECT_GE(r.sim_time_s, 30.0);
  EXPECT_LT(r.sim_time_s, 40.0);
  sets = apart;
  sets.push_back("stop.no_progress_s=0");
  sets.push_back("stop.max_seconds=60");
  EXPECT_EQ(RunScenario(Rendezvous(sets)).stop_reason, "max_seconds");
  // a run that gets somewhere is not stopped however tight the rule
  EXPECT_EQ(RunScenario(Rendezvous({"stop.no_progress_s=5"})).stop_reason, "finished");
}

TEST(Runner, RowsHaveTheCommonThenTheAlgorithmColumns) {
  const RunResult r = RunScenario(Rendezvous({"stop.max_rounds=4"}));
  ASSERT_GE(r.columns.size(), CommonColumns().size());
  EXPECT_EQ(std::vector<std::string>(r.columns.begin(), r.columns.begin() + 5),
            (std::vector<std::string>{"round", "time_s", "live", "path_length_m", "collisions"}));
  EXPECT_EQ(r.columns[5], "estimate_spread_m");
  EXPECT_EQ(r.stop_reason, "max_rounds");
  EXPECT_EQ(r.rounds, 4u);
  ASSERT_EQ(r.rows.size(), 4u);
  for (size_t i = 0; i < r.rows.size(); ++i) {
    ASSERT_EQ(r.rows[i].size(), r.columns.size());
    EXPECT_EQ(r.rows[i][0], static_cast<double>(i + 1));
    EXPECT_NEAR(r.rows[i][1], 0.5 * static_cast<double>(i + 1), 1e-9);  // comm_period_s 0.5
    EXPECT_EQ(r.rows[i][2], 20.0);
  }
  // the consensus spread shrinks round by round (eq. cons1 averages)
  EXPECT_LT(r.rows[3][5], r.rows[0][5]);
}

TEST(Runner, SummaryStartsWithTheCommonKeysInOrder) {
  const RunResult r = RunScenario(Rendezvous({"stop.max_rounds=2", "seed=5", "trial=2"}));
  const std::vector<std::string> keys = {"scenario", "seed", "trial", "version", "success",
                                         "rounds", "sim_time_s", "wall_time_s", "path_length_m",
                                         "collisions", "wall_contacts", "min_separation_m",
                                         "round_timeouts", "stop_reason"};
  ASSERT_GT(r.summary.size(), keys.size());
  for (size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(r.summary[i].first, keys[i]);
  EXPECT_EQ(std::get<std::string>(At(r.summary, "scenario")), "rendezvous");
  EXPECT_EQ(std::get<int64_t>(At(r.summary, "seed")), 5);
  EXPECT_EQ(std::get<int64_t>(At(r.summary, "trial")), 2);
  EXPECT_EQ(std::get<int64_t>(At(r.summary, "rounds")), 2);
  EXPECT_EQ(std::get<std::string>(At(r.summary, "stop_reason")), "max_rounds");
  EXPECT_FALSE(std::get<bool>(At(r.summary, "success")));
}

// `expect:` blocks are checked at load against the prototype; it must be what runs report
TEST(Runner, EveryShippedScenarioReportsExactlyItsPrototypesKeysAndTypes) {
  const fs::path dir = fs::path(std::getenv("SWARM3D_SOURCE_DIR")) / "scenarios";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    Warnings warnings;
    const Scenario scenario = LoadScenarioFile(entry.path().string(), {"stop.max_rounds=2"},
                                               &warnings);
    const RunResult r = RunScenario(scenario);
    ASSERT_EQ(r.summary.size(), scenario.summary_prototype.size()) << entry.path();
    for (size_t i = 0; i < r.summary.size(); ++i) {
      EXPECT_EQ(r.summary[i].first, scenario.summary_prototype[i].first) << entry.path();
      EXPECT_EQ(r.summary[i].second.index(), scenario.summary_prototype[i].second.index())
          << entry.path() << " " << r.summary[i].first;
    }
    // the common part is the runner's own prototype
    const controllers::Summary& common = CommonSummaryPrototype();
    for (size_t i = 0; i < common.size(); ++i) {
      EXPECT_EQ(r.summary[i].first, common[i].first);
    }
  }
  EXPECT_GE(files, 20);
}

TEST(Runner, StopsWhenEveryVehicleHasFailed) {
  const RunResult r = RunScenario(Rendezvous(
      {"vehicles.count=2", "vehicles.placement={positions: [[10, 50, 50], [90, 50, 50]]}",
       "comms.failures.at=[{id: 0, time: 1}, {id: 1, time: 1}]"}));
  EXPECT_EQ(r.stop_reason, "no_live_vehicles");
  EXPECT_FALSE(r.success);
  EXPECT_NEAR(r.sim_time_s, 1.0, 0.011);
}

// issue 13: rendezvous with 19 of 20 vehicles failed reported "met"; one vehicle meets nobody
TEST(Runner, RendezvousStopsWhenFewerThanTwoCanMeet) {
  std::string failures = "comms.failures.at=[";
  for (int id = 1; id < 20; ++id) {
    failures += (id > 1 ? ", " : "") + std::string("{id: ") + std::to_string(id) + ", time: 1}";
  }
  const RunResult r = RunScenario(Rendezvous({"vehicles.count=20", failures + "]"}));
  EXPECT_EQ(r.stop_reason, "too_few_live_vehicles");
  EXPECT_FALSE(r.success);
  EXPECT_NEAR(r.sim_time_s, 1.0, 0.011);
}

TEST(Runner, ReportsProgress) {
  RunOptions options;
  options.progress_interval_s = 0.0;
  std::vector<RunProgress> seen;
  options.progress = [&seen](const RunProgress& p) { seen.push_back(p); };
  const RunResult r = RunScenario(Rendezvous({"stop.max_rounds=6"}), options);
  ASSERT_FALSE(seen.empty());
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i].sim_time_s, seen[i - 1].sim_time_s);
  EXPECT_LE(seen.back().sim_time_s, r.sim_time_s);
}

// Golden hash of the demo scenario's final state (seed 1). Regenerate only on purpose (a change
// to the engine, guidance or rendezvous that is meant to change trajectories): run
// `SWARM3D_SOURCE_DIR=$PWD build/<dir>/tests/runner_test --gtest_filter=*Golden*`, copy the
// printed hash here, and say why in the commit.
constexpr uint64_t kGoldenRendezvousHash = 0x28d1283b32ce57d4ull;

TEST(RunnerDeterminism, SameScenarioSameRowsAndHashAndGolden) {
  const RunResult a = RunScenario(Rendezvous());
  const RunResult b = RunScenario(Rendezvous());
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.state_hash, b.state_hash);
  EXPECT_EQ(a.rounds, b.rounds);
  EXPECT_EQ(a.state_hash, kGoldenRendezvousHash)
      << "golden hash changed: 0x" << std::hex << a.state_hash;
  // another seed is another run
  EXPECT_NE(RunScenario(Rendezvous({"seed=2"})).state_hash, a.state_hash);
}

TEST(RunnerFrames, DisallowedFramesWriteNothing) {
  const fs::path dir = fs::temp_directory_path() /
                       ("swarm3d_runner_frames_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunOptions options;
  options.allow_frames = false;
  options.frames_dir = (dir / "frames").string();
  const RunResult r = RunScenario(Rendezvous({"render.enabled=true", "stop.max_rounds=2"}), options);
  EXPECT_EQ(r.frames_written, 0);
  EXPECT_FALSE(fs::exists(dir));
}

#ifdef SWARM3D_HAVE_RENDER
TEST(RunnerFrames, FramesAtTheRoundCadenceDoNotChangeResults) {
  const fs::path dir = fs::temp_directory_path() /
                       ("swarm3d_runner_frames_on_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunOptions options;
  options.frames_dir = (dir / "frames").string();
  const std::vector<std::string> sets = {"stop.max_rounds=4", "render.size=[64, 48]",
                                         "render.every_rounds=2"};
  std::vector<std::string> with_frames = sets;
  with_frames.push_back("render.enabled=true");
  const RunResult drawn = RunScenario(Rendezvous(with_frames), options);
  const RunResult plain = RunScenario(Rendezvous(sets));
  // the start, rounds 2 and 4
  EXPECT_EQ(drawn.frames_written, 3);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_000003.png"));
  EXPECT_EQ(drawn.rows, plain.rows);
  EXPECT_EQ(drawn.state_hash, plain.state_hash);
  fs::remove_all(dir);
}

// A cadence or a limit longer than a 64-bit tick count saturates: it once overflowed the cast and
// took tick % 0 (SIGFPE), or ended a "no limit" run after one tick.
TEST(RunnerFrames, HugeDurationsMeanNoLimitNotACrash) {
  const fs::path dir = fs::temp_directory_path() /
                       ("swarm3d_runner_frames_huge_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunOptions options;
  options.frames_dir = (dir / "frames").string();
  const RunResult r = RunScenario(
      Rendezvous({"stop.max_rounds=3", "stop.max_seconds=1e9", "limits.vehicle_ticks=0",
                  "render.enabled=true",
                  "render.size=[16, 16]", "render.every_rounds=0", "render.every_seconds=1e300"}),
      options);
  EXPECT_EQ(r.stop_reason, "max_rounds");
  EXPECT_EQ(r.rounds, 3u);
  EXPECT_EQ(r.frames_written, 2);  // the start and the last state, none between
  fs::remove_all(dir);
}
#endif

}  // namespace
}  // namespace swarm3d::scenarios
