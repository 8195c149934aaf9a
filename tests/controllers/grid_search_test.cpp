// Grid search agents driven by hand-built observations (no simulator): consensus on the grid,
// visited-set and target merging from inbox messages, the unvisited-first move rule, stops judged
// on the agent's own knowledge, and the evaluator's judgement of those stops.
#include "controllers/grid_search.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace swarm3d::controllers {
namespace {

using engine::Box;
using engine::Snapshot;
using engine::TargetState;
using engine::Vec3;
using engine::VehicleState;

constexpr double kSensingM = 10.0;

AgentContext Context(uint32_t id = 0) {
  AgentContext context;
  context.id = VehicleId{id};
  context.vehicle_count = 4;
  context.region = Box{{0, 0, 0}, {60, 60, 60}};
  context.sensing_range_m = kSensingM;
  context.comm_range_m = 30.0;
  context.seed = 11;
  return context;
}

SearchConfig Config(StopRule rule, uint32_t targets_total, uint32_t agreement_rounds = 0) {
  SearchConfig config;
  config.stop_rule = rule;
  config.targets_total = targets_total;
  config.agreement_rounds = agreement_rounds;
  return config;
}

/// Drives one agent round by round: it teleports to its goal, then a round starts.
struct Driver {
  SearchAgent& agent;
  Vec3 position_m;
  uint64_t round = 0;

  Decision Round(std::span<const Message> inbox = {},
                 std::span<const TargetSighting> sightings = {}) {
    Observation o;
    o.round = round++;
    o.round_start = true;
    o.self.pose.position_m = position_m;
    o.inbox = inbox;
    o.sightings = sightings;
    return agent.Step(o);
  }
  Decision ArriveAndRound(std::span<const Message> inbox = {},
                          std::span<const TargetSighting> sightings = {}) {
    position_m = agent.goal_m();
    return Round(inbox, sightings);
  }
};

Message MessageFrom(uint32_t id, std::shared_ptr<const MessagePayload> payload) {
  return Message{VehicleId{id}, std::move(payload)};
}

TEST(GridSearchAgentTest, ConsensusAveragesTheGridSeedAndGoesToTheNearestVertex) {
  GridSearchAgent agent(Config(StopRule::kKnownCount, 1, 3));
  agent.Reset(Context());
  Driver drive{agent, {20, 20, 20}};
  drive.Round();
  auto other = std::make_shared<SearchMessage>();
  other->grid_seed_m = {30, 26, 23};
  std::vector<Message> inbox = {MessageFrom(1, other)};
  const Vec3 before = agent.lattice().frame().origin_m;
  drive.ArriveAndRound(inbox);
  // eq. cons4: the nearest vertex of the grid of q_i(k), the seed before this round's update
  const Lattice old_grid(GridKind::kTruncatedOctahedron, kSensingM, GridFrame{before});
  EXPECT_NEAR(Distance(agent.goal_m(), old_grid.Position(old_grid.Nearest(drive.position_m))),
              0.0, 1e-9);
  // eq. cons3: q_i(k+1) = (own + neighbour) / 2
  EXPECT_NEAR(agent.lattice().frame().origin_m.x, (before.x + 30.0) / 2, 1e-12);
  EXPECT_NEAR(agent.lattice().frame().origin_m.z, (before.z + 23.0) / 2, 1e-12);
  EXPECT_FALSE(agent.grid_fixed());
}

// The consensus ends by the local agreement test, never by a round budget: an agent whose
// neighbour still holds a far seed keeps averaging, and freezes only after agreement_rounds
// rounds in a row in which its seed and every neighbour's agreed.
TEST(GridSearchAgentTest, GridIsFrozenOnlyAfterRoundsOfLocalAgreement) {
  SearchConfig config = Config(StopRule::kKnownCount, 1, 3);
  config.agreement_tolerance_m = 0.05;
  GridSearchAgent agent(config);
  agent.Reset(Context());
  Driver drive{agent, {20, 20, 20}};
  drive.Round();
  // a neighbour that keeps a seed 10 m away: the agent halves the gap each round (eq. cons3),
  // and freezes in the third round in a row that ends with the gap within the tolerance
  auto far = std::make_shared<SearchMessage>();
  far->grid_seed_m = {30, 20, 20};
  std::vector<Message> inbox = {MessageFrom(1, far)};
  std::vector<double> gaps;
  int frozen_at = -1;
  for (int k = 0; k < 40 && frozen_at < 0; ++k) {
    drive.ArriveAndRound(inbox);
    gaps.push_back(Distance(agent.lattice().frame().origin_m, far->grid_seed_m));
    if (agent.grid_fixed()) frozen_at = k;
  }
  ASSERT_GE(frozen_at, 3);
  EXPECT_GT(gaps[frozen_at - 3], 0.05) << "frozen a round late";
  for (int k = frozen_at - 2; k <= frozen_at; ++k) EXPECT_LE(gaps[k], 0.05) << "round " << k;
  // a neighbour within the tolerance from the start: frozen in the third round, not before
  GridSearchAgent quick(config);
  quick.Reset(Context());
  Driver q{quick, {20, 20, 20}};
  auto near = std::make_shared<SearchMessage>();
  near->grid_seed_m = {20.01, 20, 20};
  std::vector<Message> near_inbox = {MessageFrom(1, near)};
  q.Round(near_inbox);
  q.ArriveAndRound(near_inbox);
  EXPECT_FALSE(quick.grid_fixed());
  q.ArriveAndRound(near_inbox);
  EXPECT_TRUE(quick.grid_fixed());
  EXPECT_FALSE(quick.region_keys().empty());
}

TEST(GridSearchAgentTest, MergesVisitedVerticesAndTargetsFromNeighbours) {
  GridSearchAgent agent(Config(StopRule::kKnownCount, 3));
  agent.Reset(Context());
  Driver drive{agent, {30, 30, 30}};
  drive.Round();
  ASSERT_TRUE(agent.grid_fixed());
  const auto keys = agent.region_keys();
  ASSERT_GT(keys.size(), 20u);

  // a neighbour on the same grid sends ten visited vertices and one target
  auto same = std::make_shared<SearchMessage>();
  same->grid_seed_m = {30, 30, 30};
  same->grid_fixed = true;
  for (size_t n = 0; n < 10; ++n) same->visited.push_back(keys[2 * n]);
  same->targets.push_back({TargetId{4}, {1, 2, 3}});
  std::vector<Message> inbox = {MessageFrom(1, same)};
  drive.Round(inbox);
  for (size_t n = 0; n < 10; ++n) EXPECT_TRUE(agent.visited(2 * n));
  EXPECT_FALSE(agent.visited(1));
  EXPECT_EQ(agent.known_targets().count(4), 1u);
  const size_t after_first = agent.visited_count();
  EXPECT_GE(after_first, 10u);

  // a neighbour whose grid is shifted by a whole lattice vector names the same vertices by other
  // indices: its keys are converted through positions
  const Lattice mine = agent.lattice();
  const Vec3 shift = mine.Position({1, 0, 0}) - mine.Position({0, 0, 0});
  const Lattice theirs(GridKind::kTruncatedOctahedron, kSensingM,
                       GridFrame{Vec3{30, 30, 30} - shift});
  const VertexIndex target_vertex = VertexFromKey(keys[1]);
  auto shifted = std::make_shared<SearchMessage>();
  shifted->grid_seed_m = Vec3{30, 30, 30} - shift;
  shifted->grid_fixed = true;
  shifted->visited.push_back(VertexKey(theirs.Nearest(mine.Position(target_vertex))));
  inbox = {MessageFrom(2, shifted)};
  drive.Round(inbox);
  EXPECT_TRUE(agent.visited(1));

  // a grid that differs by other than a lattice vector (a part of the network that agreed
  // apart) with a higher grid id shares no vertices: the agent keeps its own grid and map
  const size_t before_foreign = agent.visited_count();
  auto foreign = std::make_shared<SearchMessage>();
  foreign->grid_seed_m = {34, 30, 30};
  foreign->grid_id = 5;
  foreign->grid_fixed = true;
  const Lattice other(GridKind::kTruncatedOctahedron, kSensingM, GridFrame{foreign->grid_seed_m});
  for (size_t n = 0; n < keys.size(); ++n) {
    foreign->visited.push_back(VertexKey(other.Nearest(mine.Position(VertexFromKey(keys[n])))));
  }
  inbox = {MessageFrom(3, foreign)};
  drive.Round(inbox);
  EXPECT_EQ(agent.visited_count(), before_foreign);
  // (it did take the shifted sender's seed, the standing one: the same vertices)
  const Vec3 origin_m = agent.lattice().frame().origin_m;
  EXPECT_EQ(origin_m, shifted->grid_seed_m);
  EXPECT_NEAR(Distance(origin_m, mine.Position(mine.Nearest(origin_m))), 0.0, 1e-9);

  // the agent's broadcast carries what it knows
  const Decision d = drive.Round();
  const auto* sent = dynamic_cast<const SearchMessage*>(d.broadcast.get());
  ASSERT_NE(sent, nullptr);
  EXPECT_TRUE(sent->grid_fixed);
  EXPECT_EQ(sent->visited.size(), agent.visited_count());
  ASSERT_EQ(sent->targets.size(), 1u);
  EXPECT_EQ(sent->targets[0].id.value, 4u);
}

// A neighbour that has frozen its grid ends the consensus: the agent takes that grid as it
// stands. Averaging on could strand the middle of a chain whose two ends froze 0.22 m apart
// (R_c = 20 m search case, trial 7: the middle agents never agreed, 1500 rounds).
TEST(GridSearchAgentTest, AnAgentBesideAFrozenNeighbourTakesItsGrid) {
  GridSearchAgent agent(Config(StopRule::kKnownCount, 1, 3));
  agent.Reset(Context(4));
  Driver drive{agent, {20, 20, 20}};
  drive.Round();
  auto frozen = std::make_shared<SearchMessage>();
  frozen->grid_seed_m = {23.7, 18.1, 20.4};
  frozen->grid_id = 2;
  frozen->grid_fixed = true;
  auto other = std::make_shared<SearchMessage>();  // still averaging: no say
  other->grid_seed_m = {10, 10, 10};
  other->grid_id = 0;
  std::vector<Message> inbox = {MessageFrom(5, other), MessageFrom(2, frozen)};
  drive.ArriveAndRound(inbox);
  EXPECT_TRUE(agent.grid_fixed());
  EXPECT_EQ(agent.lattice().frame().origin_m, frozen->grid_seed_m);
  EXPECT_EQ(agent.grid_id(), 2u);
  // of two frozen neighbours the first by grid id stands
  GridSearchAgent second(Config(StopRule::kKnownCount, 1, 3));
  second.Reset(Context(4));
  Driver d2{second, {20, 20, 20}};
  d2.Round();
  auto lower = std::make_shared<SearchMessage>(*frozen);
  lower->grid_seed_m = {23.5, 18.3, 20.4};
  lower->grid_id = 1;
  inbox = {MessageFrom(2, frozen), MessageFrom(1, lower)};
  d2.ArriveAndRound(inbox);
  EXPECT_EQ(second.lattice().frame().origin_m, lower->grid_seed_m);
}

// The stop rules belong to the search on an agreed grid: an agent that knows every target during
// the consensus finishes it, and an agent whose neighbours are not yet on its grid waits for them
// (else the run could end between a rebase and the neighbours who would take it).
TEST(GridSearchAgentTest, AStopWaitsForASettledGrid) {
  GridSearchAgent agent(Config(StopRule::kKnownCount, 1, 3));
  agent.Reset(Context(3));
  Driver drive{agent, {20, 20, 20}};
  const TargetSighting seen[] = {{TargetId{0}, {21, 20, 20}}};
  EXPECT_FALSE(drive.Round({}, seen).done);  // the target is in view at the start
  auto near = std::make_shared<SearchMessage>();
  near->grid_seed_m = {20.01, 20, 20};
  near->grid_id = 3;
  std::vector<Message> inbox = {MessageFrom(4, near)};
  int rounds = 0;
  while (!agent.grid_fixed() && rounds < 10) {
    EXPECT_FALSE(drive.ArriveAndRound(inbox).done) << "stopped during the consensus";
    ++rounds;
  }
  ASSERT_TRUE(agent.grid_fixed());
  // frozen: a neighbour on a grid 0.2 m off, which stands (lower id), is taken first
  auto standing = std::make_shared<SearchMessage>();
  standing->grid_seed_m = agent.lattice().frame().origin_m + Vec3{0.2, 0, 0};
  standing->grid_id = 1;
  standing->grid_fixed = true;
  inbox = {MessageFrom(1, standing)};
  EXPECT_FALSE(drive.ArriveAndRound(inbox).done);
  EXPECT_EQ(agent.lattice().frame().origin_m, standing->grid_seed_m);
  // the next round every neighbour is on its grid: it stops
  EXPECT_TRUE(drive.ArriveAndRound(inbox).done);
}

// Parts of the network that agreed out of range of each other meet on different grids: the one
// whose grid has the higher id adopts the other's, with the sender's visited map only (its own
// vertices of the old grid name cells of a grid nobody else uses), and flies to its new grid.
TEST(GridSearchAgentTest, AdoptsTheGridOfAPartWithALowerGridId) {
  GridSearchAgent agent(Config(StopRule::kKnownCount, 3));
  agent.Reset(Context(3));
  Driver drive{agent, {30, 30, 30}};
  drive.Round();
  ASSERT_TRUE(agent.grid_fixed());
  ASSERT_EQ(agent.grid_id(), 3u);
  drive.ArriveAndRound();  // it searches: its first vertex is visited
  ASSERT_GE(agent.visited_count(), 1u);

  auto other = std::make_shared<SearchMessage>();
  other->grid_seed_m = {33.3, 31.1, 29.2};
  other->grid_id = 1;
  other->grid_fixed = true;
  const Lattice theirs(GridKind::kTruncatedOctahedron, kSensingM, GridFrame{other->grid_seed_m});
  const auto their_keys = theirs.VerticesIn(Context().region, VertexSet::kCovering);
  other->visited = {VertexKey(their_keys[0]), VertexKey(their_keys[5])};
  std::sort(other->visited.begin(), other->visited.end());
  std::vector<Message> inbox = {MessageFrom(1, other)};
  drive.ArriveAndRound(inbox);
  EXPECT_EQ(agent.grid_id(), 1u);
  EXPECT_EQ(agent.adoptions(), 1u);
  EXPECT_NEAR(Distance(agent.lattice().frame().origin_m, other->grid_seed_m), 0.0, 1e-12);
  EXPECT_EQ(agent.visited_count(), 2u);
  EXPECT_NEAR(Distance(agent.goal_m(), theirs.Position(theirs.Nearest(drive.position_m))), 0.0,
              1e-9);
  // the one with the lower id keeps its grid
  GridSearchAgent first(Config(StopRule::kKnownCount, 3));
  first.Reset(Context(1));
  Driver d1{first, other->grid_seed_m};
  d1.Round();
  auto higher = std::make_shared<SearchMessage>();
  higher->grid_seed_m = {30, 30, 30};
  higher->grid_id = 3;
  higher->grid_fixed = true;
  std::vector<Message> inbox1 = {MessageFrom(3, higher)};
  d1.ArriveAndRound(inbox1);
  EXPECT_EQ(first.adoptions(), 0u);
  EXPECT_NEAR(Distance(first.lattice().frame().origin_m, other->grid_seed_m), 0.0, 1e-12);
}

TEST(GridSearchAgentTest, MovesToAnUnvisitedNeighbourWhileOneExists) {
  GridSearchAgent agent(Config(StopRule::kKnownCount, 1));
  agent.Reset(Context());
  Driver drive{agent, {30, 30, 30}};
  drive.Round();
  const Lattice lattice = agent.lattice();
  const VertexIndex start = lattice.Nearest({30, 30, 30});
  const auto neighbours = lattice.Neighbours(start, Neighbourhood::kFace);
  ASSERT_EQ(neighbours.size(), 14u);
  // every neighbour but one is known visited
  auto message = std::make_shared<SearchMessage>();
  message->grid_seed_m = {30, 30, 30};
  message->grid_fixed = true;
  for (size_t n = 1; n < neighbours.size(); ++n)
    message->visited.push_back(VertexKey(neighbours[n]));
  std::sort(message->visited.begin(), message->visited.end());
  std::vector<Message> inbox = {MessageFrom(1, message)};
  drive.ArriveAndRound(inbox);
  EXPECT_NEAR(Distance(agent.goal_m(), lattice.Position(neighbours[0])), 0.0, 1e-9);
  // once all are visited it still moves, to some neighbour
  drive.ArriveAndRound();
  const VertexIndex now = lattice.Nearest(agent.goal_m());
  const auto around = lattice.Neighbours(lattice.Nearest(drive.position_m), Neighbourhood::kFace);
  EXPECT_NE(std::find(around.begin(), around.end(), now), around.end());
}

TEST(GridSearchAgentTest, KnownCountStopsOnlyOnItsOwnKnowledge) {
  GridSearchAgent agent(Config(StopRule::kKnownCount, 2));
  agent.Reset(Context());
  Driver drive{agent, {30, 30, 30}};
  EXPECT_FALSE(drive.Round().done);
  const TargetSighting seen[] = {{TargetId{0}, {31, 30, 30}}};
  EXPECT_FALSE(drive.ArriveAndRound({}, seen).done);
  EXPECT_FALSE(drive.ArriveAndRound().done);
  // the second target is known only once a neighbour's message says so (a neighbour on the
  // same grid: one on another would hold the stop until the grids agree)
  auto message = std::make_shared<SearchMessage>();
  message->grid_seed_m = {30, 30, 30};
  message->grid_fixed = true;
  message->targets.push_back({TargetId{1}, {5, 5, 5}});
  std::vector<Message> inbox = {MessageFrom(3, message)};
  const Decision d = drive.ArriveAndRound(inbox);
  EXPECT_TRUE(d.done);
  EXPECT_TRUE(agent.done());
  // a stopped agent holds its vertex (eq. stop2)
  EXPECT_EQ(agent.goal_m(), drive.position_m);
  EXPECT_TRUE(drive.ArriveAndRound().done);
  EXPECT_EQ(agent.goal_m(), drive.position_m);
}

TEST(GridSearchAgentTest, UnknownCountStopsWhenItsMapIsComplete) {
  GridSearchAgent agent(Config(StopRule::kUnknownCount, 0));
  agent.Reset(Context());
  Driver drive{agent, {30, 30, 30}};
  EXPECT_FALSE(drive.Round().done);
  const auto keys = agent.region_keys();
  auto message = std::make_shared<SearchMessage>();
  message->grid_seed_m = {30, 30, 30};
  message->grid_fixed = true;
  message->visited.assign(keys.begin(), keys.end() - 1);
  std::vector<Message> inbox = {MessageFrom(1, message)};
  // all but one vertex known: not done; a sighting does not change that
  const TargetSighting seen[] = {{TargetId{0}, {31, 30, 30}}};
  EXPECT_FALSE(drive.Round(inbox, seen).done || agent.visited_count() == keys.size());
  message = std::make_shared<SearchMessage>(*message);
  message->visited.assign(keys.begin(), keys.end());
  inbox = {MessageFrom(1, message)};
  EXPECT_TRUE(drive.Round(inbox).done);
}

TEST(GridSearchAgentTest, WalksTheRegionVertexSetOnly) {
  GridSearchAgent agent(Config(StopRule::kUnknownCount, 0));
  agent.Reset(Context());
  Driver drive{agent, {5, 5, 5}};
  drive.Round();
  const auto keys = agent.region_keys();
  const std::set<uint64_t> region(keys.begin(), keys.end());
  for (int k = 0; k < 300 && !agent.done(); ++k) {
    drive.ArriveAndRound();
    EXPECT_EQ(region.count(VertexKey(agent.lattice().Nearest(agent.goal_m()))), 1u);
  }
  // a lone agent's walk on the unvisited-first rule covers the whole map in the end
  EXPECT_TRUE(agent.done());
  EXPECT_EQ(agent.visited_count(), keys.size());
}

TEST(GridSearchAgentTest, AgentsThatFrozeCentimetresApartTakeTheStandingGridExactly) {
  // the agreement test ends the consensus within its tolerance: a neighbour with a lower grid
  // id 3 cm away gives its seed bit for bit, and what the agent knew moves with it
  GridSearchAgent agent(Config(StopRule::kKnownCount, 3));
  agent.Reset(Context(2));
  Driver drive{agent, {30, 30, 30}};
  drive.Round();
  ASSERT_TRUE(agent.grid_fixed());
  const auto keys = agent.region_keys();
  auto mine = std::make_shared<SearchMessage>();
  mine->grid_seed_m = {30, 30, 30};
  mine->grid_id = 2;
  mine->grid_fixed = true;
  mine->visited = {keys[3], keys[7]};
  std::vector<Message> inbox = {MessageFrom(3, mine)};
  drive.Round(inbox);
  const size_t known = agent.visited_count();
  auto lower = std::make_shared<SearchMessage>();
  lower->grid_seed_m = {30.03, 29.99, 30.01};
  lower->grid_id = 0;
  lower->grid_fixed = true;
  inbox = {MessageFrom(0, lower)};
  drive.Round(inbox);
  EXPECT_EQ(agent.lattice().frame().origin_m, lower->grid_seed_m);
  EXPECT_EQ(agent.grid_id(), 0u);
  EXPECT_EQ(agent.adoptions(), 0u);  // not another grid: nothing is dropped
  EXPECT_EQ(agent.visited_count(), known);
  EXPECT_TRUE(agent.visited(*agent.RegionIndex(keys[3])));
  EXPECT_TRUE(agent.visited(*agent.RegionIndex(keys[7])));
  // a sender behind it (higher id) does not move it back
  inbox = {MessageFrom(3, mine)};
  drive.Round(inbox);
  EXPECT_EQ(agent.lattice().frame().origin_m, lower->grid_seed_m);
}

TEST(GridSearchAgentTest, TheInsideSetWidensToTheGapsItLeavesAndSeesEveryPoint) {
  // V ∩ M leaves points near the walls farther than R_s from every vertex inside; once those
  // vertices are all visited the agent searches the covering cells beyond, so its arrivals
  // see every point of the region before it stops
  SearchConfig config = Config(StopRule::kUnknownCount, 0);
  config.vertex_set = VertexSet::kInside;
  GridSearchAgent agent(config);
  agent.Reset(Context());
  Driver drive{agent, {30, 30, 30}};
  drive.Round();
  const size_t inside = agent.region_keys().size();
  const size_t covering =
      agent.lattice().VerticesIn(Context().region, VertexSet::kCovering).size();
  ASSERT_LT(inside, covering);
  std::vector<Vec3> seen_from;
  bool widened_before_all_inside = false;
  for (int k = 0; k < 2000 && !agent.done(); ++k) {
    drive.ArriveAndRound();
    seen_from.push_back(drive.position_m);
    widened_before_all_inside = widened_before_all_inside ||
                                (agent.widened() && seen_from.size() < inside);
  }
  EXPECT_TRUE(agent.done());
  EXPECT_TRUE(agent.widened());
  EXPECT_FALSE(widened_before_all_inside);
  EXPECT_EQ(agent.region_keys().size(), covering);
  // a grid of sample points, the corners included
  const Box region = Context().region;
  for (double x = 0; x <= 60; x += 5) {
    for (double y = 0; y <= 60; y += 5) {
      for (double z = 0; z <= 60; z += 5) {
        const Vec3 p{x, y, z};
        double nearest = 1e9;
        for (const Vec3& q : seen_from) nearest = std::min(nearest, Distance(p, q));
        EXPECT_LE(nearest, kSensingM + 1e-9) << p.x << " " << p.y << " " << p.z;
      }
    }
  }
  // the thesis's set alone leaves some of them unseen
  const auto v = agent.lattice().VerticesIn(region, VertexSet::kInside);
  double worst = 0.0;
  for (double x = 0; x <= 60; x += 5) {
    for (double y = 0; y <= 60; y += 5) {
      for (double z = 0; z <= 60; z += 5) {
        double nearest = 1e9;
        for (const VertexIndex& u : v) {
          nearest = std::min(nearest, Distance(Vec3{x, y, z}, agent.lattice().Position(u)));
        }
        worst = std::max(worst, nearest);
      }
    }
  }
  EXPECT_GT(worst, kSensingM);
}

// the grid search algorithm with its default parameters, for a run with one target
std::unique_ptr<Algorithm> OneTargetGridSearch() {
  RunContext run;
  run.targets_total = 1;
  const AlgorithmInfo info = GridSearchAlgorithmInfo();
  return info.make(DefaultParams(info.params), run);
}

TEST(SearchAlgorithmTest, JudgesStopsAgainstTheTrueTargets) {
  auto algorithm = OneTargetGridSearch();
  auto agent = algorithm->MakeAgent(VehicleId{0});
  agent->Reset(Context());
  auto* search = dynamic_cast<SearchAgent*>(agent.get());
  ASSERT_NE(search, nullptr);
  Driver drive{*search, {30, 30, 30}};
  drive.Round();

  Snapshot snapshot;
  snapshot.vehicles.push_back(VehicleState{});
  snapshot.targets.push_back(TargetState{});
  Agent* agents[] = {agent.get()};
  std::vector<double> row;
  algorithm->EndRound(snapshot, agents, row);
  ASSERT_EQ(row.size(), algorithm->MetricColumns().size());
  EXPECT_FALSE(algorithm->Finished());

  // the agent is told of a target the world does not count as found: a wrong stop (by a
  // neighbour with a frozen grid, which the agent takes, then stops on once it is settled)
  auto message = std::make_shared<SearchMessage>();
  message->grid_seed_m = {30, 30, 30};
  message->grid_fixed = true;
  message->targets.push_back({TargetId{0}, {1, 1, 1}});
  std::vector<Message> inbox = {MessageFrom(1, message)};
  drive.ArriveAndRound(inbox);
  EXPECT_FALSE(search->done());
  drive.ArriveAndRound(inbox);
  row.clear();
  algorithm->EndRound(snapshot, agents, row);
  EXPECT_TRUE(algorithm->Finished());
  EXPECT_FALSE(algorithm->Success());
  bool stop_correct = true;
  for (const auto& [key, value] : algorithm->Summarize()) {
    if (key == "stop_correct") stop_correct = std::get<bool>(value);
  }
  EXPECT_FALSE(stop_correct);
  EXPECT_EQ(algorithm->Draw(snapshot).headline, "targets 0/1");
}

bool SummaryBool(const Summary& summary, const std::string& key) {
  for (const auto& [k, v] : summary) {
    if (k == key) return std::get<bool>(v);
  }
  ADD_FAILURE() << "no " << key;
  return false;
}

TEST(SearchAlgorithmTest, GridsAgreeOnlyWhenEveryAgentEndsOnOneGrid) {
  auto algorithm = OneTargetGridSearch();
  auto a = algorithm->MakeAgent(VehicleId{0});
  auto b = algorithm->MakeAgent(VehicleId{1});
  a->Reset(Context(0));
  b->Reset(Context(1));
  auto* sa = dynamic_cast<SearchAgent*>(a.get());
  auto* sb = dynamic_cast<SearchAgent*>(b.get());
  Driver da{*sa, {20, 20, 20}};
  Driver db{*sb, {43.3, 21.7, 38.1}};
  // out of each other's hearing, each agrees with itself on its own seed
  da.Round();
  db.Round();
  for (int k = 0; k < 3; ++k) {
    da.ArriveAndRound();
    db.ArriveAndRound();
  }
  ASSERT_TRUE(sa->grid_fixed() && sb->grid_fixed());
  Snapshot snapshot;
  snapshot.vehicles.resize(2);
  snapshot.targets.push_back(TargetState{});
  Agent* agents[] = {a.get(), b.get()};
  std::vector<double> row;
  snapshot.round = 4;
  algorithm->EndRound(snapshot, agents, row);
  EXPECT_FALSE(SummaryBool(algorithm->Summarize(), "grids_agreed"));
  // they meet: the grid with the lower id stands, and both are then on it
  auto from_a = std::make_shared<SearchMessage>();
  from_a->grid_seed_m = sa->lattice().frame().origin_m;
  from_a->grid_id = sa->grid_id();
  from_a->grid_fixed = true;
  std::vector<Message> inbox = {MessageFrom(0, from_a)};
  db.ArriveAndRound(inbox);
  EXPECT_EQ(sb->adoptions(), 1u);
  row.clear();
  snapshot.round = 5;
  algorithm->EndRound(snapshot, agents, row);
  EXPECT_TRUE(SummaryBool(algorithm->Summarize(), "grids_agreed"));
}

}  // namespace
}  // namespace swarm3d::controllers
