#include "controllers/formation_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace swarm3d::controllers {
namespace {

using engine::Distance;
using engine::Vec3;

ParamSet ConfigParams() { return DefaultParams(FormationConfigParams()); }

std::string ErrorKey(const ParamSet& params, uint32_t n) {
  try {
    BuildFormationConfig(params, n, 1, 0);
  } catch (const ParamError& e) {
    return e.key;
  }
  return "";
}

TEST(FormationConfig, LineIsCentredAndEvenlySpaced) {
  const auto slots = LineSlots(6, 30.0);
  ASSERT_EQ(slots.size(), 6u);
  Vec3 sum;
  for (size_t i = 0; i < slots.size(); ++i) {
    sum += slots[i];
    if (i > 0) {
      EXPECT_NEAR(Distance(slots[i], slots[i - 1]), 30.0, 1e-12);
    }
    EXPECT_EQ(slots[i].x, 0.0);
    EXPECT_EQ(slots[i].z, 0.0);
  }
  EXPECT_NEAR(engine::Norm(sum), 0.0, 1e-9);
}

TEST(FormationConfig, TetrahedronIsRegularCentredWithALevelFace) {
  const auto slots = TetrahedronSlots(25.0);
  ASSERT_EQ(slots.size(), 4u);
  Vec3 sum;
  for (size_t i = 0; i < 4; ++i) {
    sum += slots[i];
    for (size_t j = i + 1; j < 4; ++j) EXPECT_NEAR(Distance(slots[i], slots[j]), 25.0, 1e-9);
  }
  EXPECT_NEAR(engine::Norm(sum), 0.0, 1e-9);
  EXPECT_NEAR(slots[0].z, slots[1].z, 1e-12);
  EXPECT_NEAR(slots[1].z, slots[2].z, 1e-12);
}

TEST(FormationConfig, RandomKeepsSpacingAndIsSeeded) {
  engine::Rng a(7, 0, engine::StreamKind::kScenario, 0), b(7, 0, engine::StreamKind::kScenario, 0);
  engine::Rng c(7, 1, engine::StreamKind::kScenario, 0);
  const auto sa = RandomSlots(8, 20.0, 80.0, a);
  const auto sb = RandomSlots(8, 20.0, 80.0, b);
  const auto sc = RandomSlots(8, 20.0, 80.0, c);
  ASSERT_EQ(sa.size(), 8u);
  EXPECT_EQ(sa, sb);
  EXPECT_NE(sa, sc);
  for (size_t i = 0; i < sa.size(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(sa[i][k]), 40.0);
    for (size_t j = i + 1; j < sa.size(); ++j) EXPECT_GE(Distance(sa[i], sa[j]), 20.0);
  }
  engine::Rng d(7);
  EXPECT_TRUE(RandomSlots(10, 100.0, 10.0, d).empty());
}

TEST(FormationConfig, ConnectingRadiusIsTheBottleneck) {
  const auto slots = LineSlots(5, 30.0);
  const double r = ConnectingRadius(slots);
  EXPECT_NEAR(r, 30.0, 1e-6);
  const auto edges = EdgesWithin(slots, r);
  EXPECT_EQ(edges.size(), 4u);
  EXPECT_TRUE(IsConnected(5, edges));
  EXPECT_FALSE(IsConnected(5, EdgesWithin(slots, 29.9)));
  EXPECT_TRUE(IsConnected(1, {}));
  EXPECT_FALSE(IsConnected(3, {{0, 1}}));
}

TEST(FormationConfig, PermutationCheck) {
  EXPECT_TRUE(IsPermutation({2, 0, 1}, 3));
  EXPECT_FALSE(IsPermutation({0, 0, 1}, 3));
  EXPECT_FALSE(IsPermutation({0, 1, 3}, 3));
  EXPECT_FALSE(IsPermutation({0, 1}, 3));
}

TEST(FormationConfig, FrameIsOrthonormalAndLevelFrameHasZUp) {
  for (double pitch : {0.0, 0.4, -0.9}) {
    const FormationFrame f = FormationFrame::FromHeading(1.1, pitch);
    EXPECT_NEAR(engine::Norm(f.x), 1.0, 1e-12);
    EXPECT_NEAR(engine::Norm(f.y), 1.0, 1e-12);
    EXPECT_NEAR(engine::Norm(f.z), 1.0, 1e-12);
    EXPECT_NEAR(engine::Dot(f.x, f.y), 0.0, 1e-12);
    EXPECT_NEAR(engine::Dot(f.x, f.z), 0.0, 1e-12);
    EXPECT_NEAR(engine::Dot(f.y, f.z), 0.0, 1e-12);
    const Vec3 v{1.5, -2.0, 3.0};
    const Vec3 back = f.ToLocal(f.ToWorld(v));
    EXPECT_NEAR(Distance(back, v), 0.0, 1e-12);
  }
  const FormationFrame level = FormationFrame::FromHeading(-2.0, 0.0);
  EXPECT_NEAR(level.z.z, 1.0, 1e-12);
}

TEST(FormationConfig, BuildsNamedListedAndGivenGraphs) {
  ParamSet p = ConfigParams();
  FormationConfig edge = BuildFormationConfig(p, 6, 1, 0);
  EXPECT_EQ(edge.slots_m.size(), 6u);
  EXPECT_EQ(edge.edges.size(), 5u);
  EXPECT_EQ(edge.adjacency[0], std::vector<uint32_t>{1});
  EXPECT_EQ(edge.adjacency[2], (std::vector<uint32_t>{1, 3}));

  p.Set("configuration", std::string("list"));
  p.Set("slots", std::vector<double>{0, 0, 0, 30, 0, 0, 0, 30, 0});
  p.Set("graph_edges", std::vector<double>{0, 1, 2, 0});
  FormationConfig listed = BuildFormationConfig(p, 3, 1, 0);
  EXPECT_EQ(listed.slots_m[1], (Vec3{30, 0, 0}));
  EXPECT_EQ(listed.edges, (std::vector<SlotEdge>{{0, 1}, {0, 2}}));

  ParamSet r = ConfigParams();
  r.Set("configuration", std::string("random"));
  EXPECT_EQ(BuildFormationConfig(r, 6, 3, 2).slots_m, BuildFormationConfig(r, 6, 3, 2).slots_m);
  EXPECT_NE(BuildFormationConfig(r, 6, 3, 2).slots_m, BuildFormationConfig(r, 6, 3, 1).slots_m);
}

TEST(FormationConfig, ErrorsNameTheKey) {
  ParamSet p = ConfigParams();
  p.Set("configuration", std::string("tetrahedron"));
  EXPECT_EQ(ErrorKey(p, 5), "configuration");
  p.Set("configuration", std::string("list"));
  p.Set("slots", std::vector<double>{0, 0, 0, 1, 1});
  EXPECT_EQ(ErrorKey(p, 2), "slots");
  p.Set("slots", std::vector<double>{0, 0, 0, 30, 0, 0, 60, 0, 0});
  p.Set("graph_edges", std::vector<double>{0, 1, 2});
  EXPECT_EQ(ErrorKey(p, 3), "graph_edges");
  p.Set("graph_edges", std::vector<double>{0, 1});
  EXPECT_EQ(ErrorKey(p, 3), "graph_edges");  // slot 2 unreachable
  p.Set("graph_edges", std::vector<double>{0, 3});
  EXPECT_EQ(ErrorKey(p, 3), "graph_edges");  // index out of range
  p.Set("graph_edges", std::vector<double>{});
  p.Set("graph_radius_m", 10.0);
  EXPECT_EQ(ErrorKey(p, 3), "graph_radius_m");
  ParamSet r = ConfigParams();
  r.Set("configuration", std::string("random"));
  r.Set("random_extent_m", 5.0);
  EXPECT_EQ(ErrorKey(r, 6), "random_extent_m");
}

}  // namespace
}  // namespace swarm3d::controllers
