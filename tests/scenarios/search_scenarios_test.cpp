// End to end through the World: every search scenario of thesis ch. 3–5 finds all its targets
// within its round cap and stops rightly, a failed vehicle's share is still searched, and a run
// is reproducible bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/loader.h"
#include "scenarios/runner.h"

namespace swarm3d::scenarios {
namespace {

std::string ScenarioPath(const std::string& name) {
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  return std::string(root ? root : ".") + "/scenarios/" + name + ".yaml";
}

const controllers::SummaryValue& Get(const controllers::Summary& s, const std::string& key) {
  for (const auto& [k, v] : s) {
    if (k == key) return v;
  }
  throw std::runtime_error("summary has no " + key);
}

struct Trial {
  Scenario scenario;
  RunResult result;
};

Trial RunTrial(const std::string& name, uint64_t trial, std::vector<std::string> sets = {}) {
  sets.push_back("trial=" + std::to_string(trial));
  Warnings warnings;
  Trial t{LoadScenarioFile(ScenarioPath(name), sets, &warnings), {}};
  RunOptions options;
  options.allow_frames = false;
  t.result = RunScenario(t.scenario, options);
  return t;
}

// every target found, the run stopped by the agents' own rule, and rightly
void ExpectFindsAll(const std::string& name, uint64_t trial, std::vector<std::string> sets = {}) {
  SCOPED_TRACE(name + " trial " + std::to_string(trial));
  const Trial t = RunTrial(name, trial, sets);
  const RunResult& r = t.result;
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.stop_reason, "finished");
  EXPECT_LE(r.rounds, t.scenario.stop.max_rounds);
  const auto total = std::get<int64_t>(Get(r.summary, "targets_total"));
  EXPECT_GT(total, 0);
  EXPECT_EQ(std::get<int64_t>(Get(r.summary, "targets_found")), total);
  EXPECT_TRUE(std::get<bool>(Get(r.summary, "stop_correct")));
  EXPECT_GT(std::get<int64_t>(Get(r.summary, "rounds_to_stop")), 0);
  EXPECT_GE(std::get<int64_t>(Get(r.summary, "rounds_to_stop")),
            std::get<int64_t>(Get(r.summary, "rounds_to_find_all")));
  for (double t_s : std::get<std::vector<double>>(Get(r.summary, "first_detect_times_s"))) {
    EXPECT_GE(t_s, 0.0);
  }
}

// the ch. 3 scenarios are smaller: two trials each; the Lévy ones one each (CI-sized)
TEST(SearchScenarios, TruncatedOctahedronFindsAll) {
  for (uint64_t trial : {0, 1}) ExpectFindsAll("search_truncated_octahedron", trial);
}
TEST(SearchScenarios, CubeFindsAll) {
  for (uint64_t trial : {0, 1}) ExpectFindsAll("search_cube", trial);
}
// trials where vehicles once touched under earlier avoidance laws: search_cube trial 36 (a
// vehicle diving to a goal at a wall's clearance reached the wall, when the wall law let it close
// at √(2·½a_max·room) whatever its heading) and search_failure trial 44 (two vehicles passing
// vertically beside two walls met, each taking the right of its own path)
TEST(SearchScenarios, TrialsThatOnceTouchedTouchNothing) {
  for (const auto& [name, trial] :
       std::vector<std::pair<std::string, uint64_t>>{{"search_cube", 36}, {"search_failure", 44}}) {
    SCOPED_TRACE(name + " trial " + std::to_string(trial));
    const Trial t = RunTrial(name, trial);
    EXPECT_TRUE(t.result.success);
    EXPECT_EQ(std::get<int64_t>(Get(t.result.summary, "collisions")), 0);
    EXPECT_EQ(std::get<int64_t>(Get(t.result.summary, "wall_contacts")), 0);
  }
}
TEST(SearchScenarios, CommRangeVariantsFindAll) {
  for (const char* range : {"comms.range=20", "comms.range=60", "comms.range=180"}) {
    ExpectFindsAll("search_comm_range", 0, {range});
  }
}
TEST(SearchScenarios, FailureFindsAll) { ExpectFindsAll("search_failure", 0); }
TEST(SearchScenarios, LevyClusteredFindsAll) { ExpectFindsAll("levy_clustered", 0); }
TEST(SearchScenarios, LevySparseFindsAll) { ExpectFindsAll("levy_sparse", 0); }
TEST(SearchScenarios, LevyCompareMethodsFindAll) {
  for (const char* m : {"grid_levy", "levy", "grid_normal", "neighbouring"}) {
    ExpectFindsAll(std::string("levy_compare_") + m, 1);
  }
}
TEST(SearchScenarios, ContinuousLevyHasNoConsensusSoEveryRoundIsASearchStep) {
  const RunResult& r = RunTrial("levy_compare_levy", 1).result;
  ASSERT_TRUE(r.success);
  EXPECT_EQ(std::get<int64_t>(Get(r.summary, "consensus_rounds")), 0);
  const int64_t find_all = std::get<int64_t>(Get(r.summary, "rounds_to_find_all"));
  EXPECT_GT(find_all, 0);
  EXPECT_EQ(std::get<int64_t>(Get(r.summary, "search_steps")), find_all);
}

TEST(SearchScenarios, MovingTargetsFindAll) { ExpectFindsAll("moving_targets", 0); }
TEST(SearchScenarios, MovingFailureFindsAll) { ExpectFindsAll("moving_failure", 0); }

TEST(SearchScenarios, FailedVehiclesShareIsStillSearched) {
  // with the unknown-count rule the live agents stop only once their maps hold every vertex,
  // those the failed vehicle would have searched included
  const Trial t = RunTrial("search_failure", 0, {"algorithm.stop_rule=unknown_count"});
  const RunResult& r = t.result;
  EXPECT_EQ(r.stop_reason, "finished");
  EXPECT_TRUE(r.success);
  // vehicle 2 failed: five are live at the end
  const auto live = std::find(r.columns.begin(), r.columns.end(), "live") - r.columns.begin();
  ASSERT_FALSE(r.rows.empty());
  EXPECT_EQ(r.rows.back()[static_cast<size_t>(live)], 5.0);
  EXPECT_EQ(std::get<int64_t>(Get(r.summary, "targets_found")), 3);
  EXPECT_TRUE(std::get<bool>(Get(r.summary, "stop_correct")));
  EXPECT_EQ(std::get<std::string>(Get(r.summary, "stop_rule")), "unknown_count");
}

TEST(SearchScenarios, SameTrialIsBitIdentical) {
  const RunResult a = RunTrial("levy_clustered", 2).result;
  const RunResult b = RunTrial("levy_clustered", 2).result;
  EXPECT_EQ(a.state_hash, b.state_hash);
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.rounds, b.rounds);
}

}  // namespace
}  // namespace swarm3d::scenarios
