#include "controllers/rendezvous.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace swarm3d::controllers {
namespace {

using engine::Snapshot;
using engine::VehicleState;

AgentContext Context(uint32_t id) {
  AgentContext c;
  c.id = VehicleId{id};
  c.vehicle_count = 4;
  c.region = {{0, 0, 0}, {100, 100, 100}};
  c.dt_s = 0.01;
  return c;  // default profile: a quadrotor
}

VehicleState StateAt(uint32_t id, const Vec3& p) {
  VehicleState s;
  s.id = VehicleId{id};
  s.pose.position_m = p;
  return s;
}

Observation ObservationOf(const VehicleState& self, bool round_start,
                          std::span<const Message> inbox) {
  Observation o;
  o.self = self;
  o.round_start = round_start;
  o.inbox = inbox;
  return o;
}

Message FromEstimate(uint32_t from, const Vec3& e) {
  return {VehicleId{from}, std::make_shared<const RendezvousMessage>(e)};
}

const RendezvousMessage& Broadcast(const Decision& d) {
  const auto* m = dynamic_cast<const RendezvousMessage*>(d.broadcast.get());
  EXPECT_NE(m, nullptr);
  return *m;
}

struct OtherPayload : MessagePayload {};

TEST(RendezvousAgentTest, FirstRoundEstimateIsOwnPosition) {
  RendezvousAgent agent({});
  agent.Reset(Context(0));
  EXPECT_FALSE(agent.has_estimate());
  const Decision d = agent.Step(ObservationOf(StateAt(0, {3, 4, 5}), true, {}));
  ASSERT_TRUE(agent.has_estimate());
  EXPECT_EQ(agent.estimate_m(), (Vec3{3, 4, 5}));
  EXPECT_EQ(Broadcast(d).estimate_m, (Vec3{3, 4, 5}));
}

TEST(RendezvousAgentTest, RoundStartAveragesOwnAndInboxEstimates) {
  RendezvousAgent agent({});
  agent.Reset(Context(0));
  const VehicleState self = StateAt(0, {0, 0, 0});
  agent.Step(ObservationOf(self, true, {}));
  // eq. cons1 over own (0,0,0) and two neighbours; a foreign payload is ignored
  const std::vector<Message> inbox = {FromEstimate(1, {3, 0, 0}), FromEstimate(2, {0, 6, 9}),
                                      {VehicleId{3}, std::make_shared<const OtherPayload>()}};
  const Decision d = agent.Step(ObservationOf(self, true, inbox));
  EXPECT_EQ(agent.estimate_m(), (Vec3{1, 2, 3}));
  EXPECT_EQ(Broadcast(d).estimate_m, (Vec3{1, 2, 3}));
}

TEST(RendezvousAgentTest, BetweenRoundsKeepsEstimateAndFliesToIt) {
  RendezvousAgent agent({});
  agent.Reset(Context(0));
  const VehicleState self = StateAt(0, {0, 0, 0});
  agent.Step(ObservationOf(self, true, {}));
  const std::vector<Message> inbox = {FromEstimate(1, {0, 20, 0})};
  agent.Step(ObservationOf(self, true, inbox));
  ASSERT_EQ(agent.estimate_m(), (Vec3{0, 10, 0}));
  // mid-round: no averaging even if an inbox is shown, no broadcast, turn toward +y
  const Decision d = agent.Step(ObservationOf(self, false, inbox));
  EXPECT_EQ(agent.estimate_m(), (Vec3{0, 10, 0}));
  EXPECT_EQ(d.broadcast, nullptr);
  EXPECT_GT(d.command.yaw_rate_rad_s, 0.0);
  EXPECT_FALSE(d.at_goal);
}

TEST(RendezvousAgentTest, AtGoalOnceAtTheEstimate) {
  RendezvousAgent agent({});
  agent.Reset(Context(0));
  const Decision d = agent.Step(ObservationOf(StateAt(0, {1, 1, 1}), true, {}));
  EXPECT_TRUE(d.at_goal);
}

TEST(RendezvousAgentTest, ResetForgetsTheEstimate) {
  RendezvousAgent agent({});
  agent.Reset(Context(0));
  agent.Step(ObservationOf(StateAt(0, {1, 2, 3}), true, {}));
  agent.Reset(Context(0));
  EXPECT_FALSE(agent.has_estimate());
  agent.Step(ObservationOf(StateAt(0, {7, 8, 9}), true, {}));
  EXPECT_EQ(agent.estimate_m(), (Vec3{7, 8, 9}));
}

// four agents on a path graph, messages delivered by hand one round late as the engine does:
// the estimates agree
TEST(RendezvousAgentTest, EstimatesAgreeOverRoundsOnAPath) {
  const std::vector<Vec3> positions = {{0, 0, 0}, {10, 0, 0}, {20, 5, 0}, {30, 0, 8}};
  const std::vector<std::vector<size_t>> neighbours = {{1}, {0, 2}, {1, 3}, {2}};
  std::vector<std::unique_ptr<RendezvousAgent>> agents;
  for (uint32_t i = 0; i < positions.size(); ++i) {
    agents.push_back(std::make_unique<RendezvousAgent>(RendezvousParams{}));
    agents.back()->Reset(Context(i));
  }
  std::vector<std::shared_ptr<const MessagePayload>> sent(positions.size());
  for (int round = 0; round < 200; ++round) {
    std::vector<std::shared_ptr<const MessagePayload>> next(positions.size());
    for (size_t i = 0; i < agents.size(); ++i) {
      std::vector<Message> inbox;
      for (size_t j : neighbours[i]) {
        if (sent[j]) inbox.push_back({VehicleId{static_cast<uint32_t>(j)}, sent[j]});
      }
      const VehicleState self = StateAt(static_cast<uint32_t>(i), positions[i]);
      next[i] = agents[i]->Step(ObservationOf(self, true, inbox)).broadcast;
    }
    sent = next;
  }
  for (const auto& a : agents) {
    EXPECT_LT(Distance(a->estimate_m(), agents[0]->estimate_m()), 1e-9);
    EXPECT_GT(a->estimate_m().x, 0.0);
    EXPECT_LT(a->estimate_m().x, 30.0);
  }
}

// a snapshot of n vehicles at positions, with the agents' estimates seeded at `estimates`
struct Fixture {
  Snapshot snapshot;
  std::vector<std::unique_ptr<RendezvousAgent>> agents;
  std::vector<Agent*> pointers;

  Fixture(const std::vector<Vec3>& positions, const std::vector<Vec3>& estimates) {
    for (uint32_t i = 0; i < positions.size(); ++i) {
      snapshot.vehicles.push_back(StateAt(i, positions[i]));
      agents.push_back(std::make_unique<RendezvousAgent>(RendezvousParams{}));
      agents.back()->Reset(Context(i));
      // seeding at the estimate position makes the estimate exactly that point
      agents.back()->Step(ObservationOf(StateAt(i, estimates[i]), true, {}));
      pointers.push_back(agents.back().get());
    }
  }
};

TEST(RendezvousAlgorithmTest, RoundsArePeriodic) {
  RendezvousParams p;
  p.comm_period_s = 0.25;
  RendezvousAlgorithm alg(p);
  EXPECT_EQ(alg.Rounds().kind, RoundRule::Kind::kPeriodic);
  EXPECT_DOUBLE_EQ(alg.Rounds().period_s, 0.25);
  EXPECT_NE(dynamic_cast<RendezvousAgent*>(alg.MakeAgent(VehicleId{0}).get()), nullptr);
}

TEST(RendezvousAlgorithmTest, MeasuresLiveVehiclesOnly) {
  Fixture f({{0, 0, 0}, {6, 0, 0}, {0, 6, 0}, {500, 500, 500}},
            {{1, 0, 0}, {3, 0, 0}, {2, 3, 0}, {900, 0, 0}});
  f.snapshot.vehicles[3].alive = false;
  f.snapshot.links = {{0, 1}, {0, 2}};
  const RendezvousMeasures m = RendezvousAlgorithm::Measure(f.snapshot, f.pointers);
  EXPECT_EQ(m.live, 3u);
  EXPECT_EQ(m.links, 2u);
  // centroid (2, 2, 0): farthest vehicle at distance sqrt(16 + 4)
  EXPECT_NEAR(m.max_to_centroid_m, std::sqrt(20.0), 1e-12);
  // estimate mean (2, 1, 0): farthest estimate (2, 3, 0) at 2
  EXPECT_NEAR(m.estimate_spread_m, 2.0, 1e-12);
}

TEST(RendezvousAlgorithmTest, FinishesWhenMetAndSummarizes) {
  RendezvousParams p;
  p.meet_radius_m = 5.0;
  RendezvousAlgorithm alg(p);
  EXPECT_EQ(alg.MetricColumns(),
            (std::vector<std::string>{"estimate_spread_m", "max_to_centroid_m", "links"}));

  // far apart: not met
  Fixture far({{0, 0, 0}, {20, 0, 0}}, {{0, 0, 0}, {20, 0, 0}});
  far.snapshot.time_s = 1.0;
  std::vector<double> row;
  alg.EndRound(far.snapshot, far.pointers, row);
  ASSERT_EQ(row.size(), 3u);
  EXPECT_DOUBLE_EQ(row[0], 10.0);
  EXPECT_DOUBLE_EQ(row[1], 10.0);
  EXPECT_FALSE(alg.Finished());
  EXPECT_FALSE(alg.Success());

  // vehicles close but estimates still apart: not met either
  Fixture split({{0, 0, 0}, {2, 0, 0}}, {{-10, 0, 0}, {10, 0, 0}});
  row.clear();
  alg.EndRound(split.snapshot, split.pointers, row);
  EXPECT_FALSE(alg.Finished());

  // both within the meet radius: met at this round's time
  Fixture near({{0, 0, 0}, {4, 0, 0}}, {{1, 0, 0}, {2, 0, 0}});
  near.snapshot.time_s = 7.5;
  row.clear();
  alg.EndRound(near.snapshot, near.pointers, row);
  EXPECT_TRUE(alg.Finished());
  EXPECT_TRUE(alg.Success());

  const Summary s = alg.Summarize();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].first, "met");
  EXPECT_EQ(std::get<bool>(s[0].second), true);
  EXPECT_EQ(s[1].first, "final_spread_m");
  EXPECT_DOUBLE_EQ(std::get<double>(s[1].second), 0.5);
  EXPECT_EQ(s[3].first, "time_to_meet_s");
  EXPECT_DOUBLE_EQ(std::get<double>(s[3].second), 7.5);

  const Overlay o = alg.Draw(near.snapshot);
  ASSERT_EQ(o.points.size(), 2u);
  EXPECT_EQ(o.points[0].style, OverlayPoint::Style::kGoal);
  EXPECT_EQ(o.points[1].position_m, (Vec3{2, 0, 0}));
  EXPECT_EQ(o.headline, "spread 0.5 m");
}

TEST(RendezvousAlgorithmTest, NotMetReportsMinusOne) {
  RendezvousAlgorithm alg({});
  Fixture far({{0, 0, 0}, {50, 0, 0}}, {{0, 0, 0}, {50, 0, 0}});
  std::vector<double> row;
  alg.EndRound(far.snapshot, far.pointers, row);
  const Summary s = alg.Summarize();
  EXPECT_EQ(std::get<bool>(s[0].second), false);
  EXPECT_DOUBLE_EQ(std::get<double>(s[3].second), -1.0);
}

TEST(RendezvousAlgorithmTest, MeetRadiusMustHoldALoiterOrbit) {
  const AlgorithmInfo info = RendezvousAlgorithmInfo();
  ParamSet params = DefaultParams(info.params);
  RunContext run;
  // a vehicle that cannot stop: loiter radius 1.5·v_min / r_max = 1.5 m, arrival radius 2 m
  run.world.profile.v_min_m_s = 2.0;
  run.world.profile.r_max_rad_s = 2.0;
  EXPECT_NE(info.make(params, run), nullptr);
  params.Set("meet_radius_m", 1.9);
  try {
    info.make(params, run);
    ADD_FAILURE() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key, "meet_radius_m");
  }
}

}  // namespace
}  // namespace swarm3d::controllers
