// The avoidance filter with hand-built observations, no simulator: it leaves a free command
// alone, turns and slows for a vehicle in the way, keeps off a wall, and never exceeds a limit.
#include "controllers/avoidance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "controllers/guidance.h"
#include "engine/rng.h"

namespace swarm3d::controllers {
namespace {

using engine::Command;
using engine::ProximitySighting;
using engine::Vec3;
using engine::VehicleProfile;
using engine::WallSighting;

constexpr double kDt = 0.01;
constexpr double kEps = 1e-9;

const VehicleProfile& Profile(const std::string& name) { return *engine::FindProfile(name); }

Avoidance Filter(const std::string& profile) {
  return Avoidance(Profile(profile), engine::AvoidanceConfig{}, kDt);
}

// a vehicle at the origin heading +x at speed v
Observation Flying(double speed_m_s, const std::vector<ProximitySighting>& others,
                   const std::vector<WallSighting>& walls = {}) {
  static std::vector<ProximitySighting> o;
  static std::vector<WallSighting> w;
  o = others;
  w = walls;
  Observation obs;
  obs.self.speed_m_s = speed_m_s;
  obs.proximity = o;
  obs.walls = w;
  return obs;
}

TEST(AvoidanceTest, LeavesACommandAloneWithNobodyNear) {
  const Avoidance a = Filter("quadrotor");
  const Command wanted{5.0, 0.2, -0.3};
  const Command c = a.Filter(Flying(5.0, {}), wanted);
  EXPECT_EQ(c.speed_m_s, wanted.speed_m_s);
  EXPECT_EQ(c.pitch_rate_rad_s, wanted.pitch_rate_rad_s);
  EXPECT_EQ(c.yaw_rate_rad_s, wanted.yaw_rate_rad_s);
  // a vehicle far off to the side, flying parallel, constrains nothing either
  const Command d = a.Filter(Flying(5.0, {{{0, 12, 0}, {0, 0, 0}, 0.3}}), wanted);
  EXPECT_EQ(d.speed_m_s, wanted.speed_m_s);
  EXPECT_EQ(d.yaw_rate_rad_s, wanted.yaw_rate_rad_s);
}

TEST(AvoidanceTest, OffSwitchPassesEverythingThrough) {
  engine::AvoidanceConfig off;
  off.enabled = false;
  const Avoidance a(Profile("quadrotor"), off, kDt);
  const Command wanted{5.0, 0.0, 0.0};
  // head on, 2 m apart, closing at 10 m/s: still untouched
  const Command c = a.Filter(Flying(5.0, {{{2, 0, 0}, {-10, 0, 0}, 0.3}}), wanted);
  EXPECT_EQ(c.speed_m_s, 5.0);
  EXPECT_EQ(c.yaw_rate_rad_s, 0.0);
}

TEST(AvoidanceTest, HeadOnTurnsRightWithoutSpeedingUp) {
  const Avoidance a = Filter("quadrotor");
  // another quadrotor 6 m ahead, coming at us at 5 m/s: closing at 10 m/s
  const Command c = a.Filter(Flying(5.0, {{{6, 0, 0}, {-10, 0, 0}, 0.3}}), Command{5.0, 0, 0});
  EXPECT_LT(c.yaw_rate_rad_s, 0.0);  // right, with z up, is a negative yaw rate
  EXPECT_LT(c.speed_m_s, 5.0);
}

TEST(AvoidanceTest, BacksOffAWallAheadAndNotAWallBehind) {
  const Avoidance a = Filter("quadrotor");
  // a wall 1.5 m ahead (normal −x into the region): slow down
  const Command ahead = a.Filter(Flying(5.0, {}, {{{-1, 0, 0}, 1.5}}), Command{5.0, 0, 0});
  EXPECT_LT(ahead.speed_m_s, 5.0);
  // the same wall behind: nothing to do
  const Command behind = a.Filter(Flying(5.0, {}, {{{1, 0, 0}, 1.5}}), Command{5.0, 0, 0});
  EXPECT_EQ(behind.speed_m_s, 5.0);
}

// A vehicle flying fast along a wall, 2 cm outside its clearance, wants to go back the way it
// came (a safe velocity, along the wall) and turns toward the wall to get there: after one tick
// of that turn it would close on the wall faster than it can still brake from
// (v_n ≤ 2·a_b·room/s), and no speed this tick reaches is slow enough. The turn is not taken:
// it holds its heading along the wall and brakes. The same turn with the wall on the other side
// is flown.
TEST(AvoidanceTest, ATurnTowardAWallTheSpeedCannotFollowIsNotTaken) {
  const VehicleProfile& pf = Profile("quadrotor");
  const Avoidance a = Filter("quadrotor");
  const double clearance_m = pf.radius_m + a.WallClearance();
  const double room_m = 0.02;
  const double speed = 4.0;
  const Vec3 back{-speed, 0, 0};
  const Command wanted{speed, 0.0, -1.5};  // yawing right, toward −y
  const std::vector<WallSighting> on_right = {{{0, 1, 0}, clearance_m + room_m}};
  const Command c = a.Filter(Flying(speed, {}, on_right), wanted, &back);
  EXPECT_EQ(c.yaw_rate_rad_s, 0.0);
  EXPECT_EQ(c.pitch_rate_rad_s, 0.0);
  EXPECT_LT(c.speed_m_s, speed);
  const std::vector<WallSighting> on_left = {{{0, -1, 0}, clearance_m + room_m}};
  const Command d = a.Filter(Flying(speed, {}, on_left), wanted, &back);
  EXPECT_EQ(d.yaw_rate_rad_s, wanted.yaw_rate_rad_s);
}

// A quadrotor climbing straight up beside a wall, held exactly at the wall's clearance (where
// guidance keeps goals near walls), flies at its pitch limit, so its heading keeps a horizontal
// part. With that part a hair toward the wall, the wall's plane asked it to part at 1e-13 m/s,
// which no speed gives, and it hung there for ever (round-timeout stalls in the intruders
// scenario): it must climb past the vehicle above it, never touching the wall or the vehicle.
TEST(AvoidanceTest, ClimbsBesideAWallAtThePitchLimit) {
  const VehicleProfile& pf = Profile("quadrotor");
  const Avoidance a = Filter("quadrotor");
  Vec3 p{55.4, 28.0, 20.0};            // 0.6 m from the wall x = 56, the clearance it keeps
  const Vec3 other{54.3, 28.0, 21.9};  // a vehicle holding its station above and inward
  engine::Pose pose;
  pose.yaw_rad = 0.0;                    // the horizontal part of the heading points at the wall
  pose.pitch_rad = -pf.pitch_limit_rad;  // nose up, as far as it goes
  double speed = 0.0;
  double closest_wall_m = 1e9;
  for (int k = 0; k < 500; ++k) {
    std::vector<ProximitySighting> others = {{other - p, {0, 0, 0}, pf.radius_m}};
    std::vector<WallSighting> walls = {{{-1, 0, 0}, 56.0 - p.x}};
    Observation o = Flying(speed, others, walls);
    o.self.pose = pose;
    const Vec3 intended = Vec3{-0.3, 0.0, 5.0} * (5.0 / Norm(Vec3{-0.3, 0.0, 5.0}));
    const Command c =
        a.Filter(o, Command{std::min(speed + pf.a_max_m_s2 * kDt, 5.0), 0, 0}, &intended, 14.0);
    pose.yaw_rad += c.yaw_rate_rad_s * kDt;
    pose.pitch_rad = std::clamp(pose.pitch_rad + c.pitch_rate_rad_s * kDt, -pf.pitch_limit_rad,
                                pf.pitch_limit_rad);
    speed = c.speed_m_s;
    p += engine::Centreline(pose) * (speed * kDt);
    closest_wall_m = std::min(closest_wall_m, 56.0 - p.x);
  }
  EXPECT_GT(p.z, 23.0) << "it climbed " << p.z - 20.0 << " m in 5 s";
  EXPECT_GT(closest_wall_m, pf.radius_m);
  EXPECT_GT(Distance(p, other), 2.0 * pf.radius_m);
}

// A quadrotor resting on the floor's clearance (room 0), its nose a little down, sent level
// along the floor while its safe velocity lies on the floor's plane (intruders, trial 0: a
// vehicle bound for a vertex by the floor stood 2.5 s like this). Turned proportionally onto
// that level direction, the nose only nears level from below, and along a nose still a little
// down the floor's plane permits about 1 mm/s; aimed a little off the floor, the nose crosses
// level within a fraction of a second, and the vehicle goes, never nearer the floor than the
// clearance.
TEST(AvoidanceTest, AHeadingALittleIntoTheFloorAtItsClearanceLeavesIt) {
  const VehicleProfile& pf = Profile("quadrotor");
  const Avoidance a = Filter("quadrotor");
  const double clearance_m = pf.radius_m + a.WallClearance();
  Vec3 p{20.0, 20.0, clearance_m};
  engine::Pose pose;
  pose.pitch_rad = 0.09;  // nose down
  double speed = 0.0;
  double lowest_m = p.z;
  const Vec3 intended{5.0, 0.0, -0.5};  // toward a goal a little below the clearance
  for (int k = 0; k < 100; ++k) {
    Observation o = Flying(speed, {}, {{{0, 0, 1}, p.z}});
    o.self.pose = pose;
    const Command c =
        a.Filter(o, Command{std::min(speed + pf.a_max_m_s2 * kDt, 5.0), 0, 0}, &intended, 14.0);
    pose.yaw_rad += c.yaw_rate_rad_s * kDt;
    pose.pitch_rad += c.pitch_rate_rad_s * kDt;
    speed = c.speed_m_s;
    p += engine::Centreline(pose) * (speed * kDt);
    lowest_m = std::min(lowest_m, p.z);
  }
  EXPECT_GT(p.x - 20.0, 1.0) << "in 1 s it went " << p.x - 20.0 << " m";
  EXPECT_GT(lowest_m, clearance_m - 1e-3);
}

// The same climb seen in one tick: the safe velocity is steeper than the pitch limit, so the
// heading's horizontal part decides where the vehicle can go. Pointing at the wall it may not
// move; the filter must yaw that part away from the wall (holding the yaw left it there).
TEST(AvoidanceTest, SteeperThanThePitchLimitTurnsTheHeadingOffTheWall) {
  const VehicleProfile& pf = Profile("quadrotor");
  const Avoidance a = Filter("quadrotor");
  std::vector<ProximitySighting> others = {{{-1.1, 0.0, 1.9}, {0, 0, 0}, pf.radius_m}};
  std::vector<WallSighting> walls = {{{-1, 0, 0}, 0.6}};
  Observation o = Flying(0.0, others, walls);
  o.self.pose.yaw_rad = 0.0;  // horizontal part toward the wall at +x
  o.self.pose.pitch_rad = -pf.pitch_limit_rad;
  const Vec3 intended{0.0, 0.0, 5.0};  // straight up
  const Command c = a.Filter(o, Command{0.04, 0, 0}, &intended, 14.0);
  EXPECT_GT(std::abs(c.yaw_rate_rad_s), 0.5 * pf.r_max_rad_s) << "it must turn";
}

// Two quadrotors of intruders.yaml trial 40, 1.7 m apart, each just sent toward nearly the same
// point and still turning onto that course from either side: the one above dives at 3.5 m/s,
// its heading 60 degrees off its safe velocity. Flying that velocity's part along the heading
// while it turned, it closed at 3 m/s and they met; braking while the heading still points into
// the other's velocity obstacle, they must stay apart. (Kinematics as the engine applies them.)
TEST(AvoidanceTest, TwoTurningOntoOneCourseFromEitherSideStayApart) {
  const VehicleProfile& pf = Profile("quadrotor");
  struct Body {
    engine::VehicleState state;
    Vec3 goal_m;
    Guidance guidance;
  };
  auto make = [&](const Vec3& p, double speed, double yaw, double pitch, const Vec3& goal) {
    Body b;
    b.state.pose.position_m = p;
    b.state.pose.yaw_rad = yaw;
    b.state.pose.pitch_rad = pitch;
    b.state.speed_m_s = speed;
    b.goal_m = goal;
    b.guidance = Guidance(pf, GuidanceParams{}, engine::AvoidanceConfig{}, kDt);
    return b;
  };
  Body bodies[2] = {make({36.166, 21.979, 33.930}, 1.432, 0.235, 0.720, {47.50, 12.39, 26.26}),
                    make({37.176, 23.331, 34.229}, 3.535, -2.003, 0.908, {47.47, 12.38, 26.26})};
  double closest_m = 1e9;
  for (int k = 0; k < 300; ++k) {
    Command commands[2];
    for (int i = 0; i < 2; ++i) {
      const Body& me = bodies[i];
      const Body& other = bodies[1 - i];
      std::vector<ProximitySighting> others = {
          {other.state.pose.position_m - me.state.pose.position_m,
           engine::Centreline(other.state.pose) * other.state.speed_m_s -
               engine::Centreline(me.state.pose) * me.state.speed_m_s,
           pf.radius_m}};
      Observation o = Flying(me.state.speed_m_s, others);
      o.self = me.state;
      o.time_s = k * kDt;
      bool arrived = false;
      commands[i] = me.guidance.Fly(o, me.goal_m, arrived);
    }
    for (int i = 0; i < 2; ++i) {
      engine::VehicleState& s = bodies[i].state;
      const Command& c = commands[i];
      ASSERT_LE(std::abs(c.speed_m_s - s.speed_m_s), pf.a_max_m_s2 * kDt + kEps);
      s.speed_m_s = c.speed_m_s;
      s.pose.yaw_rad += c.yaw_rate_rad_s * kDt;
      s.pose.pitch_rad = std::clamp(s.pose.pitch_rad + c.pitch_rate_rad_s * kDt,
                                    -pf.pitch_limit_rad, pf.pitch_limit_rad);
      s.pose.position_m += engine::Centreline(s.pose) * (s.speed_m_s * kDt);
    }
    closest_m = std::min(
        closest_m, Distance(bodies[0].state.pose.position_m, bodies[1].state.pose.position_m));
  }
  EXPECT_GT(closest_m, 2.0 * pf.radius_m) << "their surfaces met";
}

TEST(AvoidanceTest, NeverExceedsTheProfileLimits) {
  engine::Rng rng(11);
  for (const std::string name : {"quadrotor", "fixed_wing", "hovering_auv", "torpedo_auv"}) {
    const VehicleProfile& pf = Profile(name);
    const Avoidance a = Filter(name);
    for (int k = 0; k < 3000; ++k) {
      std::vector<ProximitySighting> others;
      const int n = static_cast<int>(rng.UniformInt(6));
      for (int i = 0; i < n; ++i) {
        others.push_back({rng.UnitSphere() * rng.Uniform(0.2, 12.0),
                          rng.UnitSphere() * rng.Uniform(0.0, 2.0 * pf.v_max_m_s), pf.radius_m});
      }
      std::vector<WallSighting> walls;
      if (rng.Uniform() < 0.3) walls.push_back({rng.UnitSphere(), rng.Uniform(-0.5, 5.0)});
      const double speed = rng.Uniform(pf.v_min_m_s, pf.v_max_m_s);
      Observation o = Flying(speed, others, walls);
      o.self.pose.pitch_rad = rng.Uniform(-pf.pitch_limit_rad, pf.pitch_limit_rad);
      o.self.pose.yaw_rad = rng.Uniform(-3.0, 3.0);
      // a wanted command within the limits (guidance's job), which the filter must keep within them
      const double dv = pf.a_max_m_s2 * kDt;
      const double wanted_speed =
          std::clamp(speed + rng.Uniform(-dv, dv), pf.v_min_m_s, pf.v_max_m_s);
      const Command wanted{wanted_speed, 0.0, 0.0};
      const Command c = a.Filter(o, wanted);
      ASSERT_GE(c.speed_m_s, pf.v_min_m_s - kEps) << name;
      ASSERT_LE(c.speed_m_s, pf.v_max_m_s + kEps) << name;
      ASSERT_LE(std::abs(c.speed_m_s - speed), pf.a_max_m_s2 * kDt + kEps) << name;
      ASSERT_LE(std::abs(c.pitch_rate_rad_s), pf.q_max_rad_s + kEps) << name;
      ASSERT_LE(std::abs(c.yaw_rate_rad_s), pf.r_max_rad_s + kEps) << name;
      const double cp = std::cos(o.self.pose.pitch_rad);
      ASSERT_LE(std::hypot(c.pitch_rate_rad_s, cp * c.yaw_rate_rad_s), pf.u_max_rad_s + kEps)
          << name;
    }
  }
}

TEST(RequireSafeSpacingTest, RefusesPointsCloserThanTwoVehicles) {
  engine::WorldConfig w;
  w.profile = Profile("quadrotor");  // radius 0.3, margin 0.3: safety distance 0.9 m
  EXPECT_NO_THROW(RequireSafeSpacing("spacing_m", "slots", 0.9, w));
  EXPECT_THROW(RequireSafeSpacing("spacing_m", "slots", 0.8, w), std::runtime_error);
}

}  // namespace
}  // namespace swarm3d::controllers
