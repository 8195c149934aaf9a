#include "scenarios/tune.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "scenarios/cli.h"

namespace swarm3d::scenarios {
namespace {

TuneSpec SmallTune(TuneMethod method) {
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  if (root == nullptr) throw std::runtime_error("SWARM3D_SOURCE_DIR is not set (run via ctest)");
  TuneSpec spec;
  spec.path = std::string(root) + "/scenarios/rendezvous.yaml";
  spec.sets = {"vehicles.count=4", "vehicles.placement.box={min: [20, 20, 20], max: [70, 70, 70]}",
               "comms.range=100", "stop.max_seconds=80"};
  // the obvious best gain: the faster the vehicles may fly, the sooner they meet
  spec.params = {ParseTuneParam("vehicles.v_max=1:5:3")};
  spec.objective = "sim_time_s";
  spec.trials = 2;
  spec.jobs = 2;
  spec.method = method;
  spec.budget = 8;
  return spec;
}

TEST(TuneTest, ParsesParamsAndMethods) {
  const TuneParam p = ParseTuneParam("algorithm.c0=9:30:4");
  EXPECT_EQ(p.key, "algorithm.c0");
  EXPECT_EQ(p.lo, 9.0);
  EXPECT_EQ(p.hi, 30.0);
  EXPECT_EQ(p.steps, 4);
  EXPECT_THROW(ParseTuneParam("x=3:1"), UsageError);
  EXPECT_THROW(ParseTuneParam("x=1"), UsageError);
  EXPECT_THROW(ParseTuneParam("x=1:2:1"), UsageError);
  EXPECT_EQ(ParseTuneMethod("nelder-mead"), TuneMethod::kNelderMead);
  EXPECT_THROW(ParseTuneMethod("annealing"), UsageError);
}

TEST(TuneTest, GridSweepRanksTheFastestSpeedFirst) {
  const TuneResult r = RunTune(SmallTune(TuneMethod::kGrid));
  ASSERT_EQ(r.candidates.size(), 3u);
  EXPECT_DOUBLE_EQ(r.candidates.front().values[0], 5.0);
  EXPECT_DOUBLE_EQ(r.candidates.back().values[0], 1.0);
  EXPECT_LT(r.candidates.front().objective.mean, r.candidates.back().objective.mean);
  const std::string csv = CandidatesCsv(SmallTune(TuneMethod::kGrid).params, r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "rank,vehicles.v_max,mean,sd,ci95_low,ci95_high,n,failures");
}

TEST(TuneTest, NelderMeadMovesTowardTheKnownOptimum) {
  const TuneResult r = RunTune(SmallTune(TuneMethod::kNelderMead));
  ASSERT_FALSE(r.candidates.empty());
  EXPECT_LE(r.candidates.size(), 8u);
  // started mid-range (3 m/s), it must find a clearly faster speed
  EXPECT_GT(r.candidates.front().values[0], 4.0);
}

TEST(TuneTest, UnknownObjectiveIsAUsageError) {
  TuneSpec spec = SmallTune(TuneMethod::kGrid);
  spec.objective = "no_such_metric";
  EXPECT_THROW(RunTune(spec), UsageError);
}

}  // namespace
}  // namespace swarm3d::scenarios
