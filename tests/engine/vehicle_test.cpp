#include "engine/vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "engine/rng.h"

namespace swarm3d::engine {
namespace {

constexpr double kPi = 3.14159265358979323846;

double WildValue(Rng& rng, double scale) {
  // mostly large random values, sometimes NaN or ±infinity
  const double u = rng.Uniform();
  if (u < 0.05) return std::numeric_limits<double>::quiet_NaN();
  if (u < 0.10) return std::numeric_limits<double>::infinity();
  if (u < 0.15) return -std::numeric_limits<double>::infinity();
  return rng.Uniform(-3.0 * scale, 3.0 * scale);
}

TEST(ClampCommand, LimitsHoldForEveryProfileWhateverTheCommand) {
  const double dt = 0.01;
  for (const VehicleProfile& p : BuiltinProfiles()) {
    SCOPED_TRACE(p.name);
    Rng rng(42);
    double speed = p.v_min_m_s;
    Pose pose;
    for (int k = 0; k < 20000; ++k) {
      const Command cmd{WildValue(rng, p.v_max_m_s), WildValue(rng, p.q_max_rad_s),
                        WildValue(rng, p.r_max_rad_s)};
      const Command a = ClampCommand(p, speed, pose.pitch_rad, cmd, dt);
      ASSERT_TRUE(std::isfinite(a.speed_m_s) && std::isfinite(a.pitch_rate_rad_s) &&
                  std::isfinite(a.yaw_rate_rad_s));
      EXPECT_GE(a.speed_m_s, p.v_min_m_s);
      EXPECT_LE(a.speed_m_s, p.v_max_m_s);
      EXPECT_LE(std::abs(a.speed_m_s - speed), p.a_max_m_s2 * dt * (1 + 1e-12));
      EXPECT_LE(std::abs(a.pitch_rate_rad_s), p.q_max_rad_s);
      EXPECT_LE(std::abs(a.yaw_rate_rad_s), p.r_max_rad_s);
      const double cp = std::cos(pose.pitch_rad);
      const double u = std::hypot(a.pitch_rate_rad_s, cp * a.yaw_rate_rad_s);
      if (std::isfinite(p.u_max_rad_s)) {
        EXPECT_LE(u, p.u_max_rad_s);
      }
      AdvanceHeading(p, a, dt, pose);
      EXPECT_LE(std::abs(pose.pitch_rad), p.pitch_limit_rad);
      EXPECT_GT(pose.yaw_rad, -kPi);
      EXPECT_LE(pose.yaw_rad, kPi);
      speed = a.speed_m_s;
    }
  }
}

TEST(ClampCommand, TurnVectorBoundScalesRatesTogether) {
  VehicleProfile p = *FindProfile("fixed_wing");  // u_max 2, q_max = r_max = 2
  const Command a = ClampCommand(p, 5.0, 0.0, {5.0, 2.0, 2.0}, 0.01);
  EXPECT_NEAR(std::hypot(a.pitch_rate_rad_s, a.yaw_rate_rad_s), 2.0, 1e-9);
  EXPECT_NEAR(a.pitch_rate_rad_s, a.yaw_rate_rad_s, 1e-12);  // direction of the turn kept
  // at a steep pitch the yaw rate costs less turn: cos θ · r
  const Command b = ClampCommand(p, 5.0, 1.0, {5.0, 0.0, 2.0}, 0.01);
  EXPECT_DOUBLE_EQ(b.yaw_rate_rad_s, 2.0);
}

TEST(ClampCommand, SpeedFollowsCommandWithinAcceleration) {
  const VehicleProfile& p = *FindProfile("quadrotor");  // a_max 4
  EXPECT_DOUBLE_EQ(ClampCommand(p, 0.0, 0.0, {3.0, 0, 0}, 0.01).speed_m_s, 0.04);
  EXPECT_DOUBLE_EQ(ClampCommand(p, 1.0, 0.0, {1.01, 0, 0}, 0.01).speed_m_s, 1.01);
  EXPECT_DOUBLE_EQ(ClampCommand(p, 1.0, 0.0, {-7.0, 0, 0}, 0.01).speed_m_s, 0.96);
}

TEST(AdvanceHeading, IntegratesRatesAndWrapsYaw) {
  const VehicleProfile& p = *FindProfile("torpedo_auv");  // pitch limit 30°
  Pose pose;
  pose.yaw_rad = kPi - 0.001;
  AdvanceHeading(p, {1.0, 0.2, 0.4}, 0.01, pose);
  EXPECT_NEAR(pose.pitch_rad, 0.002, 1e-15);
  EXPECT_NEAR(pose.yaw_rad, -kPi + 0.003, 1e-12);
  for (int k = 0; k < 1000; ++k) AdvanceHeading(p, {1.0, 0.3, 0.0}, 0.01, pose);
  EXPECT_DOUBLE_EQ(pose.pitch_rad, p.pitch_limit_rad);
}

WorldConfig PlacementWorld(uint32_t n) {
  WorldConfig c;
  c.vehicle_count = n;
  c.region = {{0, 0, 0}, {50, 40, 30}};
  c.profile = *FindProfile("hovering_auv");  // radius 0.5
  c.placement.box = {{-10, -10, -10}, {20, 20, 20}};
  return c;
}

TEST(PlaceVehicles, UniformBoxIsClippedToTheRegionAndHeadingsAreRandom) {
  const WorldConfig c = PlacementWorld(500);
  const auto poses = PlaceVehicles(c);
  ASSERT_EQ(poses.size(), 500u);
  const Box fit{{0.5, 0.5, 0.5}, {20, 20, 20}};
  double mean_yaw = 0;
  for (const Pose& p : poses) {
    EXPECT_TRUE(fit.Contains(p.position_m));
    EXPECT_GT(p.yaw_rad, -kPi);
    EXPECT_LE(p.yaw_rad, kPi);
    EXPECT_EQ(p.pitch_rad, 0.0);
    mean_yaw += p.yaw_rad / 500;
  }
  EXPECT_NEAR(mean_yaw, 0.0, 4 * kPi / std::sqrt(3.0 * 500));
  EXPECT_EQ(PlaceVehicles(c)[17].position_m, poses[17].position_m);  // seeded, reproducible
  WorldConfig other = c;
  other.trial = 1;
  EXPECT_NE(PlaceVehicles(other)[17].position_m, poses[17].position_m);
}

TEST(PlaceVehicles, MinSpacingIsHonoured) {
  WorldConfig c = PlacementWorld(300);
  c.placement.min_spacing_m = 2.0;
  const auto poses = PlaceVehicles(c);
  for (size_t i = 0; i < poses.size(); ++i) {
    for (size_t j = i + 1; j < poses.size(); ++j) {
      EXPECT_GE(Distance(poses[i].position_m, poses[j].position_m), 2.0);
    }
  }
  c.placement.min_spacing_m = 30.0;  // 300 points cannot be 30 m apart in a 19.5 m box
  EXPECT_THROW(PlaceVehicles(c), std::invalid_argument);
}

// whether the disk graph of the poses at range_m is connected (breadth-first from vehicle 0)
bool DiskGraphConnected(const std::vector<Pose>& poses, double range_m) {
  std::vector<bool> reached(poses.size(), false);
  std::vector<size_t> frontier{0};
  reached[0] = true;
  size_t count = 1;
  while (!frontier.empty()) {
    const size_t i = frontier.back();
    frontier.pop_back();
    for (size_t j = 0; j < poses.size(); ++j) {
      if (!reached[j] && Distance(poses[i].position_m, poses[j].position_m) <= range_m) {
        reached[j] = true;
        ++count;
        frontier.push_back(j);
      }
    }
  }
  return count == poses.size();
}

TEST(PlaceVehicles, ConnectedWithinStartsAConnectedNetwork) {
  // 6 vehicles in an 80 m cube, as the R_c = 20 m search case: uniform draws are often split
  WorldConfig c = PlacementWorld(6);
  c.region = {{0, 0, 0}, {80, 80, 80}};
  c.placement.box = c.region;
  c.placement.min_spacing_m = 4.0;
  int split = 0;
  for (uint32_t trial = 0; trial < 20; ++trial) {
    c.trial = trial;
    c.placement.connected_within_m = 0.0;
    split += DiskGraphConnected(PlaceVehicles(c), 20.0) ? 0 : 1;
    c.placement.connected_within_m = 20.0;
    const auto poses = PlaceVehicles(c);
    EXPECT_TRUE(DiskGraphConnected(poses, 20.0)) << "trial " << trial;
    for (size_t i = 0; i < poses.size(); ++i) {
      for (size_t j = i + 1; j < poses.size(); ++j) {
        EXPECT_GE(Distance(poses[i].position_m, poses[j].position_m), 4.0);
      }
    }
  }
  EXPECT_GT(split, 10);  // without the option most of these starts are not connected
  // the first vehicle is drawn as without the option; a range below the spacing cannot be met
  c.placement.connected_within_m = 2.0;
  EXPECT_THROW(PlaceVehicles(c), std::invalid_argument);
}

TEST(PlaceVehicles, ListAndFixedHeading) {
  WorldConfig c = PlacementWorld(2);
  c.placement.kind = PlacementConfig::Kind::kList;
  c.placement.positions_m = {{1, 2, 3}, {4, 5, 6}};
  c.placement.random_heading = false;
  c.placement.yaw_rad = 0.7;
  const auto poses = PlaceVehicles(c);
  EXPECT_EQ(poses[1].position_m, (Vec3{4, 5, 6}));
  EXPECT_DOUBLE_EQ(poses[0].yaw_rad, 0.7);
  c.vehicle_count = 3;
  EXPECT_THROW(PlaceVehicles(c), std::invalid_argument);
}

TEST(PlaceVehicles, BoxOutsideTheRegionIsAnError) {
  WorldConfig c = PlacementWorld(3);
  c.placement.box = {{100, 100, 100}, {110, 110, 110}};
  EXPECT_THROW(PlaceVehicles(c), std::invalid_argument);
}

}  // namespace
}  // namespace swarm3d::engine
