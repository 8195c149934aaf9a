// Lévy search agents driven by hand-built observations: step lengths follow the power law
// (Kolmogorov–Smirnov against its CDF), directions are uniform on the sphere, steps stay in the
// region and on its vertex set, the stop rule is the agent's own, and the neighbouring method is
// the ch. 3 grid search agent.
#include "controllers/levy_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <vector>

namespace swarm3d::controllers {
namespace {

using engine::Box;
using engine::Vec3;

constexpr double kSensingM = 10.0;

AgentContext Context(const Box& region, uint64_t seed = 5) {
  AgentContext context;
  context.region = region;
  context.sensing_range_m = kSensingM;
  context.comm_range_m = 30.0;
  context.seed = seed;
  return context;
}

SearchConfig Config(bool use_grid) {
  SearchConfig config;
  config.use_grid = use_grid;
  config.share_visited = false;
  config.agreement_rounds = 0;
  config.targets_total = 1;
  return config;
}

/// Runs n rounds, teleporting the agent to its goal each time; returns the goals in order.
std::vector<Vec3> Goals(SearchAgent& agent, const Vec3& start_m, int n) {
  std::vector<Vec3> goals;
  Vec3 position_m = start_m;
  for (int k = 0; k < n; ++k) {
    Observation o;
    o.round = static_cast<uint64_t>(k);
    o.round_start = true;
    o.self.pose.position_m = position_m;
    agent.Step(o);
    goals.push_back(agent.goal_m());
    position_m = agent.goal_m();
  }
  return goals;
}

/// Kolmogorov–Smirnov distance of a sample from a CDF.
template <typename Cdf>
double KsDistance(std::vector<double> sample, Cdf cdf) {
  std::sort(sample.begin(), sample.end());
  const double n = static_cast<double>(sample.size());
  double d = 0.0;
  for (size_t i = 0; i < sample.size(); ++i) {
    const double f = cdf(sample[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

TEST(LevySearchAgentTest, StepLengthsFollowThePowerLaw) {
  // a region so large that rejected steps are vanishingly rare (P(l > 1e6) = 1e-6 at α = 2)
  const Box huge{{-1e6, -1e6, -1e6}, {1e6, 1e6, 1e6}};
  constexpr int kSteps = 2000;
  // D > 1.95/√n has probability 0.001 under the law
  const double critical = 1.95 / std::sqrt(static_cast<double>(kSteps));
  for (const double alpha : {1.5, 2.0, 3.0}) {
    LevyStepParams step;
    step.alpha = alpha;
    step.l_min_m = 2.0;
    LevySearchAgent agent(Config(false), LevyMethod::kLevy, step);
    agent.Reset(Context(huge));
    const auto goals = Goals(agent, {0, 0, 0}, kSteps + 1);
    std::vector<double> lengths;
    for (size_t k = 1; k < goals.size(); ++k) lengths.push_back(Distance(goals[k], goals[k - 1]));
    // F(l) = 1 − (l / l_min)^(1 − α) for l ≥ l_min
    const double d = KsDistance(lengths, [&](double l) {
      return l < step.l_min_m ? 0.0 : 1.0 - std::pow(l / step.l_min_m, 1.0 - alpha);
    });
    EXPECT_LT(d, critical) << "alpha " << alpha;
    // an exponent 0.5 off is clearly rejected, so the test can tell laws apart
    const double wrong = KsDistance(lengths, [&](double l) {
      return l < step.l_min_m ? 0.0 : 1.0 - std::pow(l / step.l_min_m, 1.0 - (alpha + 0.5));
    });
    EXPECT_GT(wrong, critical) << "alpha " << alpha;
  }
}

TEST(LevySearchAgentTest, DirectionsAreUniformOnTheSphere) {
  const Box huge{{-1e6, -1e6, -1e6}, {1e6, 1e6, 1e6}};
  LevySearchAgent agent(Config(false), LevyMethod::kLevy, LevyStepParams{});
  agent.Reset(Context(huge));
  constexpr int kSteps = 4000;
  const auto goals = Goals(agent, {0, 0, 0}, kSteps + 1);
  double mean[3] = {0, 0, 0};
  double second[3][3] = {};
  for (size_t k = 1; k < goals.size(); ++k) {
    const Vec3 u = Normalized(goals[k] - goals[k - 1]);
    for (int a = 0; a < 3; ++a) {
      mean[a] += u[a] / kSteps;
      for (int b = 0; b < 3; ++b) second[a][b] += u[a] * u[b] / kSteps;
    }
  }
  // uniform on the sphere: E[u] = 0 (sd 0.009 here), E[u uᵀ] = I/3 (sd ≤ 0.005 here)
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(mean[a], 0.0, 0.04);
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(second[a][b], a == b ? 1.0 / 3.0 : 0.0, 0.025);
  }
}

TEST(LevySearchAgentTest, StepsStayInTheRegionAndOnItsVertices) {
  const Box region{{0, 0, 0}, {50, 40, 30}};
  for (const LevyMethod method :
       {LevyMethod::kGridLevy, LevyMethod::kLevy, LevyMethod::kGridNormal}) {
    const bool grid = method != LevyMethod::kLevy;
    LevyStepParams step;
    step.l_min_m = 5.0;
    LevySearchAgent agent(Config(grid), method, step);
    agent.Reset(Context(region));
    const auto goals = Goals(agent, {25, 20, 15}, 400);
    const auto keys = agent.region_keys();
    const std::set<uint64_t> vertices(keys.begin(), keys.end());
    size_t moved = 0;
    for (size_t k = 0; k < goals.size(); ++k) {
      EXPECT_TRUE(region.Contains(goals[k])) << "step " << k;
      if (grid) {
        EXPECT_EQ(vertices.count(VertexKey(agent.lattice().Nearest(goals[k]))), 1u);
      }
      if (k > 0 && !(goals[k] == goals[k - 1])) ++moved;
    }
    // a step that does not move is redrawn: every round (after the first) moves
    EXPECT_EQ(moved, goals.size() - 1) << static_cast<int>(method);
    EXPECT_GT(agent.redraws(), 0u);
  }
}

TEST(LevySearchAgentTest, PreferringUnvisitedVerticesVisitsMoreOfThemInTheSameSteps) {
  // the reading of law1 as "randomly move to visit unvisited vertices": a step landing on a
  // vertex the agent knows visited is redrawn, so the same number of steps covers more vertices
  const Box region{{0, 0, 0}, {60, 60, 40}};
  size_t covered[2] = {0, 0};
  for (const bool prefer : {false, true}) {
    LevyStepParams step;
    step.l_min_m = 5.0;
    step.prefer_unvisited = prefer;
    LevySearchAgent agent(Config(true), LevyMethod::kGridLevy, step);
    agent.Reset(Context(region, 11));
    const auto goals = Goals(agent, {30, 30, 20}, 60);
    covered[prefer] = agent.visited_count();
    EXPECT_EQ(agent.visited_redraws() > 0, prefer);
    for (size_t k = 1; k < goals.size(); ++k) EXPECT_FALSE(goals[k] == goals[k - 1]);
  }
  EXPECT_GT(covered[1], covered[0] + 5) << covered[0] << " vs " << covered[1];
}

TEST(LevySearchAgentTest, StopsWhenItKnowsEveryTarget) {
  SearchConfig config = Config(true);
  config.targets_total = 2;
  LevySearchAgent agent(config, LevyMethod::kGridLevy, LevyStepParams{});
  agent.Reset(Context(Box{{0, 0, 0}, {60, 60, 60}}));
  Observation o;
  o.round_start = true;
  o.self.pose.position_m = {30, 30, 30};
  EXPECT_FALSE(agent.Step(o).done);
  const TargetSighting seen[] = {{TargetId{1}, {32, 30, 30}}};
  o.round = 1;
  o.round_start = false;
  o.sightings = seen;
  EXPECT_FALSE(agent.Step(o).done);
  // the other target arrives in a neighbour's broadcast (law2 on merged knowledge), from a
  // neighbour on the same grid
  auto message = std::make_shared<SearchMessage>();
  message->grid_seed_m = {30, 30, 30};
  message->grid_fixed = true;
  message->targets.push_back({TargetId{0}, {3, 3, 3}});
  const Message inbox[] = {{VehicleId{2}, message}};
  o.round = 2;
  o.round_start = true;
  o.sightings = {};
  o.inbox = inbox;
  const Decision d = agent.Step(o);
  EXPECT_TRUE(d.done);
  const auto* sent = dynamic_cast<const SearchMessage*>(d.broadcast.get());
  ASSERT_NE(sent, nullptr);
  EXPECT_EQ(sent->targets.size(), 2u);
}

TEST(LevySearchAlgorithmTest, NeighbouringMethodIsTheGridSearchAgent) {
  const AlgorithmInfo info = LevySearchAlgorithmInfo();
  RunContext run;
  run.targets_total = 3;
  for (const char* method : {"grid_levy", "levy", "grid_normal", "neighbouring"}) {
    ParamSet params = DefaultParams(info.params);
    params.Set("method", std::string(method));
    auto algorithm = info.make(params, run);
    auto agent = algorithm->MakeAgent(VehicleId{0});
    const bool neighbouring = std::string(method) == "neighbouring";
    EXPECT_EQ(dynamic_cast<GridSearchAgent*>(agent.get()) != nullptr, neighbouring) << method;
    EXPECT_EQ(dynamic_cast<LevySearchAgent*>(agent.get()) != nullptr, !neighbouring) << method;
    std::string named;
    for (const auto& [key, value] : algorithm->Summarize()) {
      if (key == "method") named = std::get<std::string>(value);
    }
    EXPECT_EQ(named, method);
  }
  ParamSet bad = DefaultParams(info.params);
  bad.Set("method", std::string("spiral"));
  EXPECT_THROW(info.make(bad, run), ParamError);
}

}  // namespace
}  // namespace swarm3d::controllers
