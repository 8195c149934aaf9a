// Coverage agents with hand-built observations and an ideal round harness (vehicles jump to
// their goals, messages reach everyone within R_c one round later), then the evaluator.
#include "controllers/coverage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "engine/rng.h"
#include "scenarios/loader.h"
#include "scenarios/runner.h"
#include "tests/controllers/spread_harness.h"

namespace swarm3d::controllers {
namespace {

using engine::Box;
using engine::Vec3;
using testing_spread::Context;
using testing_spread::Harness;
using testing_spread::kSpreadRegion;
using testing_spread::RegionTargets;
using testing_spread::Spread;
using testing_spread::SpreadOutcome;
using testing_spread::SpreadVertices;

TEST(CoverageTest, ConsensusRoundAveragesSeedsAndMovesToTheNearestVertex) {
  const Box region{{0, 0, 0}, {100, 100, 100}};
  SpreadAgent agent(SpreadParams{}, RegionTargets(VertexSet::kInside));
  agent.Reset(Context(0, 3, region, 10.0, 40.0, 1));
  std::vector<Message> inbox;
  for (const Vec3& s : {Vec3{30, 30, 30}, Vec3{60, 30, 30}}) {
    auto m = std::make_shared<SpreadMessage>();
    m->seed_m = s;
    inbox.push_back({VehicleId{1}, m});
  }
  Observation o;
  o.round_start = true;
  o.self.pose.position_m = {30, 60, 30};
  o.inbox = inbox;
  const Decision d = agent.Step(o);
  // eq. cons1: (own + Σ neighbours) / (1 + |N|)
  EXPECT_NEAR(agent.seed_m().x, 40.0, 1e-12);
  EXPECT_NEAR(agent.seed_m().y, 40.0, 1e-12);
  EXPECT_NEAR(agent.seed_m().z, 30.0, 1e-12);
  // eq. cons2: p_i(K+1) = C[q_i(K)](p_i(K)), the vertex of V̂ nearest it on the grid of the
  // seed the round started with: in round 0 its own position, so it is on that vertex already
  EXPECT_EQ(agent.vertex(), (VertexIndex{0, 0, 0}));
  EXPECT_TRUE(d.at_goal);
  const auto* msg = dynamic_cast<const SpreadMessage*>(d.broadcast.get());
  ASSERT_NE(msg, nullptr);
  EXPECT_EQ(msg->stage, SpreadStage::kConsensus);
  EXPECT_EQ(msg->vertex, VertexKey(agent.vertex()));
  // the next round snaps to the grid of q_i(1) = (40, 40, 30), and averages on
  const Decision next = agent.Step(o);
  const Lattice lattice(GridKind::kTruncatedOctahedron, 10.0, GridFrame{{40, 40, 30}});
  EXPECT_EQ(agent.vertex(), lattice.Nearest({30, 60, 30}));
  EXPECT_EQ(agent.base_m(), lattice.Position(agent.vertex()));
  EXPECT_NEAR(agent.seed_m().x, (40.0 + 30.0 + 60.0) / 3.0, 1e-12);
  EXPECT_FALSE(next.at_goal);  // it has to fly there
}

TEST(CoverageTest, ConsensusSnapsToTheNearestVertexOfTheTargetSet) {
  // eq. cons2 snaps to V̂ = V ∩ M: a vehicle beyond the region's corner goes to the nearest
  // vertex inside, not to the grid's nearest vertex outside
  const Box region{{0, 0, 0}, {60, 60, 60}};
  SpreadAgent agent(SpreadParams{}, RegionTargets(VertexSet::kInside));
  agent.Reset(Context(0, 1, region, 10.0, 40.0, 1));
  Observation o;
  o.round_start = true;
  o.self.pose.position_m = {30, 30, 30};
  agent.Step(o);  // the seed: its own position
  o.self.pose.position_m = {59.9, 59.9, 30.0};
  agent.Step(o);
  const Lattice lattice(GridKind::kTruncatedOctahedron, 10.0, GridFrame{{30, 30, 30}});
  const VertexIndex outside = lattice.Nearest({59.9, 59.9, 30.0});
  ASSERT_FALSE(region.Contains(lattice.Position(outside)));
  EXPECT_TRUE(region.Contains(lattice.Position(agent.vertex())));
  double best = 1e9;
  for (const VertexIndex& v : lattice.VerticesIn(region, VertexSet::kInside)) {
    best = std::min(best, Distance(lattice.Position(v), Vec3{59.9, 59.9, 30.0}));
  }
  EXPECT_DOUBLE_EQ(Distance(lattice.Position(agent.vertex()), Vec3{59.9, 59.9, 30.0}), best);
}

TEST(CoverageTest, ConsensusReachesAgreementOnAConnectedGraph) {
  const Box region{{0, 0, 0}, {60, 60, 60}};
  SpreadParams params;
  Harness h(params, RegionTargets(VertexSet::kInside), 30, region, 10.0, 40.0, 3);
  for (int r = 0; r < 200 && !h.AllSpreading(); ++r) h.Round();
  ASSERT_TRUE(h.AllSpreading()) << "rounds " << h.round;
  // every agent on a vertex of one common grid, up to the agreement tolerance
  const Lattice common = h.agents[0]->CurrentLattice();
  for (size_t i = 0; i < h.agents.size(); ++i) {
    EXPECT_LE(Distance(h.agents[i]->seed_m(), h.agents[0]->seed_m()),
              3 * params.agreement_tolerance_m);
    const Vec3 p = h.positions[i];
    EXPECT_LE(Distance(common.Position(common.Nearest(p)), p), 3 * params.agreement_tolerance_m);
  }
}

TEST(CoverageTest, ExclusiveSpreadingFillsEveryVertexOneNewcomerAtATime) {
  // as many vehicles as vertices: every trial ends full with no vertex shared, a vertex never
  // takes two newcomers in a round, occupancy never drops
  const uint32_t n = SpreadVertices();
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const SpreadOutcome o = Spread(SpreadRule::kExclusive, n, seed, 600);
    EXPECT_TRUE(o.full) << "seed " << seed << " occupied " << o.occupied << "/" << o.vertices;
    EXPECT_LE(o.max_newcomers, 1) << "seed " << seed;
    EXPECT_FALSE(o.occupancy_dropped) << "seed " << seed;
    EXPECT_EQ(o.vertices, n) << "seed " << seed;
    EXPECT_EQ(o.shared_vertices, 0u) << "seed " << seed;
    EXPECT_EQ(o.on_target, n) << "seed " << seed;
  }
}

TEST(CoverageTest, ExclusiveEntryHoldsWhenClaimantsNeedARelay) {
  // R_c = 32 m < twice the 17.9 m neighbour distance: rival claimants may not hear each other,
  // so entries wait for relays; still never two newcomers in a round, and the region fills
  const uint32_t n = SpreadVertices();
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const SpreadOutcome o = Spread(SpreadRule::kExclusive, n, seed, 800, 32.0);
    EXPECT_LE(o.max_newcomers, 1) << "seed " << seed;
    EXPECT_FALSE(o.occupancy_dropped) << "seed " << seed;
    EXPECT_TRUE(o.full) << "seed " << seed << " occupied " << o.occupied << "/" << o.vertices;
  }
}

TEST(CoverageTest, LiteralRuleLetsSeveralEnterOneVertex) {
  int max_newcomers = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    max_newcomers = std::max(
        max_newcomers, Spread(SpreadRule::kLiteral, SpreadVertices(), seed, 60).max_newcomers);
  }
  EXPECT_GE(max_newcomers, 2);
}

TEST(CoverageTest, TooFewVehiclesNeverFill) {
  const SpreadOutcome o = Spread(SpreadRule::kExclusive, 20, 5, 300);
  EXPECT_FALSE(o.full);
  EXPECT_GT(o.vertices, 20u);
  EXPECT_LE(o.occupied, 20u);
  EXPECT_GE(o.occupied, 15u);  // nearly every vehicle ends up holding a vertex of its own
}

TEST(CoverageTest, EvaluatorCountsAVehicleAtTheWallPointOfACoveringVertexFarBeyondIt) {
  // a covering vertex up to R_s below the floor is flown to at the floor, where the lattice's
  // nearest vertex is another one; and a vehicle on a station √2 spacings off its vertex holds it
  RunContext run;
  run.world.region = Box{{0, 0, 0}, {50, 50, 40}};
  run.world.sensing.range_m = 10.0;
  run.world.comms.range_m = 40.0;
  SpreadParams params;
  params.set = VertexSet::kCovering;
  params.agreement_rounds = 1;
  CoverageAlgorithm algorithm(params, RegionTargets(VertexSet::kCovering), run);
  const Vec3 seed{25, 25, 9.55};  // a vertex 8.3 m below the floor, the next 9.5 m above it
  auto agent = std::make_unique<SpreadAgent>(params, RegionTargets(VertexSet::kCovering));
  agent->Reset(Context(0, 1, run.world.region, 10.0, 40.0, 1));
  Observation o;
  o.round_start = true;
  o.self.pose.position_m = seed;
  agent->Step(o);
  std::vector<Agent*> agents = {agent.get()};
  const Lattice lattice(GridKind::kTruncatedOctahedron, 10.0, GridFrame{seed});
  const auto targets = lattice.VerticesIn(run.world.region, VertexSet::kCovering);
  const double clearance_m = run.world.profile.radius_m + kCoverageWallClearance_m;
  // the covering vertex farthest below the floor whose floor point ranks another vertex nearest
  VertexIndex deep;
  double depth = 0.0;
  for (const VertexIndex& v : targets) {
    const Vec3 p = run.world.region.Clamp(lattice.Position(v), clearance_m);
    if (lattice.Position(v).z < -depth && !(lattice.Nearest(p) == v)) {
      depth = -lattice.Position(v).z;
      deep = v;
    }
  }
  ASSERT_GT(depth, 5.0);
  engine::Snapshot snap;
  snap.region = run.world.region;
  snap.sensing_range_m = 10.0;
  snap.vehicles.resize(1);
  snap.vehicles[0].pose.position_m = run.world.region.Clamp(lattice.Position(deep), clearance_m);
  EXPECT_EQ(algorithm.Measure(snap, agents).occupied, 1u);
  // a station one spacing out along two axes (a cube-lattice station 7-18)
  const Guidance guidance(run.world.profile, params.guidance, run.world.avoidance, run.world.dt_s);
  const double s = guidance.StationSpacing();
  snap.vehicles[0].pose.position_m = lattice.Position(VertexIndex{0, 0, 0}) + Vec3{s, s, 0};
  EXPECT_EQ(algorithm.Measure(snap, agents).occupied, 1u);
}

TEST(CoverageTest, AVehicleLeftAloneAboutItsVertexMovesInToTheVertex) {
  // sharing its vertex with a lower id it takes another station; once that one is gone it flies
  // to the vertex itself, not on to the spot it held (which the judge may count for nothing);
  // the region holds that one vertex only, so there is nowhere else to claim
  const Box region{{20, 20, 15}, {30, 30, 25}};
  SpreadParams quick;
  quick.agreement_rounds = 1;
  SpreadAgent agent(quick, RegionTargets(VertexSet::kInside));
  agent.Reset(Context(1, 2, region, 10.0, 40.0, 1));
  Observation o;
  o.round_start = true;
  o.self.pose.position_m = {25, 25, 20};
  agent.Step(o);  // the seed is its position: agreed at once, spreading from there
  ASSERT_EQ(agent.stage(), SpreadStage::kSpread);
  auto other = std::make_shared<SpreadMessage>();
  other->stage = SpreadStage::kSpread;
  other->seed_m = agent.seed_m();
  other->vertex = VertexKey(agent.vertex());
  other->base_m = agent.base_m();
  other->station = 0;
  o.round = 1;
  const std::vector<Message> inbox = {Message{VehicleId{0}, other}};
  o.inbox = inbox;
  agent.Step(o);
  EXPECT_GT(Distance(agent.goal_m(), agent.base_m()), 1.0);  // a station of its own, off the point
  o.round = 2;
  o.inbox = {};
  agent.Step(o);
  EXPECT_EQ(agent.goal_m(), agent.base_m());
}

// Two coverage agents of `count` at fixed positions, for six consensus rounds: each hears the
// other's last broadcast and the sender heard[i] (id heard_ids[i]); after each round,
// after_round(round, agents) sees them.
void RunTwoInConsensus(uint32_t count, const Vec3 (&positions)[2],
                       const std::shared_ptr<const MessagePayload> (&heard)[2],
                       const uint32_t (&heard_ids)[2],
                       const std::function<void(uint64_t, const SpreadAgent&, const SpreadAgent&)>&
                           after_round) {
  const Box region{{0, 0, 0}, {100, 100, 100}};
  std::unique_ptr<SpreadAgent> agents[2];
  for (uint32_t id = 0; id < 2; ++id) {
    agents[id] = std::make_unique<SpreadAgent>(SpreadParams{}, RegionTargets(VertexSet::kInside));
    agents[id]->Reset(Context(id, count, region, 10.0, 40.0, 1));
  }
  std::shared_ptr<const MessagePayload> said[2];
  for (uint64_t round = 0; round < 6; ++round) {
    std::shared_ptr<const MessagePayload> next[2];
    for (int i = 0; i < 2; ++i) {
      std::vector<Message> inbox = {Message{VehicleId{heard_ids[i]}, heard[i]}};
      if (said[1 - i] != nullptr) {
        inbox.push_back(Message{VehicleId{static_cast<uint32_t>(1 - i)}, said[1 - i]});
      }
      Observation o;
      o.round = round;
      o.round_start = true;
      o.self.pose.position_m = positions[i];
      o.inbox = inbox;
      next[i] = agents[i]->Step(o).broadcast;
    }
    said[0] = next[0];
    said[1] = next[1];
    EXPECT_EQ(agents[0]->stage(), SpreadStage::kConsensus) << "round " << round;
    after_round(round, *agents[0], *agents[1]);
  }
}

TEST(CoverageTest, TwoHoldersOfAPointKeepTheirOwnStationsWhileTheGridShifts) {
  // two vehicles 0.9 m apart hold one vertex while consensus still moves the grid by more than
  // half a metre a round (a third sender's seed 6 m off pulls theirs). Each message names the
  // point its sender held the round before; judged against this round's point, each missed the
  // other, both took station 0 and stood side by side short of it (intruders.yaml, trial 2)
  auto far = std::make_shared<SpreadMessage>();
  far->seed_m = {56, 50, 50};
  far->base_m = {80, 80, 80};
  int shared_rounds = 0;
  RunTwoInConsensus(3, {{50, 50, 50}, {50.9, 50, 50}}, {far, far}, {2, 2},
                    [&](uint64_t round, const SpreadAgent& a, const SpreadAgent& b) {
                      // (rounds 0 and 1: each first hears the other, then both name one point)
                      if (round < 2 || Distance(a.base_m(), b.base_m()) > 0.5) return;
                      ++shared_rounds;
                      EXPECT_GT(Distance(a.goal_m(), b.goal_m()), 1.0) << "round " << round;
                    });
  EXPECT_GE(shared_rounds, 3);
}

TEST(CoverageTest, HoldersWhoseGridsStillDisagreeTakeTheirOwnStations) {
  // two vehicles 1 m apart, sent to one vertex while their grids still disagree (each hears a
  // sender the other does not, whose seeds pull theirs apart), so the points they name for it
  // stay most of a metre apart: farther than the half metre that makes two points one, nearer
  // than two vehicles can hold. Each heard no other holder, took station 0, and a dozen such
  // pressed into one knot at the vertex (intruders.yaml, trial 2). While the grids move, points
  // a quarter of the vertex spacing apart are one point, and the two take distinct stations
  auto left = std::make_shared<SpreadMessage>();
  left->seed_m = {49.375, 50, 50};
  left->base_m = {80, 80, 80};
  auto right = std::make_shared<SpreadMessage>();
  right->seed_m = {51.625, 50, 50};
  right->base_m = {20, 20, 20};
  int apart_rounds = 0;
  RunTwoInConsensus(4, {{50, 50, 50}, {51, 50, 50}}, {left, right}, {2, 3},
                    [&](uint64_t round, const SpreadAgent& a, const SpreadAgent& b) {
                      const double named_apart_m = Distance(a.base_m(), b.base_m());
                      if (round < 2 || named_apart_m <= 0.5 || named_apart_m >= 1.0) return;
                      ++apart_rounds;
                      EXPECT_GT(Distance(a.goal_m(), b.goal_m()), 1.0) << "round " << round;
                    });
  EXPECT_GE(apart_rounds, 3);
}

TEST(CoverageTest, EvaluatorCountsOccupancyFromTheSnapshot) {
  RunContext run;
  run.world.region = Box{{0, 0, 0}, {50, 50, 40}};
  run.world.sensing.range_m = 10.0;
  run.world.comms.range_m = 40.0;
  CoverageAlgorithm algorithm(SpreadParams{}, RegionTargets(VertexSet::kInside), run);
  EXPECT_EQ(algorithm.Rounds().kind, RoundRule::Kind::kArrival);
  // two agents whose seeds have agreed; vehicles put on the vertices by hand
  std::vector<std::unique_ptr<Agent>> owned;
  std::vector<Agent*> agents;
  SpreadParams quick;
  quick.agreement_rounds = 1;
  for (uint32_t i = 0; i < 2; ++i) {
    owned.push_back(std::make_unique<SpreadAgent>(quick, RegionTargets(VertexSet::kInside)));
    owned.back()->Reset(Context(i, 2, run.world.region, 10.0, 40.0, 1));
    Observation o;
    o.round_start = true;
    o.self.pose.position_m = {25, 25, 20};
    owned.back()->Step(o);
    agents.push_back(owned.back().get());
  }
  const Lattice lattice(GridKind::kTruncatedOctahedron, 10.0, GridFrame{{25, 25, 20}});
  const auto targets = lattice.VerticesIn(run.world.region, VertexSet::kInside);
  engine::Snapshot snap;
  snap.region = run.world.region;
  snap.sensing_range_m = 10.0;
  snap.vehicles.resize(2);
  snap.vehicles[0].pose.position_m = lattice.Position(targets[0]) + Vec3{0.5, 0, 0};
  snap.vehicles[1].pose.position_m = lattice.Position(targets[0]);
  const SpreadMeasures m = algorithm.Measure(snap, agents);
  EXPECT_EQ(m.vertices, targets.size());
  EXPECT_EQ(m.occupied, 1u);
  EXPECT_EQ(m.shared, 2u);
  EXPECT_EQ(m.spreading, 2u);
  std::vector<double> row;
  algorithm.EndRound(snap, agents, row);
  EXPECT_EQ(row.size(), algorithm.MetricColumns().size());
  EXPECT_FALSE(algorithm.Success());
  const Overlay overlay = algorithm.Draw(snap);
  EXPECT_EQ(overlay.points.size(), targets.size());
  char expect[64];
  std::snprintf(expect, sizeof expect, "occupancy %.1f %%", 100.0 / targets.size());
  EXPECT_EQ(overlay.headline, expect);
  const Summary s = algorithm.Summarize();
  ASSERT_GE(s.size(), 4u);
  EXPECT_EQ(s[0].first, "vertices");
  EXPECT_EQ(s[1].first, "occupancy");
  EXPECT_EQ(s[3].first, "seconds_to_full");
  EXPECT_EQ(std::get<double>(s[3].second), -1.0);  // while never full
}

TEST(CoverageTest, RemarksOnRangeAndVehicleCount) {
  const AlgorithmInfo info = CoverageAlgorithmInfo();
  EXPECT_EQ(info.name, "coverage");
  RunContext run;
  run.world.region = Box{{0, 0, 0}, {100, 100, 100}};
  run.world.sensing.range_m = 10.0;
  run.world.comms.range_m = 15.0;
  run.world.vehicle_count = 10;
  const auto all = [&] {
    std::string text;
    for (const auto& w : info.remarks(DefaultParams(info.params), run)) {
      text += w.key + ": " + w.message + "\n";
    }
    return text;
  };
  // the factory itself prints nothing (a batch would print it once per trial)
  testing::internal::CaptureStderr();
  ASSERT_NE(info.make(DefaultParams(info.params), run), nullptr);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  std::string remarks = all();
  EXPECT_NE(remarks.find("comms.range: R_c/R_s = 1.5 is below the 1.789"), std::string::npos)
      << remarks;
  EXPECT_NE(remarks.find("vehicles.count: 10 vehicles for about"), std::string::npos) << remarks;
  EXPECT_NE(remarks.find("(the mean over grid offsets): full coverage needs at least"),
            std::string::npos)
      << remarks;
  // enough range and vehicles: nothing to say
  run.world.comms.range_m = 40.0;
  run.world.vehicle_count = 1000;
  EXPECT_EQ(all(), "");
}

TEST(CoverageTest, ThesisStepsAreTableComp1s) {
  // thesis ch. 2, Table comp1: steps to full coverage of one region on each grid
  EXPECT_EQ(ThesisCoverageSteps(GridKind::kTruncatedOctahedron), 17);
  EXPECT_EQ(ThesisCoverageSteps(GridKind::kCube), 28);
  EXPECT_EQ(ThesisCoverageSteps(GridKind::kHexagonalPrism), 23);
  EXPECT_EQ(ThesisCoverageSteps(GridKind::kRhombicDodecahedron), 22);
}

/// What a scenario given as text did through the World: success, the summary by key, and what
/// its plot shows.
struct TextRun {
  bool success = false;
  std::map<std::string, SummaryValue> summary;
  Headline headline;
};
TextRun RunText(const std::string& yaml) {
  const scenarios::Scenario scenario = scenarios::LoadScenarioString(yaml, "text.yaml", {});
  const scenarios::RunResult result = scenarios::RunScenario(scenario);
  return {result.success, {result.summary.begin(), result.summary.end()}, result.headline};
}

TEST(CoverageTest, EndToEndEveryVertexHeldByOneVehicle) {
  // through the World: vehicles placed in pairs mirrored through the centre and all in range of
  // each other, so the consensus lands on the centre and the vehicles match the vertices exactly
  const Box region{{0, 0, 0}, {40, 40, 40}};
  const Lattice probe(GridKind::kTruncatedOctahedron, 10.0, GridFrame{region.Center()});
  const size_t n = probe.VerticesIn(region, VertexSet::kInside).size();
  engine::Rng rng(21, 0, engine::StreamKind::kPlacement, 0);
  std::string positions;
  Vec3 last;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 p = i % 2 == 1
                       ? region.Center() * 2.0 - last
                       : (i + 1 == n ? region.Center() : rng.InBox(Box{{4, 4, 4}, {36, 36, 36}}));
    last = p;
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s[%.6f, %.6f, %.6f]", i ? ", " : "", p.x, p.y, p.z);
    positions += buf;
  }
  const std::string yaml =
      "name: coverage_e2e\nseed: 3\nregion: {size: [40, 40, 40]}\n"
      "vehicles: {profile: quadrotor, placement: {kind: list, positions: [" +
      positions +
      "]}}\ncomms: {range: 80}\nsensing: {range: 10}\n"
      "algorithm: {name: coverage, grid: truncated_octahedron}\n"
      "stop: {max_rounds: 400, max_seconds: 3000}\n";
  const auto [success, summary, headline] = RunText(yaml);
  EXPECT_TRUE(success);
  EXPECT_EQ(std::get<int64_t>(summary.at("vertices")), static_cast<int64_t>(n));
  // the plot marks the thesis's 17 steps (Table comp1) after this run's consensus
  EXPECT_EQ(headline.thesis_x,
            static_cast<double>(std::get<int64_t>(summary.at("consensus_rounds")) + 17));
  EXPECT_NE(headline.thesis_label.find("17 steps"), std::string::npos);
  EXPECT_EQ(std::get<double>(summary.at("occupancy")), 1.0);
  EXPECT_EQ(std::get<int64_t>(summary.at("shared_vehicles")), 0);
  EXPECT_GT(std::get<double>(summary.at("seconds_to_full")), 0.0);
}

TEST(CoverageTest, IntrudersWaitingForFullCoverageSetOffOnceItIsReached) {
  const std::string yaml =
      "name: intruders_after\nseed: 2\nregion: {size: [40, 40, 40]}\n"
      "vehicles: {count: 60, profile: quadrotor, placement: {kind: uniform, min_spacing: 2}}\n"
      "comms: {range: 40}\nsensing: {range: 10}\n"
      "targets: {intruders: {count: 3, speed: 1, enter: after_coverage}}\n"
      "algorithm: {name: coverage, grid: truncated_octahedron, set: inside, rule: gradient}\n"
      "stop: {max_rounds: 400, max_seconds: 3000}\n";
  const auto [success, summary, headline] = RunText(yaml);
  ASSERT_TRUE(success);
  const double full_s = std::get<double>(summary.at("seconds_to_full"));
  const auto seen = std::get<std::vector<double>>(summary.at("intruder_first_detect_s"));
  const auto entered = std::get<std::vector<double>>(summary.at("intruder_entry_s"));
  const auto delay = std::get<std::vector<double>>(summary.at("intruder_detect_delay_s"));
  ASSERT_EQ(seen.size(), 3u);
  ASSERT_EQ(entered.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    // nothing of them before the coverage was full; each is seen within a few metres of the
    // wall (the inside vertex set leaves a thin gap there)
    EXPECT_GE(seen[k], full_s) << k;
    EXPECT_GT(entered[k], full_s) << k;
    EXPECT_GE(delay[k], 0.0) << k;
    EXPECT_LT(delay[k], 20.0) << k;
  }
}

}  // namespace
}  // namespace swarm3d::controllers
