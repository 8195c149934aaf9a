// Shapes of ch. 2.4: the inside tests, the shape's vertices in a rotated frame, and St1–St3 in an
// ideal round harness ending with every vehicle on its own vertex inside the shape.
#include "controllers/shape_formation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "engine/rng.h"

namespace swarm3d::controllers {
namespace {

using engine::Box;
using engine::Vec3;

TEST(ShapeFormationTest, InsideTestsFollowTheThesisEquations) {
  ShapeSpec s;
  s.kind = ShapeKind::kSphere;
  s.radius_m = 10;
  EXPECT_TRUE(InsideShape(s, {6, 6, 5}));
  EXPECT_FALSE(InsideShape(s, {6, 6, 6}));
  s.kind = ShapeKind::kCuboid;
  s.half_extents_m = {5, 3, 2};
  EXPECT_TRUE(InsideShape(s, {-4.9, 2.9, 1.9}));
  EXPECT_FALSE(InsideShape(s, {0, 3.1, 0}));
  s.kind = ShapeKind::kTorus;
  s.major_radius_m = 10;
  s.minor_radius_m = 3;
  EXPECT_TRUE(InsideShape(s, {0, 10, 2.9}));
  EXPECT_FALSE(InsideShape(s, {0, 0, 0}));  // the hole
  EXPECT_FALSE(InsideShape(s, {13.1, 0, 0}));
  s.kind = ShapeKind::kEllipsoid;
  s.semi_axes_m = {10, 5, 2};
  EXPECT_TRUE(InsideShape(s, {9.9, 0, 0}));
  EXPECT_FALSE(InsideShape(s, {0, 0, 2.1}));
}

TEST(ShapeFormationTest, ShapeVerticesAreTheVerticesInsideInTheGridFrame) {
  ShapeSpec s;
  s.kind = ShapeKind::kCuboid;
  s.half_extents_m = {20, 10, 6};
  // yaw 90°: the cuboid's long axis turns onto world y
  const Lattice lattice(GridKind::kTruncatedOctahedron, 5.0,
                        GridFrame{{50, 50, 50}, 3.14159265358979323846 / 2, 0.0});
  const auto vs = ShapeVertices(lattice, s);
  ASSERT_FALSE(vs.empty());
  double max_x = 0, max_y = 0;
  for (const VertexIndex& v : vs) {
    const Vec3 p = lattice.Position(v) - Vec3{50, 50, 50};
    max_x = std::max(max_x, std::abs(p.x));
    max_y = std::max(max_y, std::abs(p.y));
  }
  EXPECT_LE(max_x, 10 + 1e-9);
  EXPECT_GT(max_y, 10.0);
  EXPECT_LE(max_y, 20 + 1e-9);
  // about one vertex per cell volume
  const double cell_m3 = lattice.VolumetricQuotient() * 4.0 / 3.0 * 3.14159265358979 * 125.0;
  EXPECT_NEAR(static_cast<double>(vs.size()), 40.0 * 20 * 12 / cell_m3, 12.0);
}

// Agents agree on the grid origin only to within millimetres; vertices that lie exactly on the
// shape's surface must still be the same for all of them (they were not: a sphere run ended with
// vehicles on surface vertices that the evaluator's agent counted as outside, and never finished).
TEST(ShapeFormationTest, SurfaceVerticesDoNotDependOnTheAgreedOriginsLastBits) {
  ShapeSpec s;
  s.kind = ShapeKind::kSphere;
  s.radius_m = 20;  // on the truncated-octahedral grid of R_s = 5 m, vertices lie exactly on it
  engine::Rng rng(7);
  // axis-aligned (surface vertices also on the bounding box's faces) and turned
  for (const GridFrame& a :
       {GridFrame{{30.0, 30.0, 30.0}}, GridFrame{{30.0, 30.0, 30.0}, 0.4, 0.1}}) {
    const Lattice reference(GridKind::kTruncatedOctahedron, 5.0, a);
    const std::vector<VertexIndex> expected = ShapeVertices(reference, s);
    int on_surface = 0;
    for (const VertexIndex& v : expected) {
      on_surface += std::abs(Norm(reference.Position(v) - a.origin_m) - 20.0) < 1e-9;
    }
    EXPECT_GT(on_surface, 0) << "the case this test is about: vertices on the surface";
    for (int trial = 0; trial < 50; ++trial) {
      const Vec3 jitter{rng.Uniform(-5e-3, 5e-3), rng.Uniform(-5e-3, 5e-3),
                        rng.Uniform(-5e-3, 5e-3)};
      const Lattice other(GridKind::kTruncatedOctahedron, 5.0,
                          GridFrame{a.origin_m + jitter, a.yaw_rad + rng.Uniform(-1e-6, 1e-6),
                                    a.pitch_rad + rng.Uniform(-1e-6, 1e-6)});
      EXPECT_EQ(ShapeVertices(other, s), expected) << "trial " << trial;
    }
  }
}

TEST(ShapeFormationTest, StagesEndWithEveryVehicleOnItsOwnVertexInsideTheShape) {
  const Box region{{0, 0, 0}, {60, 60, 60}};
  ShapeSpec shape;
  shape.kind = ShapeKind::kTorus;
  shape.major_radius_m = 14;
  shape.minor_radius_m = 6;
  SpreadParams params;
  params.agree_orientation = true;
  const TargetVertices targets = [shape](const Lattice& lattice, const Box& r) {
    std::vector<VertexIndex> vs = ShapeVertices(lattice, shape);
    std::erase_if(vs, [&](const VertexIndex& v) { return !r.Contains(lattice.Position(v)); });
    return vs;
  };
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const uint32_t n = 30;
    std::vector<std::unique_ptr<SpreadAgent>> agents;
    std::vector<Vec3> pos;
    std::vector<double> yaw;
    engine::Rng rng(seed, 0, engine::StreamKind::kPlacement, 0);
    for (uint32_t i = 0; i < n; ++i) {
      agents.push_back(std::make_unique<SpreadAgent>(params, targets));
      AgentContext c;
      c.id = VehicleId{i};
      c.vehicle_count = n;
      c.region = region;
      c.sensing_range_m = 5.0;
      c.comm_range_m = 60.0;
      c.seed = seed;
      agents.back()->Reset(c);
      pos.push_back(rng.InBox(Box{{15, 15, 15}, {45, 45, 45}}));
      yaw.push_back(rng.Uniform(-1.0, 1.0));
    }
    // ideal rounds: vehicles jump to their goals, messages reach everyone one round later
    std::vector<std::shared_ptr<const MessagePayload>> outbox(n);
    bool formed = false;
    for (uint64_t round = 0; round < 600 && !formed; ++round) {
      std::vector<std::shared_ptr<const MessagePayload>> sent(n);
      for (uint32_t i = 0; i < n; ++i) {
        std::vector<Message> inbox;
        for (uint32_t j = 0; j < n; ++j) {
          if (j != i && outbox[j]) inbox.push_back({VehicleId{j}, outbox[j]});
        }
        Observation o;
        o.round = round;
        o.round_start = true;
        o.self.pose.position_m = pos[i];
        o.self.pose.yaw_rad = yaw[i];
        o.inbox = inbox;
        sent[i] = agents[i]->Step(o).broadcast;
      }
      for (uint32_t i = 0; i < n; ++i)
        pos[i] = agents[i]->base_m();
      outbox = std::move(sent);
      // formed: all spreading, each on a distinct vertex of the shape in the common frame
      const Lattice common = agents[0]->CurrentLattice();
      const auto vs = targets(common, region);
      const std::set<VertexIndex> in(vs.begin(), vs.end());
      std::map<VertexIndex, int> holders;
      bool ok = true;
      for (uint32_t i = 0; i < n; ++i) {
        ok = ok && agents[i]->stage() == SpreadStage::kSpread;
        const VertexIndex v = common.Nearest(pos[i]);
        ok = ok && in.count(v) == 1 && ++holders[v] == 1;
      }
      formed = ok;
    }
    EXPECT_TRUE(formed) << "seed " << seed;
    // the frame's yaw was agreed too: every agent holds the same one
    for (const auto& a : agents) EXPECT_NEAR(a->yaw_rad(), agents[0]->yaw_rad(), 1e-2);
  }
}

TEST(ShapeFormationTest, FactoryBuildsEveryShape) {
  const AlgorithmInfo info = ShapeAlgorithmInfo();
  EXPECT_EQ(info.name, "shape");
  RunContext run;
  run.world.region = Box{{0, 0, 0}, {100, 100, 100}};
  run.world.placement.box = run.world.region;
  run.world.sensing.range_m = 5.0;
  run.world.comms.range_m = 40.0;
  run.world.vehicle_count = 20;
  for (const char* name : {"sphere", "cuboid", "torus", "ellipsoid"}) {
    ParamSet set = DefaultParams(info.params);
    set.Set("shape", std::string(name));
    EXPECT_NE(info.make(set, run), nullptr) << name;
  }
  ParamSet bad = DefaultParams(info.params);
  bad.Set("shape", std::string("torus"));
  bad.Set("minor_radius_m", 30.0);
  EXPECT_THROW(info.make(bad, run), ParamError);
}

}  // namespace
}  // namespace swarm3d::controllers
