// ScenarioRun: the stepwise run RunScenario drives, and agents that replace the algorithm's.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "engine/world.h"
#include "scenarios/loader.h"
#include "scenarios/runner.h"

namespace swarm3d::scenarios {
namespace {

Scenario Rendezvous(const std::vector<std::string>& sets = {}) {
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  if (root == nullptr) throw std::runtime_error("SWARM3D_SOURCE_DIR is not set (run via ctest)");
  Warnings warnings;
  return LoadScenarioFile(std::string(root) + "/scenarios/rendezvous.yaml", sets, &warnings);
}

/// Holds still and says it is done: a stand-in for a controller written elsewhere.
class Hover : public controllers::Agent {
 public:
  explicit Hover(int* resets) : resets_(resets) {}
  void Reset(const controllers::AgentContext&) override { ++*resets_; }
  controllers::Decision Step(const controllers::Observation&) override {
    controllers::Decision d;
    d.done = true;
    return d;
  }

 private:
  int* resets_;
};

TEST(ScenarioRun, SteppedByHandGivesRunScenariosResult) {
  const Scenario s = Rendezvous({"seed=4"});
  const RunResult whole = RunScenario(s);
  ScenarioRun run(s);
  uint64_t ticks = 0;
  while (!run.Tick()) ++ticks;
  EXPECT_TRUE(run.stopped());
  EXPECT_EQ(run.world().tick(), ticks + 1);
  EXPECT_EQ(run.rows().size(), whole.rows.size());
  const RunResult stepped = run.Finish();
  EXPECT_EQ(stepped.state_hash, whole.state_hash);
  EXPECT_EQ(stepped.rows, whole.rows);
  EXPECT_EQ(stepped.stop_reason, whole.stop_reason);
  EXPECT_EQ(stepped.rounds, whole.rounds);
  // Tick after the stop does nothing
  const uint64_t hash = run.world().StateHash();
  EXPECT_TRUE(run.Tick());
  EXPECT_EQ(run.world().StateHash(), hash);
}

TEST(ScenarioRun, AnyThreadCountGivesTheSameBits) {
  // coverage (crowded, with avoidance) and a large rendezvous: decisions split among threads
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  Warnings warnings;
  const std::vector<Scenario> scenarios = {
      LoadScenarioFile(std::string(root) + "/scenarios/coverage_truncated_octahedron.yaml",
                       {"region.size=[40, 40, 40]", "vehicles.count=40", "stop.max_rounds=30"},
                       &warnings),
      Rendezvous({"vehicles.count=90", "stop.max_seconds=8"})};
  for (const Scenario& s : scenarios) {
    RunOptions one;
    const RunResult base = RunScenario(s, one);
    for (unsigned threads : {2u, 3u}) {
      RunOptions options;
      options.threads = threads;
      options.measured_threads = false;  // every tick on all of them
      const RunResult r = RunScenario(s, options);
      EXPECT_EQ(r.state_hash, base.state_hash) << s.name << " on " << threads << " threads";
      EXPECT_EQ(r.rows, base.rows) << s.name << " on " << threads << " threads";
    }
  }
}

TEST(ScenarioRun, FinishedEarlyIsStopped) {
  ScenarioRun run(Rendezvous({"seed=2"}));
  for (int i = 0; i < 10; ++i) ASSERT_FALSE(run.Tick());
  const RunResult r = run.Finish();
  EXPECT_EQ(r.stop_reason, "stopped");
  EXPECT_FALSE(r.success);
  EXPECT_THROW(run.Finish(), std::logic_error);
}

TEST(ScenarioRun, OverriddenAgentsDriveTheirVehiclesAndTheRestKeepTheAlgorithms) {
  int resets = 0;
  // every vehicle overridden: each holds still and is done, so the run ends on all_done at once
  {
    ScenarioRun run(Rendezvous({"seed=1"}), {},
                    [&](engine::VehicleId) { return std::make_unique<Hover>(&resets); });
    EXPECT_EQ(resets, static_cast<int>(run.world().config().vehicle_count));
    EXPECT_TRUE(run.Tick());
    EXPECT_EQ(run.stop_reason(), "all_done");
    for (const auto& v : run.world().snapshot().vehicles) EXPECT_EQ(v.speed_m_s, 0.0);
  }
  // vehicle 0 overridden only: the others fly the rendezvous, it never moves
  resets = 0;
  ScenarioRun run(Rendezvous({"seed=1", "stop.max_seconds=5"}), {},
                  [&](engine::VehicleId id) -> std::unique_ptr<controllers::Agent> {
                    if (id.value != 0) return nullptr;
                    return std::make_unique<Hover>(&resets);
                  });
  EXPECT_EQ(resets, 1);
  while (!run.Tick()) {
  }
  const auto& vehicles = run.world().snapshot().vehicles;
  EXPECT_EQ(vehicles[0].path_length_m, 0.0);
  EXPECT_GT(vehicles[1].path_length_m, 1.0);
}

}  // namespace
}  // namespace swarm3d::scenarios
