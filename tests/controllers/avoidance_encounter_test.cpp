// Collision avoidance on the Bullet vehicles of every profile: head-on, crossing, overtaking and
// 20-vehicle converging encounters, a vehicle boxed in a corner, a wall ahead, determinism, and
// the avoidance-off switch. Vehicles are physical (collisions resolved), so a contact here is a
// failing controller.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "controllers/guidance.h"
#include "controllers/stations.h"
#include "engine/world.h"

namespace swarm3d::controllers {
namespace {

using engine::Box;
using engine::Vec3;
using engine::VehicleProfile;
using engine::WorldConfig;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.01;

// flies to a fixed goal with the guidance every agent uses (avoidance last), at most cap_m_s
class GoalAgent : public engine::Agent {
 public:
  GoalAgent(const Vec3& goal_m, double cap_m_s) : goal_m_(goal_m), cap_m_s_(cap_m_s) {}
  void Reset(const engine::AgentContext& context) override {
    GuidanceParams params;
    params.cruise_speed_m_s = cap_m_s_;
    guidance_ = Guidance(context.profile, params, context.avoidance, context.dt_s);
  }
  engine::Decision Step(const engine::Observation& o) override {
    engine::Decision d;
    bool arrived = false;
    d.command = guidance_.Fly(o, goal_m_, arrived);
    d.at_goal = arrived;
    return d;
  }

 private:
  Guidance guidance_;
  Vec3 goal_m_;
  double cap_m_s_;
};

struct Leg {
  Vec3 start_m;
  Vec3 goal_m;
  double cap_m_s = 0.0;                                       // 0: v_max
  double yaw_rad = std::numeric_limits<double>::quiet_NaN();  // NaN: pointing at the goal
};

struct Outcome {
  uint64_t collisions = 0;
  uint64_t wall_contacts = 0;
  double min_separation_m = 0.0;
  std::vector<double> max_deviation_m;   // largest distance from the straight start→goal line
  std::vector<double> final_distance_m;  // from the goal at the end
  std::vector<double> arrival_s;         // first time within 1 m of the goal (−1: never)
  double max_speed_m_s = 0.0;
  uint64_t hash = 0;
};

WorldConfig Config(const std::string& profile_name, const std::vector<Leg>& legs, const Box& region,
                   bool avoidance) {
  WorldConfig c;
  c.dt_s = kDt;
  c.region = region;
  c.vehicle_count = static_cast<uint32_t>(legs.size());
  c.profile = *engine::FindProfile(profile_name);
  c.physical_collisions = true;
  c.placement.kind = engine::PlacementConfig::Kind::kList;
  for (const Leg& l : legs) c.placement.positions_m.push_back(l.start_m);
  c.placement.random_heading = false;
  c.comms.range_m = 1.0;
  c.avoidance.enabled = avoidance;
  c.sensing.proximity_range_m =
      engine::DefaultProximityRange(c.profile, c.avoidance.separation_margin_m);
  return c;
}

// every vehicle starts pointing (in yaw) at its goal
Outcome Fly(const std::string& profile_name, const std::vector<Leg>& legs, double seconds,
            const Box& region = {{-200, -200, -200}, {200, 200, 200}}, bool avoidance = true) {
  WorldConfig config = Config(profile_name, legs, region, avoidance);
  for (const Leg& l : legs) {
    double yaw = 0, pitch = 0;
    engine::HeadingAngles(l.goal_m - l.start_m, yaw, pitch);
    config.placement.headings_rad.push_back(std::isnan(l.yaw_rad) ? yaw : l.yaw_rad);
  }
  engine::World world(config, engine::RoundRule{engine::RoundRule::Kind::kPeriodic, 1.0, 60.0});
  std::vector<std::unique_ptr<engine::Agent>> owned;
  std::vector<engine::Agent*> agents;
  for (uint32_t i = 0; i < legs.size(); ++i) {
    owned.push_back(std::make_unique<GoalAgent>(legs[i].goal_m, legs[i].cap_m_s));
    engine::AgentContext context;
    context.id = engine::VehicleId{i};
    context.vehicle_count = config.vehicle_count;
    context.profile = config.profile;
    context.region = config.region;
    context.dt_s = kDt;
    context.avoidance = config.avoidance;
    owned.back()->Reset(context);
    agents.push_back(owned.back().get());
  }
  Outcome out;
  out.max_deviation_m.assign(legs.size(), 0.0);
  out.arrival_s.assign(legs.size(), -1.0);
  const auto ticks = static_cast<int>(std::lround(seconds / kDt));
  for (int t = 0; t < ticks; ++t) {
    world.Tick(agents);
    const engine::Snapshot& s = world.snapshot();
    for (size_t i = 0; i < legs.size(); ++i) {
      const Vec3 p = s.vehicles[i].pose.position_m;
      const Vec3 axis = engine::Normalized(legs[i].goal_m - legs[i].start_m);
      const Vec3 off = (p - legs[i].start_m) - axis * Dot(p - legs[i].start_m, axis);
      out.max_deviation_m[i] = std::max(out.max_deviation_m[i], Norm(off));
      out.max_speed_m_s = std::max(out.max_speed_m_s, s.vehicles[i].speed_m_s);
      if (out.arrival_s[i] < 0.0 && Distance(p, legs[i].goal_m) <= 1.0) {
        out.arrival_s[i] = (t + 1) * kDt;
      }
    }
  }
  const engine::Snapshot& s = world.snapshot();
  out.collisions = s.collisions;
  out.wall_contacts = s.wall_contacts;
  out.min_separation_m = s.min_separation_m;
  for (size_t i = 0; i < legs.size(); ++i) {
    out.final_distance_m.push_back(Distance(s.vehicles[i].pose.position_m, legs[i].goal_m));
  }
  out.hash = world.StateHash();
  return out;
}

class EncounterTest : public ::testing::TestWithParam<std::string> {
 protected:
  const VehicleProfile& profile() const { return *engine::FindProfile(GetParam()); }
  // a leg long enough for the vehicle to reach full speed well before the encounter
  double half_m() const { return std::max(20.0, 4.0 * profile().v_max_m_s); }
  // time to fly a leg of 2·half at v_max, with room to detour and settle
  double seconds() const { return 2.0 * half_m() / profile().v_max_m_s * 2.0 + 20.0; }
  // how near the goal a vehicle must end: hovering ones at it, others on their loiter circle
  double reach_m() const {
    const Guidance g(profile(), GuidanceParams{});
    return g.ArrivalRadius() + 2.0 * profile().radius_m + 1.0;
  }
  void ExpectSafe(const Outcome& o) const {
    EXPECT_EQ(o.collisions, 0u) << GetParam();
    EXPECT_GT(o.min_separation_m, 0.0) << GetParam();
    EXPECT_LE(o.max_speed_m_s, profile().v_max_m_s * (1.0 + 1e-3)) << GetParam();
  }
};

TEST_P(EncounterTest, HeadOnBothDeviateAndPass) {
  const double h = half_m();
  const Outcome o = Fly(GetParam(), {{{-h, 0, 0}, {h, 0, 0}}, {{h, 0, 0}, {-h, 0, 0}}}, seconds());
  ExpectSafe(o);
  // reciprocal: both share the avoidance
  EXPECT_GT(o.max_deviation_m[0], 0.2) << GetParam();
  EXPECT_GT(o.max_deviation_m[1], 0.2) << GetParam();
  EXPECT_LT(o.max_deviation_m[0] / o.max_deviation_m[1], 3.0);
  EXPECT_LT(o.max_deviation_m[1] / o.max_deviation_m[0], 3.0);
  for (double d : o.final_distance_m) EXPECT_LT(d, reach_m()) << GetParam();
}

TEST_P(EncounterTest, CrossingAtRightAngles) {
  const double h = half_m();
  const Outcome o = Fly(GetParam(), {{{-h, 0, 0}, {h, 0, 0}}, {{0, -h, 0}, {0, h, 0}}}, seconds());
  ExpectSafe(o);
  for (double d : o.final_distance_m) EXPECT_LT(d, reach_m()) << GetParam();
}

TEST_P(EncounterTest, OvertakingASlowerVehicle) {
  const double h = half_m();
  const double slow = std::max(profile().v_min_m_s, 0.3 * profile().v_max_m_s);
  // the slow one starts a little ahead on the same line, the fast one catches it up
  const Outcome o = Fly(GetParam(),
                        {{{-h, 0, 0}, {3 * h, 0, 0}},
                         {{-h + 4.0 * profile().radius_m + 2.0, 0, 0}, {3 * h, 0, 0}, slow}},
                        4.0 * h / slow + 20.0);
  ExpectSafe(o);
}

TEST_P(EncounterTest, TwentyConvergingToAntipodes) {
  // 20 vehicles on a sphere each fly to the opposite point: all meet near the centre together
  const double radius = half_m();
  std::vector<Leg> legs;
  engine::Rng rng(3);
  for (int i = 0; i < 20; ++i) {
    // a Fibonacci sphere: evenly spread starts
    const double z = 1.0 - (2.0 * i + 1.0) / 20.0;
    const double phi = i * kPi * (3.0 - std::sqrt(5.0));
    const Vec3 dir{std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z};
    legs.push_back({dir * radius, dir * -radius});
  }
  const Outcome o = Fly(GetParam(), legs, 3.0 * seconds());
  ExpectSafe(o);
  int arrived = 0;
  for (double d : o.final_distance_m) arrived += d < reach_m() ? 1 : 0;
  EXPECT_GE(arrived, 18) << GetParam();
}

TEST_P(EncounterTest, WallAheadIsNotTouched) {
  // the goal lies beyond the +x wall; the vehicle flies at it full speed
  const Box region{{-60, -60, -60}, {60, 60, 60}};
  const Outcome o = Fly(GetParam(), {{{-40, 0, 0}, {100, 0, 0}}}, 60.0, region);
  EXPECT_EQ(o.wall_contacts, 0u) << GetParam();
}

TEST_P(EncounterTest, AGoalBesideAWallIsReachedAtBrakingSpeed) {
  // a hovering vehicle sent to a point 1 m inside the +x wall (where guidance puts the goals of
  // vertices beyond the walls) closes on the wall as fast as it can still brake: it arrives
  // within 1.3× the time it takes with avoidance off, and touches nothing. Under the horizon law
  // alone the last metres were an exponential crawl (quadrotor 11.7 s, hovering AUV 16.2 s,
  // against 8.5 s and 9.0 s with avoidance off; now 8.8 s and 9.6 s)
  if (profile().v_min_m_s > 0.0) GTEST_SKIP() << "cannot stop: it turns away from walls";
  const Box region{{-60, -60, -60}, {60, 60, 60}};
  const Leg leg{{60 - 1.0 - 8.0 * profile().v_max_m_s, 0, 0}, {59, 0, 0}};
  const double seconds = 20.0 * profile().v_max_m_s / profile().a_max_m_s2 + 20.0;
  const Outcome with = Fly(GetParam(), {leg}, seconds, region);
  const Outcome without = Fly(GetParam(), {leg}, seconds, region, false);
  ASSERT_GT(without.arrival_s[0], 0.0);
  ASSERT_GT(with.arrival_s[0], 0.0) << GetParam();
  EXPECT_LE(with.arrival_s[0], 1.3 * without.arrival_s[0]) << GetParam();
  EXPECT_EQ(with.wall_contacts, 0u) << GetParam();
}

TEST_P(EncounterTest, BoxedInACorner) {
  // four vehicles sent to the same point in a corner of a small region (as near the walls as
  // the vehicle can hold it: a hovering one 1.5 m off, one that cannot stop also its turning
  // circle at cruise speed v_max/u further, the room it needs to turn away from two walls at
  // once): none touches another or a wall
  const Box region{{0, 0, 0}, {40, 40, 40}};
  // each holds its own station about the point, as every algorithm's agents do
  const Guidance g(profile(), GuidanceParams{});
  const double turning_m =
      profile().v_min_m_s > 0.0
          ? profile().v_max_m_s / std::min(profile().r_max_rad_s, profile().u_max_rad_s)
          : 0.0;
  const double off = 1.5 + turning_m + g.LoiterRadius() + 2.0 * profile().radius_m;
  const Vec3 corner{off, off, off};
  const double keep = profile().radius_m + 0.5;
  const Box allowed{Vec3{1, 1, 1} * keep, region.max - Vec3{1, 1, 1} * keep};
  auto station = [&](int k) {
    return StationPoint(corner, k, g.StationSpacing(), profile().v_min_m_s <= 0.0, allowed);
  };
  const Outcome o = Fly(GetParam(),
                        {{{20, 20, 20}, station(0)},
                         {{30, 10, 10}, station(1)},
                         {{10, 30, 10}, station(2)},
                         {{10, 10, 30}, station(3)}},
                        80.0, region);
  ExpectSafe(o);
  EXPECT_EQ(o.wall_contacts, 0u) << GetParam();
}

TEST_P(EncounterTest, ClimbingAnEdgePastAVehicleHoldingItsStation) {
  // the edge of two walls, as intruders.yaml trial 15 met it: vertices beyond both walls are held
  // on the edge, so a vehicle climbing it to its own meets one holding a station there, a little
  // off its path and toward the region. Its right, nearly into a wall, could not be flown: it
  // stood below for the round's timeout. It must pass without touching either
  if (profile().v_min_m_s > 0.0) GTEST_SKIP() << "a vehicle that cannot stop does not hold an edge";
  const Box region{{0, 0, 0}, {56, 56, 56}};
  // (the quadrotor's geometry there, scaled by radius and safety distance)
  const double r = profile().radius_m;
  const double safety_m = 2.0 * r + engine::AvoidanceConfig{}.separation_margin_m;
  const Vec3 start{r * 2.3, r * 2.37, 36.56};
  const Vec3 holder = start + Vec3{0.31, 0.12, 0.84} * (safety_m / 0.9);
  const Vec3 goal{r * 2.67, r * 2.67, 55.2};
  const Outcome o = Fly(GetParam(), {{start, goal}, {holder, holder}}, 60.0, region);
  ExpectSafe(o);
  EXPECT_EQ(o.wall_contacts, 0u) << GetParam();
  EXPECT_LT(o.final_distance_m[0], reach_m()) << GetParam();
}

TEST_P(EncounterTest, ClimbingAWallBelowAVehicleHoldingItsStation) {
  // a vehicle climbs beside a wall to a vertex beyond the ceiling (held just below it) and meets a
  // vehicle holding its station above, a little off its path toward the region (intruders.yaml
  // trials 28 and 49). The side ORCA steers to is into the wall; it must step aside the other
  // way and climb past, not stand below for the round's timeout (it did for eight rounds)
  if (profile().v_min_m_s > 0.0) GTEST_SKIP() << "a vehicle that cannot stop does not hold a wall";
  const double size = 56.0;
  const Box region{{0, 0, 0}, {size, size, size}};
  const double r = profile().radius_m;
  const double k = (2.0 * r + engine::AvoidanceConfig{}.separation_margin_m) / 0.9;
  struct Case {
    Vec3 start, holder_offset, goal;
    double yaw_rad;  // as the vehicle stood there
  };
  // (the quadrotor's geometry there, scaled by radius and safety distance)
  const Case cases[2] = {
      // trial 28: near the edge of two walls
      {{size - r * 5.51, size - r * 2.35, 36.45},
       Vec3{-0.092, -0.331, 2.331} * k,
       {size - r * 5.67, size - r * 2.67, 55.2},
       0.737},
      // trial 49: one wall
      {{r * 2.33, size - r * 8.23, 34.96},
       Vec3{0.34, -0.09, 2.40} * k,
       {r * 2.67, size - r * 8.37, 55.2},
       3.10},
  };
  for (const Case& c : cases) {
    const Vec3 holder = c.start + c.holder_offset;
    const Outcome o =
        Fly(GetParam(), {{c.start, c.goal, 0.0, c.yaw_rad}, {holder, holder}}, 60.0, region);
    ExpectSafe(o);
    EXPECT_EQ(o.wall_contacts, 0u) << GetParam();
    EXPECT_LT(o.final_distance_m[0], reach_m()) << GetParam() << " from z " << c.start.z;
  }
}

TEST_P(EncounterTest, SideBySideEachHeadingALittleTowardTheOther) {
  // two vehicles a safety distance apart, each sent to a point ahead and below whose bearing
  // leans toward the other (two holders of nearby stations, intruders.yaml trial 2): each must
  // take its step aside and go, not stand for ever facing its goal
  if (profile().v_min_m_s > 0.0) GTEST_SKIP() << "a vehicle that cannot stop is never at rest";
  const double safety_m = 2.0 * profile().radius_m + engine::AvoidanceConfig{}.separation_margin_m;
  const double k = safety_m / 0.9;
  const Vec3 a{0, 0, 0}, b{0, safety_m, 0};
  const Vec3 goal_a = a + Vec3{1.59, 0.44, -1.26} * k;
  const Vec3 goal_b = b + Vec3{1.57, -0.46, -3.8} * k;
  const Outcome o = Fly(GetParam(), {{a, goal_a}, {b, goal_b}}, 30.0);
  ExpectSafe(o);
  EXPECT_LT(o.final_distance_m[0], reach_m()) << GetParam();
  EXPECT_LT(o.final_distance_m[1], reach_m()) << GetParam();
}

TEST_P(EncounterTest, PassingVerticallyBesideTwoWalls) {
  // one climbs, the other dives, both drifting the same way off the vertical, 0.7 safety
  // distances apart across, with two walls a few metres off (the geometry of search_failure.yaml
  // trial 44, where two such vehicles met under an earlier wall law). The rights of their own
  // paths are the same way here; the rights of their closing velocities, which the right-of-way
  // rule now takes, are opposite. (ORCA alone parts them in this isolated case too: the contact
  // of trial 44 has not been reproduced outside its run)
  if (profile().v_min_m_s > 0.0) GTEST_SKIP() << "a vehicle that cannot stop cannot fly vertically";
  const double safety_m = 2.0 * profile().radius_m + engine::AvoidanceConfig{}.separation_margin_m;
  const double across = 0.7 * safety_m / 0.9;
  const Box region{{-40, -2.6, -40}, {3.5, 40, 40}};
  const Outcome o = Fly(GetParam(),
                        {{{0, 0, -15}, {1.0, 0, 15}}, {{across, 0, 15}, {across + 1.0, 0, -15}}},
                        40.0, region);
  ExpectSafe(o);
  EXPECT_EQ(o.wall_contacts, 0u) << GetParam();
  EXPECT_LT(o.final_distance_m[0], reach_m()) << GetParam();
  EXPECT_LT(o.final_distance_m[1], reach_m()) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Profiles, EncounterTest,
                         ::testing::Values("quadrotor", "fixed_wing", "hovering_auv",
                                           "torpedo_auv"),
                         [](const auto& p) { return p.param; });

TEST(AvoidanceSwitchTest, OffReproducesThePassThroughContact) {
  // avoidance off: a head-on pair meets (the contact the filter exists to prevent)
  const Outcome off = Fly("quadrotor", {{{-20, 0, 0}, {20, 0, 0}}, {{20, 0, 0}, {-20, 0, 0}}}, 20.0,
                          {{-200, -200, -200}, {200, 200, 200}}, false);
  EXPECT_GE(off.collisions, 1u);
  const Outcome on = Fly("quadrotor", {{{-20, 0, 0}, {20, 0, 0}}, {{20, 0, 0}, {-20, 0, 0}}}, 20.0);
  EXPECT_EQ(on.collisions, 0u);
}

TEST(AvoidanceDeterminismTest, ConvergingRunHashesAreEqualAndGolden) {
  std::vector<Leg> legs;
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * kPi * i / 12.0;
    const Vec3 dir{std::cos(a), std::sin(a), 0.1 * std::sin(3 * a)};
    legs.push_back({dir * 20.0, dir * -20.0});
  }
  const Outcome a = Fly("quadrotor", legs, 20.0);
  const Outcome b = Fly("quadrotor", legs, 20.0);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.collisions, 0u);
  // golden: change only on purpose, and say why in the commit
  EXPECT_EQ(a.hash, 0x4f978462f16f081bull) << std::hex << a.hash;
}

}  // namespace
}  // namespace swarm3d::controllers
