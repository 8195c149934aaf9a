#include "engine/targets.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarm3d::engine {
namespace {

const Box kRegion{{0, 0, 0}, {60, 40, 30}};

TEST(Targets, StaticUniformTargetsAreInsideAndSeeded) {
  TargetsConfig c;
  c.static_count = 200;
  const Targets a(c, kRegion, 5, 0);
  ASSERT_EQ(a.size(), 200u);
  Vec3 mean;
  for (const TargetState& t : a.states()) {
    EXPECT_EQ(t.kind, TargetKind::kStatic);
    EXPECT_TRUE(kRegion.Contains(t.position_m));
    EXPECT_TRUE(t.inside);
    EXPECT_FALSE(t.found);
    mean += t.position_m / 200.0;
  }
  EXPECT_NEAR(mean.x, 30, 4 * 60 / std::sqrt(12.0 * 200));
  const Targets b(c, kRegion, 5, 0);
  EXPECT_EQ(a.states()[99].position_m, b.states()[99].position_m);
  const Targets other(c, kRegion, 6, 0);
  EXPECT_NE(a.states()[99].position_m, other.states()[99].position_m);
}

TEST(Targets, ClusteredTargetsGatherAroundFewCentres) {
  TargetsConfig c;
  c.static_count = 300;
  c.layout = TargetsConfig::Layout::kClustered;
  c.clusters = 3;
  c.cluster_spread_m = 1.0;
  const Targets t(c, kRegion, 9, 0);
  // target k belongs to cluster k mod 3: its spread about the cluster mean is about 1 m per axis
  for (uint32_t cluster = 0; cluster < 3; ++cluster) {
    Vec3 mean;
    int n = 0;
    for (uint32_t k = cluster; k < 300; k += 3, ++n) mean += t.states()[k].position_m;
    mean = mean / n;
    double var = 0;
    for (uint32_t k = cluster; k < 300; k += 3)
      var += SquaredNorm(t.states()[k].position_m - mean) / n;
    EXPECT_LT(std::sqrt(var / 3.0), 1.3);  // clamping at a face only shrinks it
    for (uint32_t k = cluster; k < 300; k += 3)
      EXPECT_TRUE(kRegion.Contains(t.states()[k].position_m));
  }
}

TEST(Targets, ListedTargetsAreClampedIntoTheRegion) {
  TargetsConfig c;
  c.layout = TargetsConfig::Layout::kList;
  c.positions_m = {{1, 2, 3}, {-5, 10, 100}};
  const Targets t(c, kRegion, 1, 0);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.states()[0].position_m, (Vec3{1, 2, 3}));
  EXPECT_EQ(t.states()[1].position_m, (Vec3{0, 10, 30}));
}

TEST(Targets, MovingTargetsStayInsideChangeHeadingAndKeepTheirSpeed) {
  TargetsConfig c;
  c.moving_count = 6;
  c.moving_speed_m_s = 2.0;
  c.moving_step_mean_m = 10.0;
  c.moving_step_sd_m = 3.0;
  Targets t(c, kRegion, 3, 0);
  const double dt = 0.01;
  std::vector<Vec3> last(6), last_dir(6);
  std::vector<int> turns(6, 0);
  for (int k = 0; k < 6; ++k) last[k] = t.states()[k].position_m;
  const int ticks = 20000;  // 400 m of travel each: about 40 steps
  for (int tick = 0; tick < ticks; ++tick) {
    t.Move(dt, (tick + 1) * dt);
    for (int k = 0; k < 6; ++k) {
      const TargetState& s = t.states()[k];
      ASSERT_TRUE(kRegion.Contains(s.position_m)) << "target " << k << " tick " << tick;
      const Vec3 step = s.position_m - last[k];
      EXPECT_LE(Norm(step), 2.0 * dt * (1 + 1e-9));
      const Vec3 dir = Normalized(step);
      if (tick > 0 && Dot(dir, last_dir[k]) < 0.999) ++turns[k];
      last_dir[k] = dir;
      last[k] = s.position_m;
    }
  }
  for (int k = 0; k < 6; ++k) {
    // a new heading every ~10 m (5 s): about 40 turns; a frozen heading would give 0
    EXPECT_GT(turns[k], 20) << k;
    EXPECT_LT(turns[k], 80) << k;
  }
}

TEST(Targets, IntrudersStartOutsideAndFlyIntoTheRegion) {
  TargetsConfig c;
  c.intruder_count = 20;
  c.intruder_speed_m_s = 5.0;
  Targets t(c, kRegion, 4, 0);
  std::vector<bool> entered(20, false);
  std::vector<Vec3> start(20);
  for (int k = 0; k < 20; ++k) {
    const TargetState& s = t.states()[k];
    EXPECT_EQ(s.kind, TargetKind::kIntruder);
    EXPECT_FALSE(s.inside);
    EXPECT_FALSE(kRegion.Contains(s.position_m));
    EXPECT_TRUE(kRegion.Contains(s.position_m, -1.0 - 1e-9));  // just outside: within 1 m
    start[k] = s.position_m;
  }
  // 80 m of straight flight is enough to enter from any face
  std::vector<double> entered_at(20, -1.0);
  for (int tick = 0; tick < 1600; ++tick) {
    t.Move(0.01, (tick + 1) * 0.01);
    for (int k = 0; k < 20; ++k) {
      if (!entered[k] && t.states()[k].inside) entered_at[k] = (tick + 1) * 0.01;
      entered[k] = entered[k] || t.states()[k].inside;
    }
  }
  for (int k = 0; k < 20; ++k) {
    EXPECT_TRUE(entered[k]) << k;
    EXPECT_NEAR(Distance(t.states()[k].position_m, start[k]), 80.0, 1e-6);  // straight line
    EXPECT_DOUBLE_EQ(t.states()[k].entry_time_s, entered_at[k]) << k;
    EXPECT_GT(entered_at[k], 0.0) << k;  // they start outside
  }
}

TEST(Targets, WaitingIntrudersNeitherMoveNorEnterUntilReleased) {
  TargetsConfig c;
  c.intruder_count = 3;
  c.intruder_speed_m_s = 5.0;
  c.intruders_wait = true;
  Targets t(c, kRegion, 4, 0);
  std::vector<Vec3> start;
  for (const TargetState& s : t.states()) {
    EXPECT_FALSE(s.active);
    start.push_back(s.position_m);
  }
  for (int tick = 0; tick < 100; ++tick) t.Move(0.01, (tick + 1) * 0.01);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(t.states()[k].position_m, start[k]);
    EXPECT_EQ(t.states()[k].entry_time_s, -1.0);
  }
  t.ReleaseIntruders();
  for (int tick = 100; tick < 200; ++tick) t.Move(0.01, (tick + 1) * 0.01);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(t.states()[k].active);
    EXPECT_TRUE(t.states()[k].inside);
    EXPECT_GT(t.states()[k].entry_time_s, 1.0);  // entered after the release at 1 s
  }
}

TEST(Targets, IdsRunStaticMovingIntruder) {
  TargetsConfig c;
  c.static_count = 2;
  c.moving_count = 2;
  c.intruder_count = 1;
  const Targets t(c, kRegion, 1, 0);
  ASSERT_EQ(t.size(), 5u);
  for (uint32_t k = 0; k < 5; ++k) EXPECT_EQ(t.states()[k].id.value, k);
  EXPECT_EQ(t.states()[3].kind, TargetKind::kMoving);
  EXPECT_EQ(t.states()[4].kind, TargetKind::kIntruder);
}

}  // namespace
}  // namespace swarm3d::engine
