#include "engine/region.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/rng.h"

namespace swarm3d::engine {
namespace {

bool InWall(const WallBox& w, const Vec3& p) {
  const Vec3 d = p - w.center_m;
  return std::abs(d.x) <= w.half_extents_m.x && std::abs(d.y) <= w.half_extents_m.y &&
         std::abs(d.z) <= w.half_extents_m.z;
}

TEST(Region, WallsCloseEveryPointJustOutsideTheBox) {
  const Box box{{-3, 0, 10}, {7, 4, 30}};
  const double t = 0.5;
  const Region region(box, t);
  Rng rng(1);
  for (int k = 0; k < 5000; ++k) {
    // a point in the shell of thickness t around the box (faces, edges and corners)
    const Vec3 p = rng.InBox({box.min - Vec3{t, t, t}, box.max + Vec3{t, t, t}});
    bool in_any = false;
    for (const WallBox& w : region.walls()) in_any = in_any || InWall(w, p);
    EXPECT_EQ(in_any, !box.Contains(p)) << p.x << " " << p.y << " " << p.z;
  }
}

TEST(Region, WallsLieOutsideTheBox) {
  const Box box{{0, 0, 0}, {10, 20, 30}};
  const Region region(box, 2.0);
  Rng rng(2);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 p = rng.InBox({box.min + Vec3{1e-9, 1e-9, 1e-9}, box.max - Vec3{1e-9, 1e-9, 1e-9}});
    for (const WallBox& w : region.walls()) EXPECT_FALSE(InWall(w, p));
  }
  for (const WallBox& w : region.walls()) {
    const double thinnest = std::min({w.half_extents_m.x, w.half_extents_m.y, w.half_extents_m.z});
    EXPECT_DOUBLE_EQ(thinnest, 1.0);
  }
}

TEST(Region, ShrunkAndSafeThickness) {
  const Region region({{0, 0, 0}, {10, 10, 10}}, 1.0);
  const Box s = region.Shrunk(2.0);
  EXPECT_EQ(s.min, (Vec3{2, 2, 2}));
  EXPECT_EQ(s.max, (Vec3{8, 8, 8}));
  EXPECT_DOUBLE_EQ(Region::SafeThickness(1.0, 8.0, 0.01), 1.0);
  EXPECT_GE(Region::SafeThickness(0.01, 8.0, 0.1), 4 * 8.0 * 0.1);
}

TEST(Region, RejectsEmptyBoxesAndWalls) {
  EXPECT_THROW(Region({{0, 0, 0}, {0, 1, 1}}, 1.0), std::invalid_argument);
  EXPECT_THROW(Region({{0, 0, 0}, {1, 1, 1}}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm3d::engine
