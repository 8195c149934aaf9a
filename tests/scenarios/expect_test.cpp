// The `expect:` block: what the loader accepts and refuses (file:line: key), and the verdicts
// CheckExpectations gives on hand-built trials, for every kind of expectation.
#include "scenarios/expect.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "scenarios/loader.h"

namespace swarm3d::scenarios {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// a small rendezvous scenario with an expect: block
std::string WithExpect(const std::string& block) {
  return "name: x\nvehicles: {count: 4}\nregion: {size: [40, 40, 40]}\nexpect:\n" + block;
}

ExpectSpec Load(const std::string& block) {
  return LoadScenarioString(WithExpect(block), "s.yaml", {}).expect;
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadScenarioString(text, "s.yaml", {});
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

TrialRecord Trial(uint64_t trial, controllers::Summary summary) {
  TrialRecord t;
  t.trial = trial;
  t.seed = 1;
  t.ok = true;
  t.summary = std::move(summary);
  return t;
}

// trials 0…n−1 whose `key` takes the values given, and success as given
std::vector<TrialRecord> Trials(const std::string& key, const std::vector<double>& values,
                                const std::vector<bool>& success = {}) {
  std::vector<TrialRecord> out;
  for (size_t i = 0; i < values.size(); ++i) {
    out.push_back(Trial(i, {{"success", success.empty() || success[i]}, {key, values[i]}}));
  }
  return out;
}

ExpectSpec Spec(Expectation e, uint64_t seeds = 1) {
  ExpectSpec spec;
  spec.seeds = seeds;
  spec.items.push_back(std::move(e));
  return spec;
}

Expectation Bound(const std::string& key, Expectation::Kind kind, double min, double max) {
  Expectation e;
  e.key = key;
  e.kind = kind;
  e.min = min;
  e.max = max;
  return e;
}

// loading

TEST(ExpectLoad, NoBlockMeansNothingToCheck) {
  const Scenario s = LoadScenarioString("name: x\n", "s.yaml", {});
  EXPECT_FALSE(s.expect.present());
  EXPECT_TRUE(s.expect.items.empty());
}

TEST(ExpectLoad, ReadsEveryKindWithItsLine) {
  const ExpectSpec spec = Load(
      "  seeds: 10\n"
      "  success: true\n"
      "  collisions: 0\n"
      "  stop_reason: finished\n"
      "  rounds: {max: 40, mean: {max: 30}, p90: {min: 1, max: 35}, sd: {max: 9}}\n"
      "  time_to_meet_s: {median: {max: 100}}\n"
      "  success_rate: {min: 0.9}\n");
  EXPECT_EQ(spec.seeds, 10u);
  ASSERT_EQ(spec.items.size(), 9u);
  EXPECT_EQ(spec.items[0].kind, Expectation::Kind::kEquals);
  EXPECT_EQ(spec.items[0].equals, controllers::SummaryValue(true));
  EXPECT_EQ(spec.items[0].line, 6);
  EXPECT_EQ(spec.items[1].equals, controllers::SummaryValue(int64_t{0}));
  EXPECT_EQ(spec.items[2].equals, controllers::SummaryValue(std::string("finished")));
  EXPECT_EQ(spec.items[3].kind, Expectation::Kind::kEachBound);
  EXPECT_EQ(spec.items[3].max, 40.0);
  EXPECT_EQ(spec.items[3].min, -kInf);
  EXPECT_EQ(spec.items[4].statistic, Expectation::Statistic::kMean);
  EXPECT_EQ(spec.items[5].statistic, Expectation::Statistic::kQuantile);
  EXPECT_DOUBLE_EQ(spec.items[5].quantile, 0.9);
  EXPECT_EQ(spec.items[5].min, 1.0);
  EXPECT_EQ(spec.items[6].statistic, Expectation::Statistic::kSd);
  EXPECT_EQ(spec.items[7].statistic, Expectation::Statistic::kMedian);
  EXPECT_EQ(spec.items[8].kind, Expectation::Kind::kSuccessRate);
  EXPECT_EQ(spec.items[8].min, 0.9);
  EXPECT_EQ(Load("  success: true\n").seeds, 1u);
}

TEST(ExpectLoad, AKeyTheAlgorithmDoesNotReportIsRefusedAtItsLine) {
  const std::string e = ErrorOf(WithExpect("  success: true\n  occupancy: {min: 1}\n"));
  EXPECT_EQ(e.rfind("s.yaml:6: expect.occupancy: not a summary key of algorithm 'rendezvous';", 0),
            0u)
      << e;
  EXPECT_NE(e.find("time_to_meet_s"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_NE(ErrorOf(WithExpect("  round: {max: 3}\n")).find("(did you mean 'rounds'?)"),
            std::string::npos);
}

TEST(ExpectLoad, RefusesMalformedExpectations) {
  const auto error = [](const std::string& block) { return ErrorOf(WithExpect(block)); };
  EXPECT_EQ(error("  collisions: zero\n"), "s.yaml:5: expect.collisions: expected a whole number (got zero)");
  EXPECT_EQ(error("  rounds: {min: 5, max: 2}\n"), "s.yaml:5: expect.rounds.max: must be >= min (5)");
  EXPECT_EQ(error("  rounds: {mean: 3}\n"),
            "s.yaml:5: expect.rounds.mean: expected a mapping of min and/or max, e.g. {max: 40} "
            "(got 3)");
  EXPECT_EQ(error("  rounds: {mean: {}}\n"), "s.yaml:5: expect.rounds.mean: needs min, max or both");
  EXPECT_EQ(error("  rounds: {}\n"), "s.yaml:5: expect.rounds: needs min, max, mean, median, sd or pNN");
  EXPECT_NE(error("  rounds: {p101: {max: 1}}\n").find("expect.rounds.p101: unknown key"),
            std::string::npos);
  EXPECT_NE(error("  rounds: {maxx: 3}\n").find("(did you mean 'max'?)"), std::string::npos);
  EXPECT_NE(error("  success: {max: 1}\n").find("expect.success: bounds and statistics take numbers"),
            std::string::npos);
  EXPECT_NE(error("  stop_reason: {min: 1}\n").find("this entry is text"), std::string::npos);
  EXPECT_NE(error("  wall_time_s: {max: 1}\n").find("expect.wall_time_s: is the machine's wall time"),
            std::string::npos);
  EXPECT_EQ(error("  seeds: 0\n"), "s.yaml:5: expect.seeds: must be in [1, 100000] (got 0)");
  EXPECT_EQ(error("  success_rate: {min: 1.5}\n"),
            "s.yaml:5: expect.success_rate: a share of trials is in [0, 1]");
  EXPECT_EQ(ErrorOf("name: x\nexpect: 3\n"),
            "s.yaml:2: expect: expected a mapping of summary keys to expectations (got 3)");
  EXPECT_EQ(ErrorOf("name: x\nexpect:\n  success: true\n  success: false\n"),
            "s.yaml:4: expect.success: duplicate key");
}

TEST(ExpectLoad, AListValuedKeyIsRefused) {
  const std::string e = ErrorOf(
      "name: x\nalgorithm: {name: grid_search}\nexpect:\n  first_detect_times_s: {max: 1}\n");
  EXPECT_EQ(e, "s.yaml:4: expect.first_detect_times_s: is a list of numbers; expectations take "
               "one value per run");
}

TEST(ExpectLoad, SetOverridesReachTheBlock) {
  const Scenario s = LoadScenarioString(WithExpect("  rounds: {max: 40}\n"), "s.yaml",
                                        {"expect.rounds.max=3", "expect.seeds=4"});
  ASSERT_EQ(s.expect.items.size(), 1u);
  EXPECT_EQ(s.expect.items[0].max, 3.0);
  EXPECT_EQ(s.expect.seeds, 4u);
}

// verdicts

TEST(ExpectCheck, EqualityNamesTheFirstFailingTrialAndHowManyFail) {
  Expectation e;
  e.key = "collisions";
  e.kind = Expectation::Kind::kEquals;
  e.equals = int64_t{0};
  std::vector<TrialRecord> trials;
  for (int64_t c : {0, 0, 2, 3}) trials.push_back(Trial(trials.size(), {{"collisions", c}}));
  ExpectOutcome o = CheckExpectations(Spec(e, 4), trials);
  EXPECT_FALSE(o.passed);
  ASSERT_EQ(o.results.size(), 1u);
  EXPECT_EQ(o.results[0].Text(), "collisions = 2 (expected 0) in trial 2, 2 of 4 trials fail");
  EXPECT_EQ(o.results[0].rerun_trial, 2u);

  trials.resize(2);
  o = CheckExpectations(Spec(e, 2), trials);
  EXPECT_TRUE(o.passed);
  EXPECT_EQ(o.results[0].Text(), "collisions = 0 (expected 0)");
  EXPECT_FALSE(o.results[0].rerun_trial);
}

TEST(ExpectCheck, EveryTrialWithinItsBoundsAndNeverCountsAsInfinite) {
  const Expectation e = Bound("rounds_to_full", Expectation::Kind::kEachBound, -kInf, 100);
  EXPECT_TRUE(CheckExpectations(Spec(e, 3), Trials("rounds_to_full", {40, 100, 70})).passed);
  const ExpectOutcome o = CheckExpectations(Spec(e, 3), Trials("rounds_to_full", {40, -1, 70}));
  EXPECT_FALSE(o.passed);
  EXPECT_EQ(o.results[0].Text(), "rounds_to_full = never (max 100) in trial 1, 1 of 3 trials fail");
  // one trial: no "in trial"
  const ExpectOutcome one =
      CheckExpectations(Spec(Bound("occupancy", Expectation::Kind::kEachBound, 1, kInf)),
                        Trials("occupancy", {0.97}));
  EXPECT_EQ(one.results[0].Text(), "occupancy = 0.97 (min 1)");
  EXPECT_EQ(one.results[0].rerun_trial, 0u);
  // a never passes a min
  EXPECT_TRUE(CheckExpectations(Spec(Bound("rounds_to_full", Expectation::Kind::kEachBound, 5,
                                           kInf)),
                                Trials("rounds_to_full", {-1}))
                  .passed);
}

TEST(ExpectCheck, StatisticsOverTheTrialsPointAtTheWorstTrial) {
  const std::vector<TrialRecord> trials = Trials("rounds", {10, 20, 30, 40, 100});
  Expectation mean = Bound("rounds", Expectation::Kind::kStatistic, -kInf, 40);
  mean.statistic = Expectation::Statistic::kMean;  // 40
  EXPECT_TRUE(CheckExpectations(Spec(mean, 5), trials).passed);
  mean.max = 39.9;
  ExpectOutcome o = CheckExpectations(Spec(mean, 5), trials);
  EXPECT_FALSE(o.passed);
  EXPECT_EQ(o.results[0].Text(), "rounds mean = 40 (max 39.9) over 5 trials");
  EXPECT_EQ(o.results[0].rerun_trial, 4u);  // the 100

  Expectation p90 = Bound("rounds", Expectation::Kind::kStatistic, -kInf, 75);
  p90.statistic = Expectation::Statistic::kQuantile;
  p90.quantile = 0.9;  // 40 + 0.6·60 = 76
  o = CheckExpectations(Spec(p90, 5), trials);
  EXPECT_FALSE(o.passed);
  EXPECT_EQ(o.results[0].figure, "rounds p90 = 76");

  Expectation median = Bound("rounds", Expectation::Kind::kStatistic, 31, kInf);
  median.statistic = Expectation::Statistic::kMedian;  // 30, below the min
  o = CheckExpectations(Spec(median, 5), trials);
  EXPECT_FALSE(o.passed);
  EXPECT_EQ(o.results[0].rerun_trial, 0u);  // the 10 pulls it lowest

  Expectation sd = Bound("rounds", Expectation::Kind::kStatistic, -kInf, 35.3);
  sd.statistic = Expectation::Statistic::kSd;  // sqrt((30² + 20² + 10² + 0 + 60²) / 4) = 35.36
  EXPECT_FALSE(CheckExpectations(Spec(sd, 5), trials).passed);
  sd.max = 35.4;
  EXPECT_TRUE(CheckExpectations(Spec(sd, 5), trials).passed);

  // one never makes the mean infinite, and the p50 of {40, 50, never} finite
  mean.max = 1e9;
  EXPECT_TRUE(CheckExpectations(Spec(mean, 3), Trials("rounds", {40, 50, -1})).passed);
  mean.key = "rounds_to_full";
  EXPECT_FALSE(CheckExpectations(Spec(mean, 3), Trials("rounds_to_full", {40, 50, -1})).passed);
  median.key = "rounds_to_full";
  median.min = -kInf;
  median.max = 50;
  EXPECT_TRUE(CheckExpectations(Spec(median, 3), Trials("rounds_to_full", {40, 50, -1})).passed);
}

TEST(ExpectCheck, SuccessRateCountsTheTrialsThatSucceed) {
  Expectation rate = Bound("success_rate", Expectation::Kind::kSuccessRate, 0.75, kInf);
  const auto trials = Trials("rounds", {1, 2, 3, 4}, {true, false, true, true});
  ExpectOutcome o = CheckExpectations(Spec(rate, 4), trials);
  EXPECT_TRUE(o.passed);
  EXPECT_EQ(o.results[0].Text(), "success_rate = 0.75 (min 0.75), 3 of 4 trials succeed");
  rate.min = 0.8;
  o = CheckExpectations(Spec(rate, 4), trials);
  EXPECT_FALSE(o.passed);
  EXPECT_EQ(o.results[0].rerun_trial, 1u);
}

TEST(ExpectCheck, ATrialThatThrewFailsTheCaseWithItsError) {
  Expectation e = Bound("rounds", Expectation::Kind::kEachBound, -kInf, 100);
  std::vector<TrialRecord> trials = Trials("rounds", {1, 2, 3});
  trials[1].ok = false;
  trials[1].error = "boom";
  const ExpectOutcome o = CheckExpectations(Spec(e, 3), trials);
  EXPECT_FALSE(o.passed);
  ASSERT_EQ(o.errors.size(), 1u);
  EXPECT_EQ(o.errors[0], "trial 1 (seed 1): boom");
  EXPECT_EQ(o.first_error_trial, 1u);
}

TEST(ExpectCheck, QuantilesInterpolateBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(Quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 1.0), 4.0);
  EXPECT_EQ(Quantile({1, kInf}, 0.75), kInf);
  EXPECT_DOUBLE_EQ(Quantile({7}, 0.9), 7.0);
}

TEST(ExpectCheck, ExpectedNumberReadsBoolsAsOneAndNeverAsInfinite) {
  const controllers::Summary s = {{"success", true}, {"rounds_to_full", int64_t{-1}},
                                  {"grid", std::string("cube")}, {"rounds", int64_t{-1}}};
  EXPECT_EQ(ExpectedNumber(s, "success"), 1.0);
  EXPECT_EQ(ExpectedNumber(s, "rounds_to_full"), kInf);
  EXPECT_EQ(ExpectedNumber(s, "rounds"), -1.0);
  EXPECT_TRUE(std::isnan(ExpectedNumber(s, "grid")));
  EXPECT_TRUE(std::isnan(ExpectedNumber(s, "missing")));
}

}  // namespace
}  // namespace swarm3d::scenarios
