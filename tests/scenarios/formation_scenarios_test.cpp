// End to end through the World: each formation scenario converges in seeded trials, the
// anonymous ones end with one vehicle per slot, and a run is reproducible bit for bit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "controllers/formation_config.h"
#include "scenarios/loader.h"
#include "scenarios/runner.h"

namespace swarm3d::scenarios {
namespace {

std::string ScenarioPath(const std::string& name) {
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  return std::string(root ? root : ".") + "/scenarios/" + name + ".yaml";
}

const controllers::SummaryValue* Find(const controllers::Summary& s, const std::string& key) {
  for (const auto& [k, v] : s) {
    if (k == key) return &v;
  }
  return nullptr;
}

RunResult RunTrial(const std::string& name, uint64_t trial) {
  Warnings warnings;
  const Scenario scenario =
      LoadScenarioFile(ScenarioPath(name), {"trial=" + std::to_string(trial)}, &warnings);
  RunOptions options;
  options.allow_frames = false;
  return RunScenario(scenario, options);
}

void ExpectConverged(const std::string& name, bool anonymous) {
  for (uint64_t trial = 0; trial < 2; ++trial) {
    SCOPED_TRACE(name + " trial " + std::to_string(trial));
    const RunResult r = RunTrial(name, trial);
    EXPECT_TRUE(r.success);
    EXPECT_EQ(r.stop_reason, "finished");
    const auto* converged = Find(r.summary, "converged");
    ASSERT_NE(converged, nullptr);
    EXPECT_TRUE(std::get<bool>(*converged));
    EXPECT_LT(std::get<double>(*Find(r.summary, "max_error_m")), 1.0);
    EXPECT_LT(std::get<double>(*Find(r.summary, "final_heading_spread_rad")), 0.1);
    EXPECT_GT(std::get<double>(*Find(r.summary, "time_to_converge_s")), 0.0);
    if (anonymous) {
      const auto& perm = std::get<std::vector<double>>(*Find(r.summary, "permutation"));
      const std::vector<uint32_t> slots(perm.begin(), perm.end());
      EXPECT_TRUE(controllers::IsPermutation(slots, static_cast<uint32_t>(slots.size())));
      EXPECT_TRUE(std::get<bool>(*Find(r.summary, "valid_permutation")));
    }
    // a row every metrics_every = 10 rounds, not one per round
    EXPECT_LE(r.rows.size(), r.rounds / 10 + 1);
    EXPECT_GE(r.rows.size(), r.rounds / 10);
  }
}

TEST(FormationScenarios, EdgeSixConverges) { ExpectConverged("formation_edge_6", false); }
TEST(FormationScenarios, RandomSixConverges) { ExpectConverged("formation_random_6", false); }
TEST(FormationScenarios, TetrahedronFourConverges) {
  ExpectConverged("formation_tetrahedron_4", false);
}
TEST(FormationScenarios, ThreeDFiveConverges) { ExpectConverged("formation_3d_5", false); }
TEST(FormationScenarios, AnonymousSixEndsWithAPermutation) {
  ExpectConverged("formation_anonymous_6", true);
}
TEST(FormationScenarios, AnonymousFiveEndsWithAPermutation) {
  ExpectConverged("formation_anonymous_5", true);
}

TEST(FormationScenarios, SameTrialIsBitIdentical) {
  const RunResult a = RunTrial("formation_anonymous_5", 3);
  const RunResult b = RunTrial("formation_anonymous_5", 3);
  EXPECT_EQ(a.state_hash, b.state_hash);
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.rounds, b.rounds);
}

}  // namespace
}  // namespace swarm3d::scenarios
