#include "controllers/guidance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/rng.h"
#include "engine/vehicle_profile.h"

namespace swarm3d::controllers {
namespace {

using engine::Command;
using engine::Vec3;
using engine::VehicleProfile;
using engine::VehicleState;

constexpr double kDt = 0.01;
constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = 1e-9;

const VehicleProfile& Profile(const std::string& name) {
  const VehicleProfile* p = engine::FindProfile(name);
  EXPECT_NE(p, nullptr) << name;
  return *p;
}

VehicleState StateAt(const Vec3& p, double yaw_rad, double pitch_rad, double speed_m_s) {
  VehicleState s;
  s.pose.position_m = p;
  s.pose.yaw_rad = yaw_rad;
  s.pose.pitch_rad = pitch_rad;
  s.speed_m_s = speed_m_s;
  return s;
}

// every limit of the profile holds for this command from this state
::testing::AssertionResult WithinLimits(const VehicleProfile& pf, const VehicleState& s,
                                        const Command& c) {
  auto fail = [&](const char* what) {
    return ::testing::AssertionFailure()
           << pf.name << ": " << what << " (v " << c.speed_m_s << ", q " << c.pitch_rate_rad_s
           << ", r " << c.yaw_rate_rad_s << " from v " << s.speed_m_s << ", pitch "
           << s.pose.pitch_rad << ")";
  };
  if (c.speed_m_s < pf.v_min_m_s - kEps || c.speed_m_s > pf.v_max_m_s + kEps) {
    return fail("speed outside [v_min, v_max]");
  }
  if (s.speed_m_s >= pf.v_min_m_s &&
      std::abs(c.speed_m_s - s.speed_m_s) > pf.a_max_m_s2 * kDt + kEps) {
    return fail("speed change above a_max·dt");
  }
  if (std::abs(c.pitch_rate_rad_s) > pf.q_max_rad_s + kEps) return fail("|q| above q_max");
  if (std::abs(c.yaw_rate_rad_s) > pf.r_max_rad_s + kEps) return fail("|r| above r_max");
  const double cp = std::cos(s.pose.pitch_rad);
  if (std::hypot(c.pitch_rate_rad_s, cp * c.yaw_rate_rad_s) > pf.u_max_rad_s + kEps) {
    return fail("|u| above u_max");
  }
  if (std::abs(s.pose.pitch_rad) <= pf.pitch_limit_rad &&
      std::abs(s.pose.pitch_rad + c.pitch_rate_rad_s * kDt) > pf.pitch_limit_rad + kEps) {
    return fail("pitch driven past its limit");
  }
  return ::testing::AssertionSuccess();
}

// the engine's actuation model: v clamped to [v_min, v_max] and |Δv| ≤ a_max·dt, θ += q·dt
// (within the pitch limit), ψ += r·dt, then p += v·c(ψ, θ)·dt
void Advance(const VehicleProfile& pf, const Command& c, VehicleState& s) {
  const double dv = pf.a_max_m_s2 * kDt;
  double v = std::clamp(c.speed_m_s, s.speed_m_s - dv, s.speed_m_s + dv);
  v = std::clamp(v, pf.v_min_m_s, pf.v_max_m_s);
  s.pose.pitch_rad = std::clamp(s.pose.pitch_rad + c.pitch_rate_rad_s * kDt,
                                -pf.pitch_limit_rad, pf.pitch_limit_rad);
  s.pose.yaw_rad = engine::WrapAngle(s.pose.yaw_rad + c.yaw_rate_rad_s * kDt);
  s.speed_m_s = v;
  s.pose.position_m += engine::Centreline(s.pose) * (v * kDt);
}

TEST(GuidanceTest, AcceleratesStraightAtAGoalAhead) {
  const VehicleProfile& pf = Profile("quadrotor");
  Guidance g(pf, {});
  const VehicleState s = StateAt({0, 0, 0}, 0.0, 0.0, 1.0);
  bool arrived = true;
  const Command c = g.Steer(s, {50, 0, 0}, kDt, arrived);
  EXPECT_FALSE(arrived);
  EXPECT_NEAR(c.speed_m_s, 1.0 + pf.a_max_m_s2 * kDt, 1e-12);
  EXPECT_NEAR(c.pitch_rate_rad_s, 0.0, 1e-12);
  EXPECT_NEAR(c.yaw_rate_rad_s, 0.0, 1e-12);
}

TEST(GuidanceTest, HoveringVehicleTurnsInPlaceTowardAGoalToItsSide) {
  const VehicleProfile& pf = Profile("quadrotor");
  Guidance g(pf, {});
  bool arrived = true;
  const Command left = g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 0.0), {0, 20, 0}, kDt, arrived);
  EXPECT_DOUBLE_EQ(left.speed_m_s, 0.0);
  EXPECT_DOUBLE_EQ(left.yaw_rate_rad_s, pf.r_max_rad_s);  // positive yaw turns toward +y
  const Command right = g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 0.0), {0, -20, 0}, kDt, arrived);
  EXPECT_DOUBLE_EQ(right.yaw_rate_rad_s, -pf.r_max_rad_s);
}

TEST(GuidanceTest, PitchesNoseUpForAGoalAbove) {
  const VehicleProfile& pf = Profile("hovering_auv");
  Guidance g(pf, {});
  bool arrived = true;
  const Command up = g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 0.5), {20, 0, 20}, kDt, arrived);
  EXPECT_LT(up.pitch_rate_rad_s, 0.0);  // positive pitch is nose down (c_z = −sinθ)
  const Command down = g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 0.5), {20, 0, -20}, kDt, arrived);
  EXPECT_GT(down.pitch_rate_rad_s, 0.0);
}

TEST(GuidanceTest, ProportionalTurnBelowSaturation) {
  const VehicleProfile& pf = Profile("quadrotor");
  GuidanceParams params;
  params.heading_gain = 2.0;
  Guidance g(pf, params);
  const double yaw_error = 0.2;
  bool arrived = true;
  const Command c = g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 2.0),
                            {100 * std::cos(yaw_error), 100 * std::sin(yaw_error), 0}, kDt,
                            arrived);
  EXPECT_NEAR(c.yaw_rate_rad_s, 2.0 * yaw_error, 1e-9);
}

TEST(GuidanceTest, BrakesToStopAtTheGoal) {
  const VehicleProfile& pf = Profile("quadrotor");
  Guidance g(pf, {});
  const double d = 2.0;
  bool arrived = true;
  const Command c = g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 5.0), {d, 0, 0}, kDt, arrived);
  EXPECT_FALSE(arrived);
  // wanted speed is sqrt(2·a·d) = 4; the achievable step from 5 is 5 − a·dt
  EXPECT_NEAR(c.speed_m_s, 5.0 - pf.a_max_m_s2 * kDt, 1e-12);
  const Command slow = g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 4.0), {d, 0, 0}, kDt, arrived);
  EXPECT_LE(slow.speed_m_s, std::sqrt(2.0 * pf.a_max_m_s2 * d) + kEps);
}

TEST(GuidanceTest, HoveringArrivalWithinTolerance) {
  const VehicleProfile& pf = Profile("quadrotor");
  GuidanceParams params;
  params.arrival_tolerance_m = 0.5;
  Guidance g(pf, params);
  EXPECT_DOUBLE_EQ(g.LoiterRadius(), 0.0);
  EXPECT_DOUBLE_EQ(g.ArrivalRadius(), 0.5);
  bool arrived = false;
  g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 0.0), {0.4, 0, 0}, kDt, arrived);
  EXPECT_TRUE(arrived);
  g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 0.0), {0.6, 0, 0}, kDt, arrived);
  EXPECT_FALSE(arrived);
}

TEST(GuidanceTest, NonHoveringArrivalIncludesTheLoiterCircle) {
  const VehicleProfile& pf = Profile("fixed_wing");
  Guidance g(pf, {});
  // derived radius 1.5·v_min / min(r_max, u_max) = 1.5·2 / 2
  EXPECT_NEAR(g.LoiterRadius(), 1.5, 1e-12);
  EXPECT_NEAR(g.ArrivalRadius(), 2.0, 1e-12);
  bool arrived = false;
  g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 2.0), {0, 1.9, 0}, kDt, arrived);
  EXPECT_TRUE(arrived);
  g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, 2.0), {0, 2.1, 0}, kDt, arrived);
  EXPECT_FALSE(arrived);

  GuidanceParams wide;
  wide.loiter_radius_m = 10.0;
  Guidance gw(pf, wide);
  EXPECT_DOUBLE_EQ(gw.LoiterRadius(), 10.0);
  EXPECT_DOUBLE_EQ(gw.ArrivalRadius(), 10.5);

  // a circle tighter than the tightest turn at v_min (v_min / min(r_max, u_max) = 1 m) is not
  // flyable: the radius is raised to it
  GuidanceParams tight;
  tight.loiter_radius_m = 0.1;
  EXPECT_NEAR(Guidance(pf, tight).LoiterRadius(), 1.0, 1e-12);
}

TEST(GuidanceTest, NonHoveringVehicleNeverCommandsBelowMinimumSpeed) {
  const VehicleProfile& pf = Profile("torpedo_auv");
  Guidance g(pf, {});
  bool arrived = false;
  const Command behind =
      g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, pf.v_min_m_s), {-20, 0, 0}, kDt, arrived);
  EXPECT_DOUBLE_EQ(behind.speed_m_s, pf.v_min_m_s);
  EXPECT_DOUBLE_EQ(std::abs(behind.yaw_rate_rad_s), pf.r_max_rad_s);
  const Command on_goal =
      g.Steer(StateAt({0, 0, 0}, 0.0, 0.0, pf.v_min_m_s), {0, 0, 0}, kDt, arrived);
  EXPECT_TRUE(arrived);
  EXPECT_GE(on_goal.speed_m_s, pf.v_min_m_s);
}

TEST(GuidanceTest, RespectsTheTurnVectorBound) {
  const VehicleProfile& pf = Profile("fixed_wing");
  Guidance g(pf, {});
  // a goal behind and above asks for full pitch and yaw rate at once
  const VehicleState s = StateAt({0, 0, 0}, 0.0, 0.0, 5.0);
  bool arrived = false;
  const Command c = g.Steer(s, {-30, 10, 30}, kDt, arrived);
  EXPECT_TRUE(WithinLimits(pf, s, c));
  EXPECT_NEAR(std::hypot(c.pitch_rate_rad_s, c.yaw_rate_rad_s), pf.u_max_rad_s, 1e-9);
}

TEST(GuidanceTest, NeverPitchesPastTheLimit) {
  const VehicleProfile& pf = Profile("torpedo_auv");
  Guidance g(pf, {});
  const VehicleState s = StateAt({0, 0, 0}, 0.0, -pf.pitch_limit_rad + 0.001, 1.0);
  bool arrived = false;
  const Command c = g.Steer(s, {1, 0, 50}, kDt, arrived);  // steeply above: wants nose up
  EXPECT_LE(c.pitch_rate_rad_s, 0.0);
  EXPECT_GE(s.pose.pitch_rad + c.pitch_rate_rad_s * kDt, -pf.pitch_limit_rad - kEps);
}

// every built-in profile, from level flight at yaw 0, reaches goals in random directions
// (and straight behind, above and below) within a time bound, never exceeding a limit, and
// then stays within its arrival radius
TEST(GuidanceTest, EveryProfileReachesGoalsInAllDirections) {
  constexpr double kGoalDistance = 20.0;
  constexpr double kHoldS = 10.0;
  engine::Rng rng(7, 0, engine::StreamKind::kScenario, 0);
  std::vector<Vec3> directions = {{-1, 0, 0}, {0, 0, 1}, {0, 0, -1}, {0, 1, 0}, {1, 0, 0}};
  for (int i = 0; i < 20; ++i) directions.push_back(rng.UnitSphere());

  for (const VehicleProfile& pf : engine::BuiltinProfiles()) {
    Guidance g(pf, {});
    // distance at cruise, a full turn and the climb at the pitch limit, with slack for the
    // speed changes: a bound a circling or stalled controller cannot meet
    const double turn_rate = std::min(pf.r_max_rad_s, pf.u_max_rad_s);
    const double climb_path_m = kGoalDistance / std::sin(pf.pitch_limit_rad);
    const double bound_s = climb_path_m / std::max(pf.v_min_m_s, 0.5 * pf.v_max_m_s) +
                           2.0 * kPi / turn_rate + pf.v_max_m_s / pf.a_max_m_s2 + 5.0;
    double worst_s = 0.0;
    for (const Vec3& dir : directions) {
      const Vec3 goal = dir * kGoalDistance;
      VehicleState s = StateAt({0, 0, 0}, 0.0, 0.0, pf.v_min_m_s);
      double arrived_at_s = -1.0;
      double t = 0.0;
      double worst_after_m = 0.0;
      while (t < bound_s + kHoldS) {
        bool arrived = false;
        const Command c = g.Steer(s, goal, kDt, arrived);
        ASSERT_TRUE(WithinLimits(pf, s, c));
        if (arrived && arrived_at_s < 0.0) arrived_at_s = t;
        if (arrived_at_s >= 0.0) {
          worst_after_m = std::max(worst_after_m, Distance(s.pose.position_m, goal));
        }
        if (arrived_at_s >= 0.0 && t > arrived_at_s + kHoldS) break;
        Advance(pf, c, s);
        t += kDt;
      }
      ASSERT_GE(arrived_at_s, 0.0) << pf.name << " never reached goal (" << dir.x << ", "
                                   << dir.y << ", " << dir.z << ")";
      EXPECT_LE(arrived_at_s, bound_s) << pf.name;
      EXPECT_LE(worst_after_m, g.ArrivalRadius() + 1e-6)
          << pf.name << " left the goal after arriving, dir (" << dir.x << ", " << dir.y << ", "
          << dir.z << ")";
      worst_s = std::max(worst_s, arrived_at_s);
    }
    RecordProperty(pf.name + "_worst_arrival_s", std::to_string(worst_s));
  }
}

// from random headings and speeds, every profile settles within its arrival radius of goals at
// random distances and stays there (a vehicle that starts inside the radius at speed may pass
// through first); the settle time is bounded as above
TEST(GuidanceTest, EveryProfileSettlesFromRandomStarts) {
  constexpr double kRunS = 120.0;
  engine::Rng rng(8, 0, engine::StreamKind::kScenario, 0);
  for (const VehicleProfile& pf : engine::BuiltinProfiles()) {
    Guidance g(pf, {});
    const double turn_rate = std::min(pf.r_max_rad_s, pf.u_max_rad_s);
    for (int k = 0; k < 20; ++k) {
      const double distance_m = rng.Uniform(0.5, 30.0);
      const Vec3 goal = rng.UnitSphere() * distance_m;
      VehicleState s = StateAt({0, 0, 0}, rng.Uniform(-kPi, kPi),
                               rng.Uniform(-pf.pitch_limit_rad, pf.pitch_limit_rad),
                               rng.Uniform(pf.v_min_m_s, pf.v_max_m_s));
      const double climb_path_m = distance_m / std::sin(pf.pitch_limit_rad);
      const double bound_s = climb_path_m / std::max(pf.v_min_m_s, 0.5 * pf.v_max_m_s) +
                             2.0 * (2.0 * kPi / turn_rate + pf.v_max_m_s / pf.a_max_m_s2) + 5.0;
      double last_outside_s = 0.0;
      for (double t = 0.0; t < kRunS; t += kDt) {
        bool arrived = false;
        const Command c = g.Steer(s, goal, kDt, arrived);
        ASSERT_TRUE(WithinLimits(pf, s, c));
        if (!arrived) last_outside_s = t;
        Advance(pf, c, s);
      }
      EXPECT_LE(last_outside_s, bound_s) << pf.name << " goal at " << distance_m << " m";
    }
  }
}

// a fixed-wing vehicle at full speed with the goal just inside its turning circle must not
// circle it forever (the pure-pursuit failure)
TEST(GuidanceTest, ReachesAGoalInsideTheTurningCircle) {
  const VehicleProfile& pf = Profile("fixed_wing");
  Guidance g(pf, {});
  // turning circle at v_max: radius v_max / r_max = 4 m; goal 3 m to the side
  VehicleState s = StateAt({0, 0, 0}, 0.0, 0.0, pf.v_max_m_s);
  const Vec3 goal{0, 3, 0};
  bool arrived = false;
  double t = 0.0;
  for (; t < 20.0 && !arrived; t += kDt) {
    const Command c = g.Steer(s, goal, kDt, arrived);
    if (!arrived) Advance(pf, c, s);
  }
  EXPECT_TRUE(arrived);
  EXPECT_LT(t, 10.0);
}

}  // namespace
}  // namespace swarm3d::controllers
