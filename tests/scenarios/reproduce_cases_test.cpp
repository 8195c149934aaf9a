// The reproduce report's statistics (Welch's interval, the delta method's percentage) and the
// remarks under its tables, which must follow the measured rows rather than a template.
#include "scenarios/reproduce_cases.h"
#include "scenarios/reproduce_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace swarm3d::scenarios::reproduce {
namespace {

const Experiment& Find(const std::vector<Experiment>& all, const std::string& id) {
  for (const Experiment& x : all) {
    if (x.id == id) return x;
  }
  ADD_FAILURE() << "no experiment " << id;
  return all.front();
}

// a case whose trials gave these step counts (and seconds 3 s a step)
RowResult Measured(const Row& row, const std::string& key, const std::vector<double>& steps) {
  RowResult r;
  r.row = row;
  std::vector<double> seconds;
  for (double s : steps) seconds.push_back(3.0 * s);
  r.rounds = Summarize(steps);
  r.seconds = Summarize(seconds);
  r.summary.trials = steps.size();
  r.summary.successes = steps.size();
  std::vector<double> all;  // rounds to find all: the steps and 12 rounds of consensus
  for (double s : steps) all.push_back(s + 12.0);
  r.summary.metrics = {{key, r.rounds},
                       {"consensus_rounds", Summarize(std::vector<double>{12.0})},
                       {"rounds_to_find_all", Summarize(all)}};
  return r;
}

std::vector<double> Around(double mean, double spread, int n) {
  std::vector<double> xs;
  for (int i = 0; i < n; ++i) xs.push_back(mean + spread * ((i % 5) - 2));
  return xs;
}

TEST(ReproduceStatsTest, WelchIntervalMatchesTheTextbook) {
  // n = 10 each, means 20 and 18, sd 2 each: se = √0.8, df = 18, t = 2.1009
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) {
    a.push_back(i % 2 ? 22.0 : 18.0);
    b.push_back(i % 2 ? 20.0 : 16.0);
  }
  const Stats sa = Summarize(a), sb = Summarize(b);
  const Interval d = Difference(sa, sb);
  ASSERT_TRUE(d.ok);
  EXPECT_DOUBLE_EQ(d.mean, 2.0);
  const double half = 2.100922 * std::sqrt(sa.sd * sa.sd / 10 + sb.sd * sb.sd / 10);
  EXPECT_NEAR(d.high - d.mean, half, 1e-4);
  EXPECT_NEAR(d.mean - d.low, half, 1e-4);
  EXPECT_FALSE(Difference(Summarize(std::vector<double>{1.0}), sb).ok);
}

TEST(ReproduceStatsTest, PercentShorterIsExactWithoutSpread) {
  const Interval p = PercentShorter(Summarize(std::vector<double>{72, 72, 72}),
                                    Summarize(std::vector<double>{100, 100}));
  ASSERT_TRUE(p.ok);
  EXPECT_DOUBLE_EQ(p.mean, 28.0);
  EXPECT_DOUBLE_EQ(p.low, 28.0);
  EXPECT_DOUBLE_EQ(p.high, 28.0);
  // with spread the interval widens about the same mean, and more trials narrow it
  const Interval few = PercentShorter(Summarize(Around(72, 4, 10)), Summarize(Around(100, 4, 10)));
  const Interval many =
      PercentShorter(Summarize(Around(72, 4, 100)), Summarize(Around(100, 4, 100)));
  EXPECT_NEAR(few.mean, 28.0, 1e-9);
  EXPECT_LT(few.low, 28.0);
  EXPECT_GT(few.high, 28.0);
  EXPECT_LT(many.high - many.low, few.high - few.low);
}

TEST(ReproduceRemarkTest, GridSearchSaysWhetherTheIntervalExcludesZeroAndHoldsTheThesis) {
  const auto all = Experiments();
  const Experiment& x = Find(all, "grid_search");
  EXPECT_EQ(x.trials_scale, 2u);
  // TO 28 % shorter with little spread: excludes 0, holds 28
  const std::string clear = x.remark({Measured(x.rows[0], "search_steps", Around(72, 2, 100)),
                                      Measured(x.rows[1], "search_steps", Around(100, 2, 100))});
  EXPECT_NE(clear.find("28 % ["), std::string::npos) << clear;
  EXPECT_NE(clear.find("excludes 0"), std::string::npos) << clear;
  EXPECT_NE(clear.find("The thesis's 28 % is inside it"), std::string::npos) << clear;
  // the same means, wide spread and few trials: cannot tell them apart
  const std::string vague = x.remark({Measured(x.rows[0], "search_steps", Around(95, 40, 5)),
                                      Measured(x.rows[1], "search_steps", Around(100, 40, 5))});
  EXPECT_NE(vague.find("includes 0"), std::string::npos) << vague;
  // seconds over rounds to find all: 3·95 / (95 + 12)
  EXPECT_NE(vague.find("a TO round takes 2.66 s"), std::string::npos) << vague;
}

TEST(ReproduceRemarkTest, CoverageCountsTheThesisFiguresInsideOurIntervalsAndTheOrder) {
  const auto all = Experiments();
  const Experiment& x = Find(all, "coverage");
  ASSERT_EQ(x.rows.size(), 4u);  // TO 17, cube 28, HP 23, RD 22
  std::vector<RowResult> rows = {Measured(x.rows[0], "spreading_steps", Around(17, 1, 50)),
                                 Measured(x.rows[1], "spreading_steps", Around(60, 1, 50)),
                                 Measured(x.rows[2], "spreading_steps", Around(23, 1, 50)),
                                 Measured(x.rows[3], "spreading_steps", Around(40, 1, 50))};
  const std::string text = x.remark(rows);
  EXPECT_NE(text.find("for 2 of 4 cases"), std::string::npos) << text;
  EXPECT_NE(text.find("cube 2.1× the thesis's 28"), std::string::npos) << text;
  EXPECT_NE(text.find("the thesis has truncated octahedron < rhombic dodecahedron < hexagonal "
                      "prism < cube"),
            std::string::npos)
      << text;
  // in the thesis's order, the remark says so
  rows[3] = Measured(x.rows[3], "spreading_steps", Around(22, 1, 50));
  rows[2] = Measured(x.rows[2], "spreading_steps", Around(25, 1, 50));
  EXPECT_NE(x.remark(rows).find(", the thesis's order."), std::string::npos) << x.remark(rows);
}

TEST(ReproduceRemarkTest, GradientCoverageJudgesTheStepGoalForTheTruncatedOctahedron) {
  const auto all = Experiments();
  const Experiment& x = Find(all, "coverage_gradient");
  ASSERT_EQ(x.rows.size(), 6u);  // four grids, TO without spare vehicles, TO under loss
  std::vector<RowResult> rows;
  for (const Row& row : x.rows) rows.push_back(Measured(row, "spreading_steps", Around(20, 1, 20)));
  EXPECT_NE(x.remark(rows).find("is met"), std::string::npos);
  rows[0] = Measured(x.rows[0], "spreading_steps", Around(40, 1, 20));
  EXPECT_NE(x.remark(rows).find("is missed"), std::string::npos);
  EXPECT_NE(x.remark(rows).find("30 % loss: full in 20/20"), std::string::npos) << x.remark(rows);
  EXPECT_NE(x.remark(rows).find("100 vehicles for 100 vertices: full in 20/20"), std::string::npos)
      << x.remark(rows);
}

TEST(ReproduceRemarkTest, LevyReadingsCompareEachReadingWithItsMethodsScenarioReading) {
  const auto all = Experiments();
  const Experiment& x = Find(all, "levy_readings");
  ASSERT_EQ(x.rows.size(), 11u);
  // the scenarios' reading first in each family, with nothing overridden
  EXPECT_TRUE(x.rows[0].sets.empty());
  EXPECT_TRUE(x.rows[6].sets.empty());
  EXPECT_TRUE(x.rows[8].sets.empty());
  std::vector<RowResult> rows;
  for (const Row& row : x.rows) rows.push_back(Measured(row, "search_steps", Around(200, 1, 50)));
  rows[2] = Measured(x.rows[2], "search_steps", Around(150, 1, 50));   // along path: 50 fewer
  rows[9] = Measured(x.rows[9], "search_steps", Around(1250, 1, 50));  // l_min 1 m
  const std::string text = x.remark(rows);
  EXPECT_NE(text.find("grid Lévy: along path, prefers unvisited -50 steps ["), std::string::npos)
      << text;
  EXPECT_NE(text.find("grid Lévy: α 1.2 +0 steps"), std::string::npos) << text;
  EXPECT_NE(text.find("Lévy: l_min 1 m comes nearest the thesis's 1300 steps, at 1250"),
            std::string::npos)
      << text;
  // a reading no different from its base is said to be not told apart
  EXPECT_NE(text.find("grid normal: any vertex +0 steps [-0.567, 0.567], not told apart"),
            std::string::npos)
      << text;
}

TEST(ReproduceRemarkTest, KeptRemarkCountsWhatEveryTrialOfTheTableKept) {
  const Row row{"case", "x.yaml"};
  RowResult a = Measured(row, "search_steps", Around(20, 1, 50));
  RowResult b = Measured(row, "search_steps", Around(30, 1, 50));
  a.closest_gap_m = 0.31;
  b.closest_gap_m = 0.165;
  b.contacts = 1;
  b.timeout_trials = 2;
  a.grid_trials = b.grid_trials = 50;
  a.grids_agreed = 50;
  b.grids_agreed = 49;
  const std::string text = KeptRemark({a, b});
  EXPECT_EQ(text,
            "Over the table's 100 trials the vehicles made 1 contact (the closest surfaces came "
            "0.165 m apart), and 2 trials had a round end by its timeout. 99 of 100 searches "
            "ended with every vehicle on one agreed grid (`grids_agreed`).")
      << text;
  // a table without searches says nothing of grids
  a.grid_trials = b.grid_trials = 0;
  EXPECT_EQ(KeptRemark({a, b}).find("grid"), std::string::npos);
}

}  // namespace
}  // namespace swarm3d::scenarios::reproduce
