#include "engine/world.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "engine/rng.h"

namespace swarm3d::engine {
namespace {

constexpr double kPi = 3.14159265358979323846;

// a test agent whose decision is a function of its observation
class FnAgent : public Agent {
 public:
  explicit FnAgent(std::function<Decision(const Observation&)> fn) : fn_(std::move(fn)) {}
  void Reset(const AgentContext&) override {}
  Decision Step(const Observation& o) override {
    ++steps;
    return fn_(o);
  }
  int steps = 0;

 private:
  std::function<Decision(const Observation&)> fn_;
};

// random, often wild commands (NaN and ±infinity included) from the agent's own stream
class RandomAgent : public Agent {
 public:
  RandomAgent(uint64_t seed, uint32_t id) : rng_(seed, 0, StreamKind::kAgent, id) {}
  void Reset(const AgentContext&) override {}
  Decision Step(const Observation&) override {
    Decision d;
    d.command = {Wild(12.0), Wild(4.0), Wild(4.0)};
    return d;
  }

 private:
  double Wild(double scale) {
    const double u = rng_.Uniform();
    if (u < 0.02) return std::numeric_limits<double>::quiet_NaN();
    if (u < 0.04) return std::numeric_limits<double>::infinity();
    if (u < 0.06) return -std::numeric_limits<double>::infinity();
    return rng_.Uniform(-scale, scale);
  }
  Rng rng_;
};

// steers its heading toward a fixed point at full speed (presses into walls and corners)
Decision SteerAt(const Observation& o, const Vec3& aim, const VehicleProfile& p) {
  double yaw = 0, pitch = 0;
  HeadingAngles(aim - o.self.pose.position_m, yaw, pitch);
  Decision d;
  d.command.speed_m_s = p.v_max_m_s;
  d.command.yaw_rate_rad_s = 5.0 * WrapAngle(yaw - o.self.pose.yaw_rad);
  d.command.pitch_rate_rad_s = 5.0 * (pitch - o.self.pose.pitch_rad);
  return d;
}

// a decision that flies cmd and keeps the other fields at their defaults
Decision Fly(double speed_m_s, double pitch_rate_rad_s, double yaw_rate_rad_s) {
  Decision d;
  d.command = {speed_m_s, pitch_rate_rad_s, yaw_rate_rad_s};
  return d;
}

struct Fleet {
  std::vector<std::unique_ptr<Agent>> owned;
  std::vector<Agent*> agents;
  void Add(std::unique_ptr<Agent> a) {
    agents.push_back(a.get());
    owned.push_back(std::move(a));
  }
  template <typename A>
  A& at(size_t i) {
    return static_cast<A&>(*owned[i]);
  }
};

Fleet FnFleet(uint32_t n, const std::function<Decision(const Observation&)>& fn) {
  Fleet f;
  for (uint32_t i = 0; i < n; ++i) f.Add(std::make_unique<FnAgent>(fn));
  return f;
}

WorldConfig ListWorld(const std::vector<Vec3>& positions, const VehicleProfile& profile,
                      const Box& region = {{-200, -200, -200}, {200, 200, 200}}) {
  WorldConfig c;
  c.region = region;
  c.vehicle_count = static_cast<uint32_t>(positions.size());
  c.profile = profile;
  c.placement.kind = PlacementConfig::Kind::kList;
  c.placement.positions_m = positions;
  c.placement.random_heading = false;
  c.placement.yaw_rad = 0.0;
  return c;
}

const RoundRule kEveryTick{RoundRule::Kind::kPeriodic, 0.01, 60.0};

TEST(World, ConstantCommandFliesStraightAtVTimesT) {
  // fixed wing starts at v_min = 2 m/s: a constant 2 m/s command is v·t exactly
  const VehicleProfile& p = *FindProfile("fixed_wing");
  World world(ListWorld({{0, 0, 0}}, p), kEveryTick);
  Fleet f = FnFleet(1, [](const Observation&) { return Fly(2.0, 0, 0); });
  for (int k = 0; k < 1000; ++k) world.Tick(f.agents);
  const VehicleState& s = world.snapshot().vehicles[0];
  EXPECT_NEAR(s.pose.position_m.x, 2.0 * 10.0, 1e-3);
  EXPECT_NEAR(s.pose.position_m.y, 0.0, 1e-6);
  EXPECT_NEAR(s.pose.position_m.z, 0.0, 1e-6);
  EXPECT_NEAR(s.speed_m_s, 2.0, 1e-3);
  EXPECT_NEAR(s.path_length_m, 20.0, 1e-3);
  EXPECT_DOUBLE_EQ(world.time_s(), 10.0);
}

TEST(World, AccelerationFromRestFollowsTheClosedForm) {
  // quadrotor from rest, a_max 4: d = v·t − v²/(2a) once at speed (plus half a tick of ramp)
  const VehicleProfile& p = *FindProfile("quadrotor");
  WorldConfig c = ListWorld({{0, 0, 0}}, p);
  c.placement.yaw_rad = kPi / 2;  // along +y
  World world(c, kEveryTick);
  Fleet f = FnFleet(1, [](const Observation&) { return Fly(3.0, 0, 0); });
  for (int k = 0; k < 500; ++k) world.Tick(f.agents);
  const double v = 3.0, a = 4.0, t = 5.0, dt = 0.01;
  const double expected = v * t - v * v / (2 * a) + 0.5 * v * dt;  // discrete ramp sum
  EXPECT_NEAR(world.snapshot().vehicles[0].pose.position_m.y, expected, 1e-3);
  EXPECT_NEAR(world.snapshot().vehicles[0].pose.position_m.x, 0.0, 1e-5);
}

TEST(World, ConstantYawRateFliesACircleOfRadiusVOverR) {
  for (const char* name : {"fixed_wing", "torpedo_auv"}) {
    const VehicleProfile& p = *FindProfile(name);
    SCOPED_TRACE(name);
    const double v = p.v_min_m_s, r = 0.8 * p.r_max_rad_s;
    World world(ListWorld({{10, -5, 3}}, p), kEveryTick);
    Fleet f = FnFleet(1, [&](const Observation&) { return Fly(v, 0, r); });
    // the centre is R to the left of the start heading (+x): (10, −5 + R, 3)
    const double radius = v / r;
    const Vec3 centre{10, -5 + radius, 3};
    const int ticks = static_cast<int>(2 * kPi / r / 0.01);
    for (int k = 0; k < ticks; ++k) {
      world.Tick(f.agents);
      const Vec3 q = world.snapshot().vehicles[0].pose.position_m;
      EXPECT_NEAR(q.z, 3.0, 1e-5);
      // the discrete path is a polygon on the circle, shifted by at most half a step
      ASSERT_NEAR(Distance(q, centre), radius, 0.5 * v * 0.01 + 1e-3) << "tick " << k;
    }
    EXPECT_NEAR(Distance(world.snapshot().vehicles[0].pose.position_m, {10, -5, 3}), 0.0, 0.05);
  }
}

TEST(World, LimitsAreNeverExceededUnderRandomCommands) {
  for (const VehicleProfile& p : BuiltinProfiles()) {
    SCOPED_TRACE(p.name);
    WorldConfig c = ListWorld({}, p);
    c.placement = {};
    c.placement.box = {{-10, -10, -10}, {10, 10, 10}};
    c.vehicle_count = 6;
    World world(c, kEveryTick);
    Fleet f;
    for (uint32_t i = 0; i < 6; ++i) f.Add(std::make_unique<RandomAgent>(77, i));
    std::vector<VehicleState> before = world.snapshot().vehicles;
    const double dt = 0.01, tol = 2e-3;  // float positions: achieved speed to ~1e-3 m/s
    for (int k = 0; k < 1000; ++k) {
      world.Tick(f.agents);
      for (size_t i = 0; i < 6; ++i) {
        const VehicleState& s = world.snapshot().vehicles[i];
        const VehicleState& b = before[i];
        ASSERT_LE(s.speed_m_s, p.v_max_m_s + tol);
        ASSERT_GE(s.speed_m_s, (k == 0 ? 0.0 : p.v_min_m_s) - tol);
        if (k > 0) {
          ASSERT_LE(std::abs(s.speed_m_s - b.speed_m_s), p.a_max_m_s2 * dt + tol);
        }
        const double dpitch = s.pose.pitch_rad - b.pose.pitch_rad;
        const double dyaw = WrapAngle(s.pose.yaw_rad - b.pose.yaw_rad);
        ASSERT_LE(std::abs(dpitch), p.q_max_rad_s * dt * (1 + 1e-9));
        ASSERT_LE(std::abs(dyaw), p.r_max_rad_s * dt * (1 + 1e-9));
        ASSERT_LE(std::abs(s.pose.pitch_rad), p.pitch_limit_rad);
        if (std::isfinite(p.u_max_rad_s)) {
          const double cp = std::cos(b.pose.pitch_rad);
          ASSERT_LE(std::hypot(dpitch, cp * dyaw) / dt, p.u_max_rad_s * (1 + 1e-9));
        }
      }
      before = world.snapshot().vehicles;
    }
  }
}

TEST(World, NoVehicleLeavesTheRegionEvenPressedAtWallsAndCorners) {
  const Box region{{0, 0, 0}, {12, 10, 8}};
  for (const VehicleProfile& p : BuiltinProfiles()) {
    SCOPED_TRACE(p.name);
    // four vehicles aim past corners and faces, four fly random commands
    const std::vector<Vec3> aims{{50, 50, 50}, {-50, -50, -50}, {6, 5, 100}, {-100, 5, 4}};
    WorldConfig c = ListWorld(
        {{2, 2, 2}, {10, 8, 6}, {6, 5, 4}, {3, 7, 5}, {4, 4, 4}, {8, 6, 3}, {5, 2, 6}, {9, 3, 2}},
        p, region);
    World world(c, kEveryTick);
    Fleet f;
    for (const Vec3& aim : aims) {
      f.Add(std::make_unique<FnAgent>(
          [aim, &p](const Observation& o) { return SteerAt(o, aim, p); }));
    }
    for (uint32_t i = 4; i < 8; ++i) f.Add(std::make_unique<RandomAgent>(5, i));
    double deepest_m = 0;  // deepest penetration of a sphere into a wall
    for (int k = 0; k < 3000; ++k) {
      world.Tick(f.agents);
      for (const VehicleState& s : world.snapshot().vehicles) {
        ASSERT_TRUE(region.Contains(s.pose.position_m))
            << "tick " << k << " vehicle " << s.id.value;
        const Vec3 q = s.pose.position_m;
        const double clearance =
            std::min({q.x - region.min.x, region.max.x - q.x, q.y - region.min.y,
                      region.max.y - q.y, q.z - region.min.z, region.max.z - q.z});
        deepest_m = std::max(deepest_m, p.radius_m - clearance);
      }
    }
    // contacts allow a small overlap, never more than a fraction of the radius
    EXPECT_LT(deepest_m, 0.5 * p.radius_m);
    // the corner seekers really got there
    const Vec3 corner = world.snapshot().vehicles[0].pose.position_m;
    EXPECT_LT(Distance(corner, region.max), 2.0 * p.radius_m * std::sqrt(3.0));
  }
}

// a broadcast carrying its sender and round
struct RoundMessage : MessagePayload {
  RoundMessage(uint32_t f, uint64_t r) : from(f), round(r) {}
  uint32_t from;
  uint64_t round;
};

TEST(World, MessagesBroadcastInRoundKArriveInRoundKPlusOne) {
  std::vector<Vec3> positions;
  for (int i = 0; i < 5; ++i) positions.push_back({1.0 * i, 0, 0});
  WorldConfig c = ListWorld(positions, *FindProfile("quadrotor"));
  c.comms.range_m = 50;
  World world(c, {RoundRule::Kind::kPeriodic, 0.05, 60.0});  // a round every 5 ticks
  int round_starts = 0, checked = 0;
  uint64_t last_round = 0;
  Fleet f = FnFleet(5, [&](const Observation& o) {
    Decision d;
    d.command = {0, 0, 0};
    if (!o.round_start) {
      EXPECT_TRUE(o.inbox.empty());
      return d;
    }
    ++round_starts;
    last_round = o.round;
    EXPECT_EQ(o.tick, o.round * 5);
    EXPECT_EQ(o.inbox.size(), o.round == 0 ? 0u : 4u);
    uint32_t prev_from = 0;
    for (size_t m = 0; m < o.inbox.size(); ++m) {
      const auto& msg = static_cast<const RoundMessage&>(*o.inbox[m].payload);
      EXPECT_EQ(msg.round + 1, o.round);
      EXPECT_EQ(msg.from, o.inbox[m].from.value);
      EXPECT_NE(msg.from, o.self.id.value);
      if (m > 0) {
        EXPECT_GT(msg.from, prev_from);  // sender id order
      }
      prev_from = msg.from;
      ++checked;
    }
    d.broadcast = std::make_shared<RoundMessage>(o.self.id.value, o.round);
    return d;
  });
  int ended = 0;
  for (int k = 0; k < 50; ++k) {
    world.Tick(f.agents);
    ended += world.round_ended();
    EXPECT_EQ(world.round_ended(), (k + 1) % 5 == 0);
  }
  EXPECT_EQ(ended, 10);
  EXPECT_EQ(world.rounds_completed(), 10u);
  EXPECT_EQ(round_starts, 50);
  EXPECT_EQ(last_round, 9u);
  EXPECT_EQ(checked, 9 * 5 * 4);
  EXPECT_EQ(world.snapshot().links.size(), 10u);  // complete graph on 5
}

TEST(World, OnlyNeighboursWithinCommRangeHearEachOther) {
  WorldConfig c = ListWorld({{0, 0, 0}, {9, 0, 0}, {20, 0, 0}}, *FindProfile("quadrotor"));
  c.comms.range_m = 10;
  World world(c, kEveryTick);
  std::vector<std::vector<uint32_t>> heard(3);
  Fleet f = FnFleet(3, [&](const Observation& o) {
    for (const auto& m : o.inbox) heard[o.self.id.value].push_back(m.from.value);
    Decision d;
    d.broadcast = std::make_shared<RoundMessage>(o.self.id.value, o.round);
    return d;
  });
  world.Tick(f.agents);
  world.Tick(f.agents);
  EXPECT_EQ(heard[0], std::vector<uint32_t>{1});
  EXPECT_EQ(heard[1], std::vector<uint32_t>{0});
  EXPECT_TRUE(heard[2].empty());
}

TEST(World, MessageLossRateMatchesItsProbability) {
  std::vector<Vec3> positions;
  for (int i = 0; i < 20; ++i) positions.push_back({0.7 * i, 0, 0});
  for (double loss : {0.0, 0.3, 1.0}) {
    SCOPED_TRACE(loss);
    WorldConfig c = ListWorld(positions, *FindProfile("hovering_auv"));
    c.comms.loss = loss;
    World world(c, kEveryTick);
    int64_t received = 0;
    Fleet f = FnFleet(20, [&](const Observation& o) {
      received += static_cast<int64_t>(o.inbox.size());
      Decision d;
      d.broadcast = std::make_shared<RoundMessage>(o.self.id.value, o.round);
      return d;
    });
    const int rounds = 60;
    for (int k = 0; k < rounds; ++k) world.Tick(f.agents);
    const double sent = 20.0 * 19.0 * (rounds - 1);
    const double p = 1.0 - loss;
    // binomial: within 4 standard deviations
    EXPECT_NEAR(static_cast<double>(received), sent * p,
                4.0 * std::sqrt(sent * p * (1 - p)) + 1e-9);
  }
}

TEST(World, AFailedVehicleStopsAndFallsSilent) {
  // far enough apart that no live vehicle reaches (and pushes) the failed one
  WorldConfig c = ListWorld({{0, 0, 0}, {10, 10, 0}, {20, 0, 0}}, *FindProfile("quadrotor"));
  c.comms.failures.at = {{VehicleId{1}, 0.5}};
  World world(c, kEveryTick);
  int heard_from_1_after = 0;
  Fleet f = FnFleet(3, [&](const Observation& o) {
    for (const auto& m : o.inbox) {
      if (m.from.value == 1 && o.time_s > 0.5 + 1e-9) ++heard_from_1_after;
    }
    Decision d;
    d.command = {1.0, 0, 0.3};
    d.broadcast = std::make_shared<RoundMessage>(o.self.id.value, o.round);
    return d;
  });
  Vec3 frozen;
  for (int k = 0; k < 200; ++k) {
    world.Tick(f.agents);
    if (k == 50) frozen = world.snapshot().vehicles[1].pose.position_m;
    if (k > 50) {
      EXPECT_EQ(world.snapshot().vehicles[1].pose.position_m, frozen);
      EXPECT_EQ(world.snapshot().vehicles[1].speed_m_s, 0.0);
    }
  }
  EXPECT_FALSE(world.snapshot().vehicles[1].alive);
  EXPECT_TRUE(world.snapshot().vehicles[0].alive);
  EXPECT_EQ(world.live_count(), 2u);
  EXPECT_EQ(f.at<FnAgent>(1).steps, 50);  // ticks 0..49 start before 0.5 s
  EXPECT_EQ(f.at<FnAgent>(0).steps, 200);
  EXPECT_EQ(heard_from_1_after, 0);
  // the failed vehicle has left the graph
  for (const auto& link : world.snapshot().links) {
    EXPECT_NE(link.first, 1u);
    EXPECT_NE(link.second, 1u);
  }
}

TEST(World, RandomFailuresStopAtTheirMaximum) {
  WorldConfig c = ListWorld({}, *FindProfile("quadrotor"));
  c.placement = {};
  c.vehicle_count = 10;
  c.comms.failures.random_rate_per_s = 2.0;
  c.comms.failures.random_max = 3;
  World world(c, kEveryTick);
  Fleet f = FnFleet(10, [](const Observation&) { return Decision{}; });
  for (int k = 0; k < 500; ++k) world.Tick(f.agents);
  EXPECT_EQ(world.live_count(), 7u);
}

TEST(World, AllDoneNeedsEveryLiveAgentDone) {
  WorldConfig c = ListWorld({{0, 0, 0}, {5, 0, 0}}, *FindProfile("quadrotor"));
  c.comms.failures.at = {{VehicleId{1}, 0.1}};
  World world(c, kEveryTick);
  Fleet f;
  f.Add(std::make_unique<FnAgent>([](const Observation&) {
    Decision d;
    d.done = true;
    return d;
  }));
  f.Add(std::make_unique<FnAgent>([](const Observation&) { return Decision{}; }));
  world.Tick(f.agents);
  EXPECT_FALSE(world.all_done());
  for (int k = 0; k < 10; ++k) world.Tick(f.agents);  // vehicle 1 has failed: only 0 counts
  EXPECT_TRUE(world.all_done());
}

TEST(World, ArrivalRoundsEndWhenEveryLiveAgentIsAtGoal) {
  WorldConfig c = ListWorld({{0, 0, 0}, {5, 0, 0}}, *FindProfile("quadrotor"));
  World world(c, {RoundRule::Kind::kArrival, 0.01, 0.2});
  // agent 1 reaches its goal on the third tick of every round; agent 0 is always there
  int ticks_in_round = 0;
  Fleet f;
  f.Add(std::make_unique<FnAgent>([](const Observation&) { return Decision{}; }));
  f.Add(std::make_unique<FnAgent>([&](const Observation& o) {
    ticks_in_round = o.round_start ? 1 : ticks_in_round + 1;
    Decision d;
    d.at_goal = ticks_in_round >= 3;
    return d;
  }));
  for (int k = 0; k < 30; ++k) {
    world.Tick(f.agents);
    EXPECT_EQ(world.round_ended(), (k + 1) % 3 == 0) << k;
  }
  EXPECT_EQ(world.rounds_completed(), 10u);
  // a round nobody finishes ends at the timeout (0.2 s = 20 ticks)
  World slow(c, {RoundRule::Kind::kArrival, 0.01, 0.2});
  Fleet never = FnFleet(2, [](const Observation&) {
    Decision d;
    d.at_goal = false;
    return d;
  });
  for (int k = 0; k < 40; ++k) slow.Tick(never.agents);
  EXPECT_EQ(slow.rounds_completed(), 2u);
}

TEST(World, TargetsWithinSensingRangeAreFoundOnceAndSighted) {
  WorldConfig c = ListWorld({{0, 0, 0}, {0, 30, 0}}, *FindProfile("fixed_wing"));
  c.sensing.range_m = 5;
  c.targets.layout = TargetsConfig::Layout::kList;
  c.targets.positions_m = {{20, 0, 0}, {-100, -100, -100}, {1, 30, 0}};
  World world(c, kEveryTick);
  // target 2 is within R_s of vehicle 1 from the start
  EXPECT_TRUE(world.snapshot().targets[2].found);
  EXPECT_EQ(world.snapshot().targets[2].found_by.value, 1u);
  EXPECT_EQ(world.snapshot().targets[2].first_detect_time_s, 0.0);
  int first_sighting_tick = -1;
  Fleet f;
  f.Add(std::make_unique<FnAgent>([&](const Observation& o) {
    for (const auto& s : o.sightings) {
      EXPECT_EQ(s.id.value, 0u);
      if (first_sighting_tick < 0) first_sighting_tick = static_cast<int>(o.tick);
    }
    return Fly(2.0, 0, 0);
  }));
  f.Add(std::make_unique<FnAgent>([](const Observation& o) {
    // sightings are of the position this observation reports
    const bool near = Distance(o.self.pose.position_m, {1, 30, 0}) <= 5.0;
    EXPECT_EQ(o.sightings.size(), near ? 1u : 0u) << o.tick;
    return Fly(2.0, 0, 0);
  }));
  for (int k = 0; k < 900; ++k) world.Tick(f.agents);
  // vehicle 0 at 2 m/s reaches x = 15 (R_s short of the target) after 7.5 s
  const TargetState& t = world.snapshot().targets[0];
  EXPECT_TRUE(t.found);
  EXPECT_EQ(t.found_by.value, 0u);
  EXPECT_NEAR(t.first_detect_time_s, 7.5, 0.011);
  EXPECT_NEAR(first_sighting_tick, 750, 1);
  EXPECT_FALSE(world.snapshot().targets[1].found);
  EXPECT_EQ(world.snapshot().targets[1].first_detect_time_s, -1);
}

TEST(World, AtVerticesDetectionOnlyWhenTheAgentIsAtItsGoal) {
  WorldConfig c = ListWorld({{0, 0, 0}}, *FindProfile("quadrotor"));
  c.sensing.range_m = 5;
  c.sensing.detect = DetectMode::kAtVertices;
  c.targets.layout = TargetsConfig::Layout::kList;
  c.targets.positions_m = {{1, 0, 0}};
  World world(c, kEveryTick);
  EXPECT_FALSE(world.snapshot().targets[0].found);  // no decision yet: not at a vertex
  bool at_goal = false;
  size_t sightings_seen = 0;
  Fleet f = FnFleet(1, [&](const Observation& o) {
    sightings_seen += o.sightings.size();
    Decision d;
    d.at_goal = at_goal;
    return d;
  });
  for (int k = 0; k < 20; ++k) world.Tick(f.agents);
  EXPECT_FALSE(world.snapshot().targets[0].found);
  EXPECT_EQ(sightings_seen, 0u);
  at_goal = true;
  world.Tick(f.agents);
  EXPECT_TRUE(world.snapshot().targets[0].found);
  world.Tick(f.agents);
  EXPECT_EQ(sightings_seen, 1u);
}

TEST(World, ContactOnsetsAreCountedWithAndWithoutPhysicalCollisions) {
  for (bool physical : {false, true}) {
    SCOPED_TRACE(physical);
    WorldConfig c = ListWorld({{0, 0, 0}, {10, 0, 0}}, *FindProfile("quadrotor"));
    c.physical_collisions = physical;
    World world(c, kEveryTick);
    Fleet f;
    f.Add(std::make_unique<FnAgent>([](const Observation&) { return Fly(2.0, 0, 0); }));
    f.Add(std::make_unique<FnAgent>([](const Observation& o) {
      // turn in place to face −x, then fly at vehicle 0
      const double error = WrapAngle(kPi - o.self.pose.yaw_rad);
      return Fly(std::abs(error) < 0.01 ? 2.0 : 0.0, 0, 3.0 * error);
    }));
    double closest_m = 1e9;
    for (int k = 0; k < 600; ++k) {
      world.Tick(f.agents);
      const auto& v = world.snapshot().vehicles;
      closest_m = std::min(closest_m, Distance(v[0].pose.position_m, v[1].pose.position_m));
    }
    EXPECT_EQ(world.snapshot().collisions, 1u);
    if (physical) {
      EXPECT_GT(closest_m, 2 * 0.3 - 0.05);  // Bullet keeps the spheres (nearly) apart
    } else {
      EXPECT_LT(closest_m, 0.05);  // they fly through each other
    }
  }
}

WorldConfig DeterminismWorld() {
  WorldConfig c;
  c.seed = 2026;
  c.region = {{0, 0, 0}, {30, 30, 20}};
  c.vehicle_count = 8;
  c.profile = *FindProfile("quadrotor");
  c.placement.box = c.region;
  c.placement.min_spacing_m = 2.0;
  c.physical_collisions = true;
  c.comms.range_m = 12;
  c.comms.loss = 0.2;
  c.comms.failures.random_rate_per_s = 0.1;
  c.comms.failures.random_max = 2;
  c.sensing.range_m = 4;
  c.targets.static_count = 3;
  c.targets.moving_count = 2;
  c.targets.intruder_count = 1;
  return c;
}

uint64_t RunDeterminism() {
  World world(DeterminismWorld(), {RoundRule::Kind::kPeriodic, 0.1, 60.0});
  Fleet f;
  for (uint32_t i = 0; i < 8; ++i) f.Add(std::make_unique<RandomAgent>(2026, i));
  for (int k = 0; k < 600; ++k) world.Tick(f.agents);
  return world.StateHash();
}

TEST(World, SameSeedGivesTheSameStateHashAndTheGoldenOne) {
  const uint64_t a = RunDeterminism();
  EXPECT_EQ(a, RunDeterminism());
  // golden: change only on purpose (a deliberate change to the engine's results), and say why in
  // the commit. regenerate by running this test and copying the hash it prints.
  constexpr uint64_t kGolden = 0xe0ea925cc39ae47f;
  EXPECT_EQ(a, kGolden) << "state hash 0x" << std::hex << a;
  WorldConfig other = DeterminismWorld();
  other.seed = 2027;
  World w(other, kEveryTick);
  World v(DeterminismWorld(), kEveryTick);
  EXPECT_NE(w.StateHash(), v.StateHash());
}

// RandomAgent's commands, and a running hash of everything it is shown each tick
class WitnessAgent : public Agent {
 public:
  WitnessAgent(uint64_t seed, uint32_t id) : random_(seed, id) {}
  void Reset(const AgentContext&) override {}
  Decision Step(const Observation& o) override {
    auto mix = [this](double v) {
      uint64_t state = hash ^ std::bit_cast<uint64_t>(v);
      hash = SplitMix64(state);
    };
    auto mix3 = [&](const Vec3& v) { mix(v.x), mix(v.y), mix(v.z); };
    mix3(o.self.pose.position_m);
    mix(o.self.speed_m_s);
    for (const TargetSighting& t : o.sightings) mix(t.id.value), mix3(t.position_m);
    for (const ProximitySighting& p : o.proximity)
      mix3(p.relative_position_m), mix3(p.relative_velocity_m_s);
    for (const WallSighting& w : o.walls) mix3(w.inward_normal), mix(w.distance_m);
    for (const Message& m : o.inbox) mix(m.from.value);
    Decision d = random_.Step(o);
    if (o.round_start) d.broadcast = std::make_shared<MessagePayload>();
    return d;
  }
  uint64_t hash = 0;

 private:
  RandomAgent random_;
};

// everything a run of a crowded world shows: state, counters, targets, what each agent saw
std::vector<uint64_t> CrowdRun(unsigned threads, uint32_t static_targets, double noise_m) {
  WorldConfig c;
  c.seed = 11;
  c.region = {{0, 0, 0}, {14, 14, 7}};
  c.vehicle_count = 200;
  c.profile = *FindProfile("quadrotor");
  c.placement.box = c.region;
  c.placement.min_spacing_m = 0.8;
  c.comms.range_m = 6;
  c.comms.loss = 0.1;
  c.comms.failures.random_rate_per_s = 0.5;
  c.comms.failures.random_max = 10;
  c.sensing.range_m = 3;
  c.sensing.proximity_noise_m = noise_m;
  c.sensing.proximity_range_m = 2.0;
  c.targets.static_count = static_targets;
  c.targets.moving_count = 4;
  World world(c, {RoundRule::Kind::kPeriodic, 0.05, 60.0}, threads);
  world.set_measured_threads(false);  // every tick on the pool, however fast one thread is
  Fleet f;
  for (uint32_t i = 0; i < c.vehicle_count; ++i) f.Add(std::make_unique<WitnessAgent>(11, i));
  for (int k = 0; k < 150; ++k) world.Tick(f.agents);
  const Snapshot& s = world.snapshot();
  std::vector<uint64_t> out = {world.StateHash(), s.collisions, s.wall_contacts,
                               std::bit_cast<uint64_t>(s.min_separation_m)};
  for (const TargetState& t : s.targets)
    out.push_back(t.found_by.value ^ (t.first_detect_round << 32));
  for (uint32_t i = 0; i < c.vehicle_count; ++i) out.push_back(f.at<WitnessAgent>(i).hash);
  return out;
}

TEST(World, AnyThreadCountSensesMovesAndCountsTheSame) {
  // 200 quadrotors flying wild commands in a small box: contacts, wall contacts, failures, lost
  // messages, targets by grid (40) and by direct scan (6), proximity noise off and on
  for (const auto& [targets, noise] : {std::pair{40u, 0.0}, std::pair{2u, 0.05}}) {
    SCOPED_TRACE(targets);
    const std::vector<uint64_t> one = CrowdRun(1, targets, noise);
    EXPECT_GT(one[1], 0u) << "the crowd should collide";
    EXPECT_GT(one[2], 0u) << "and touch the walls";
    for (unsigned threads : {2u, 3u})
      EXPECT_EQ(CrowdRun(threads, targets, noise), one) << threads << " threads";
  }
}

TEST(World, MismatchedAgentCountIsAnError) {
  World world(ListWorld({{0, 0, 0}}, *FindProfile("quadrotor")), kEveryTick);
  std::vector<Agent*> none;
  EXPECT_THROW(world.Tick(none), std::invalid_argument);
}

}  // namespace
}  // namespace swarm3d::engine
