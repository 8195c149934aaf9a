#include "scenarios/batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "scenarios/cli.h"

namespace swarm3d::scenarios {
namespace {

std::string RendezvousPath() {
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  if (root == nullptr) throw std::runtime_error("SWARM3D_SOURCE_DIR is not set (run via ctest)");
  return std::string(root) + "/scenarios/rendezvous.yaml";
}

// a small, quick rendezvous: 5 vehicles close together
BatchSpec SmallBatch(unsigned jobs) {
  BatchSpec spec;
  spec.path = RendezvousPath();
  spec.sets = {"vehicles.count=5", "vehicles.placement.box={min: [30, 30, 30], max: [60, 60, 60]}",
               "stop.max_seconds=60"};
  spec.variants = ExpandVariants({"comms.range=20,60"});
  spec.trials = 3;
  spec.jobs = jobs;
  return spec;
}

TEST(BatchTest, VariantsAreTheCartesianProductInOrder) {
  const auto v = ExpandVariants({"a.b=1,2", "c=[1, 2],x"});
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].label, "a.b=1 c=[1, 2]");
  EXPECT_EQ(v[1].label, "a.b=1 c=x");
  EXPECT_EQ(v[3].sets, (std::vector<std::string>{"a.b=2", "c=x"}));
  EXPECT_EQ(ExpandVariants({}).size(), 1u);
  EXPECT_TRUE(ExpandVariants({}).front().label.empty());
  EXPECT_THROW(ExpandVariants({"novalue"}), UsageError);
  EXPECT_THROW(ExpandVariants({"a=1,,2"}), UsageError);
  // one key varied twice would silently override itself
  EXPECT_THROW(ExpandVariants({"a=1,2", "b=3", "a=4"}), UsageError);
}

TEST(BatchTest, ResultsAreIdenticalForOneAndTwoJobs) {
  const BatchResult one = RunBatch(SmallBatch(1));
  const BatchResult two = RunBatch(SmallBatch(2));
  ASSERT_EQ(one.trials.size(), 6u);
  EXPECT_EQ(TrialsCsv(one), TrialsCsv(two));
  EXPECT_EQ(BatchSummaryJson(one, SummarizeBatch(one)), BatchSummaryJson(two, SummarizeBatch(two)));
  // trials differ from one another (each has its own streams) and are ordered variant-major
  EXPECT_EQ(one.trials[0].trial, 0u);
  EXPECT_EQ(one.trials[2].trial, 2u);
  EXPECT_EQ(one.trials[3].variant, 1u);
  EXPECT_NE(MetricOf(one.trials[0], "path_length_m"), MetricOf(one.trials[1], "path_length_m"));
}

TEST(BatchTest, StatisticsMatchTheTrials) {
  const BatchResult r = RunBatch(SmallBatch(2));
  const auto summaries = SummarizeBatch(r);
  ASSERT_EQ(summaries.size(), 2u);
  for (size_t v = 0; v < 2; ++v) {
    EXPECT_EQ(summaries[v].trials, 3u);
    EXPECT_EQ(summaries[v].failures, 0u);
    double sum = 0.0;
    for (const auto& t : r.trials) {
      if (t.variant == v) sum += MetricOf(t, "sim_time_s");
    }
    bool found = false;
    for (const auto& m : summaries[v].metrics) {
      if (m.metric != "sim_time_s") continue;
      found = true;
      EXPECT_EQ(m.stats.n, 3u);
      EXPECT_NEAR(m.stats.mean, sum / 3.0, 1e-9);
    }
    EXPECT_TRUE(found);
    for (const auto& m : summaries[v].metrics) EXPECT_NE(m.metric, "wall_time_s");
  }
}

TEST(BatchTest, AFailingTrialIsReportedNotDropped) {
  BatchSpec spec = SmallBatch(2);
  spec.variants = {Variant{}};
  spec.trials = 3;
  spec.run = [](const Scenario& s) {
    if (s.world.trial == 1) throw std::runtime_error("solver diverged");
    RunOptions options;
    options.allow_frames = false;
    return RunScenario(s, options);
  };
  const BatchResult r = RunBatch(spec);
  ASSERT_EQ(r.trials.size(), 3u);
  EXPECT_TRUE(r.trials[0].ok);
  EXPECT_FALSE(r.trials[1].ok);
  EXPECT_EQ(r.trials[1].error, "solver diverged");
  EXPECT_TRUE(r.trials[2].ok);
  const auto summary = SummarizeBatch(r).front();
  EXPECT_EQ(summary.failures, 1u);
  EXPECT_EQ(summary.trials, 3u);
  EXPECT_NE(TrialsCsv(r).find("1,1,0,solver diverged"), std::string::npos);
}

TEST(BatchTest, NeverSentinelsAreLeftOutOfStatistics) {
  EXPECT_TRUE(IsNeverSentinel("rounds_to_full", -1));
  EXPECT_TRUE(IsNeverSentinel("time_to_converge_s", -1));
  EXPECT_FALSE(IsNeverSentinel("rounds_to_full", 12));
  EXPECT_TRUE(IsNeverSentinel("spreading_steps", -1));  // never full: no steps to count
  EXPECT_TRUE(IsNeverSentinel("search_steps", -1));
  EXPECT_TRUE(IsNeverSentinel("consensus_rounds", -1));
  EXPECT_FALSE(IsNeverSentinel("spreading_steps", 0));
  EXPECT_FALSE(IsNeverSentinel("final_spread_m", -1));
  TrialRecord t;
  t.ok = true;
  t.summary = {{"time_to_meet_s", -1.0}, {"met", false}};
  EXPECT_TRUE(std::isnan(MetricOf(t, "time_to_meet_s")));
  EXPECT_EQ(MetricOf(t, "met"), 0.0);
}

}  // namespace
}  // namespace swarm3d::scenarios
