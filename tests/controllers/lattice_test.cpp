// Lattice: exact nearest vertex against brute force, neighbour shells, vertex sets of a region,
// volumetric quotients and the connectivity ratios of thesis ch. 2.
#include "controllers/lattice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "engine/rng.h"

namespace swarm3d::controllers {
namespace {

using engine::Box;
using engine::Rng;
using engine::Vec3;

constexpr GridKind kAllGrids[] = {GridKind::kTruncatedOctahedron, GridKind::kCube,
                                  GridKind::kHexagonalPrism, GridKind::kRhombicDodecahedron};

/// The nearest vertex by scanning every index within ±4 of a start index.
VertexIndex BruteNearest(const Lattice& lattice, const Vec3& p, const VertexIndex& start) {
  VertexIndex best = start;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -4; k <= 4; ++k) {
        const VertexIndex v{start.i + i, start.j + j, start.k + k};
        const double d = engine::Distance(lattice.Position(v), p);
        if (d < best_d) {
          best_d = d;
          best = v;
        }
      }
  return best;
}

TEST(LatticeTest, NearestEqualsBruteForceOnEveryGrid) {
  Rng rng(7, 0, engine::StreamKind::kScenario, 1);
  for (GridKind kind : kAllGrids) {
    const GridFrame frame{{3.0, -2.0, 5.0}, 0.7, -0.4};
    const Lattice lattice(kind, 10.0, frame);
    for (int n = 0; n < 400; ++n) {
      const Vec3 p = rng.InBox(Box{{-60, -60, -60}, {60, 60, 60}});
      const VertexIndex got = lattice.Nearest(p);
      const VertexIndex want = BruteNearest(lattice, p, got);
      // equal distances (a tie may pick either vertex, but ties have measure zero here)
      EXPECT_NEAR(engine::Distance(lattice.Position(got), p),
                  engine::Distance(lattice.Position(want), p), 1e-9)
          << GridName(kind);
      EXPECT_EQ(got, want) << GridName(kind);
    }
  }
}

TEST(LatticeTest, NearestOfAVertexIsItself) {
  for (GridKind kind : kAllGrids) {
    const Lattice lattice(kind, 4.0, GridFrame{{1, 2, 3}, -1.2, 0.3});
    for (const VertexIndex v :
         {VertexIndex{0, 0, 0}, VertexIndex{3, -2, 5}, VertexIndex{-7, 1, 0}}) {
      EXPECT_EQ(lattice.Nearest(lattice.Position(v)), v) << GridName(kind);
    }
  }
}

TEST(LatticeTest, EveryPointIsWithinSensingRangeOfItsNearestVertex) {
  // R_s is each cell's circumradius: no point is farther than R_s from its nearest vertex, and
  // some points come close to it
  Rng rng(8, 0, engine::StreamKind::kScenario, 2);
  for (GridKind kind : kAllGrids) {
    const Lattice lattice(kind, 2.0);
    double worst = 0.0;
    for (int n = 0; n < 20000; ++n) {
      const Vec3 p = rng.InBox(Box{{-10, -10, -10}, {10, 10, 10}});
      worst = std::max(worst, engine::Distance(lattice.Position(lattice.Nearest(p)), p));
    }
    EXPECT_LE(worst, 2.0 + 1e-9) << GridName(kind);
    EXPECT_GT(worst, 1.8) << GridName(kind);
  }
}

TEST(LatticeTest, InteriorNeighbourCounts) {
  const int face[] = {14, 6, 8, 12};
  const int nearest[] = {8, 6, 2, 12};  // HP: the vertical pair at 1.155 R_s
  for (size_t g = 0; g < 4; ++g) {
    const Lattice lattice(kAllGrids[g], 1.0);
    EXPECT_EQ(lattice.NeighbourCount(Neighbourhood::kFace), face[g]) << GridName(kAllGrids[g]);
    EXPECT_EQ(lattice.NeighbourCount(Neighbourhood::kNearest), nearest[g]);
    EXPECT_EQ(lattice.NeighbourCount(Neighbourhood::kIndex27), 26);
    // every neighbourhood reaches every vertex, but the hexagonal prism's vertical pair
    EXPECT_TRUE(lattice.NeighbourhoodSpansSpace(Neighbourhood::kFace));
    EXPECT_TRUE(lattice.NeighbourhoodSpansSpace(Neighbourhood::kIndex27));
    EXPECT_EQ(lattice.NeighbourhoodSpansSpace(Neighbourhood::kNearest),
              kAllGrids[g] != GridKind::kHexagonalPrism);
    // the nearest shell is the closest: no other neighbour is nearer
    const auto shell = lattice.Neighbours(VertexIndex{}, Neighbourhood::kNearest);
    const double closest =
        Distance(lattice.Position(shell.front()), lattice.Position(VertexIndex{}));
    EXPECT_NEAR(closest, lattice.VertexSpacing(), 1e-9) << GridName(kAllGrids[g]);
    const VertexIndex v{2, -1, 4};
    const auto ns = lattice.Neighbours(v, Neighbourhood::kFace);
    EXPECT_EQ(std::set<VertexIndex>(ns.begin(), ns.end()).size(), ns.size());
    EXPECT_EQ(std::count(ns.begin(), ns.end(), v), 0);
  }
}

TEST(LatticeTest, FaceNeighboursAreExactlyTheAdjacentVoronoiCells) {
  // the midpoint between v and a face neighbour is equidistant from both and nearer than any
  // other vertex; for a non-neighbour at least one other vertex is nearer to the midpoint
  for (GridKind kind : kAllGrids) {
    const Lattice lattice(kind, 1.0);
    const VertexIndex v{0, 0, 0};
    const auto ns = lattice.Neighbours(v, Neighbourhood::kFace);
    for (const VertexIndex& u : ns) {
      const Vec3 mid = (lattice.Position(u) + lattice.Position(v)) * 0.5;
      const double half = engine::Distance(mid, lattice.Position(v));
      for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
          for (int k = -3; k <= 3; ++k) {
            const VertexIndex w{i, j, k};
            if (w == v || w == u) continue;
            EXPECT_GT(engine::Distance(mid, lattice.Position(w)), half + 1e-9) << GridName(kind);
          }
    }
    // the face shell's farthest member sets the connectivity ratio R_c/R_s
    double farthest = 0.0;
    for (const VertexIndex& u : ns)
      farthest = std::max(farthest, engine::Norm(lattice.Position(u)));
    EXPECT_NEAR(farthest, lattice.RequiredCommRatio(), 1e-12) << GridName(kind);
  }
}

TEST(LatticeTest, VolumetricQuotientsAndCommRatios) {
  const double vq[] = {0.6833, 0.3676, 0.4775, 0.4775};
  const double rc[] = {4.0 / std::sqrt(5.0), 2.0 / std::sqrt(3.0), std::sqrt(2.0), std::sqrt(2.0)};
  for (size_t g = 0; g < 4; ++g) {
    const Lattice lattice(kAllGrids[g], 3.0);
    EXPECT_NEAR(lattice.VolumetricQuotient(), vq[g], 5e-5) << GridName(kAllGrids[g]);
    EXPECT_NEAR(lattice.RequiredCommRatio(), rc[g], 1e-12);
  }
}

TEST(LatticeTest, TruncatedOctahedronFollowsTheThesisFormula) {
  // thesis V_1: (x + (2a+c)d, y + (2b+c)d, z + c·d), d = 2R_s/√5
  const double rs = 5.0, d = 2 * rs / std::sqrt(5.0);
  const Lattice lattice(GridKind::kTruncatedOctahedron, rs, GridFrame{{1, 1, 1}});
  const Vec3 p = lattice.Position({2, -1, 3});
  EXPECT_NEAR(p.x, 1 + 7 * d, 1e-12);
  EXPECT_NEAR(p.y, 1 + 1 * d, 1e-12);
  EXPECT_NEAR(p.z, 1 + 3 * d, 1e-12);
}

TEST(LatticeTest, FrameRotatesTheLatticeXAxisOntoTheCentreline) {
  const Lattice lattice(GridKind::kCube, std::sqrt(3.0) / 2.0, GridFrame{{0, 0, 0}, 0.5, 0.3});
  const Vec3 x = lattice.Position({1, 0, 0});
  const Vec3 c = engine::Centreline(0.5, 0.3);
  EXPECT_NEAR(x.x, c.x, 1e-12);
  EXPECT_NEAR(x.y, c.y, 1e-12);
  EXPECT_NEAR(x.z, c.z, 1e-12);
}

TEST(LatticeTest, InsideSetIsTheVerticesInTheRegion) {
  const Box region{{0, 0, 0}, {50, 40, 30}};
  for (GridKind kind : kAllGrids) {
    const Lattice lattice(kind, 5.0, GridFrame{{1.5, 2.5, -0.5}, 0.3, 0.2});
    const auto vs = lattice.VerticesIn(region, VertexSet::kInside);
    ASSERT_FALSE(vs.empty());
    EXPECT_TRUE(std::is_sorted(vs.begin(), vs.end()));
    for (const VertexIndex& v : vs) EXPECT_TRUE(region.Contains(lattice.Position(v), -1e-9));
    // the set is complete: every vertex nearest a point of the region that lies inside is in it
    Rng rng(9, 0, engine::StreamKind::kScenario, 3);
    const std::set<VertexIndex> in(vs.begin(), vs.end());
    for (int n = 0; n < 3000; ++n) {
      const VertexIndex v = lattice.Nearest(rng.InBox(region));
      if (region.Contains(lattice.Position(v))) {
        EXPECT_EQ(in.count(v), 1u) << GridName(kind);
      }
    }
  }
}

TEST(LatticeTest, InsideSetLeavesGapsAtTheBoundary) {
  // the thesis's V ∩ M does not cover M: some points near the walls are farther than R_s
  const Box region{{0, 0, 0}, {50, 50, 50}};
  Rng rng(10, 0, engine::StreamKind::kScenario, 4);
  for (GridKind kind : kAllGrids) {
    const Lattice lattice(kind, 5.0, GridFrame{{1.0, 2.0, 3.0}, 0.5, 0.3});
    const auto vs = lattice.VerticesIn(region, VertexSet::kInside);
    int uncovered = 0;
    for (int n = 0; n < 4000; ++n) {
      const Vec3 p = rng.InBox(region);
      double best = std::numeric_limits<double>::infinity();
      for (const VertexIndex& v : vs)
        best = std::min(best, engine::Distance(lattice.Position(v), p));
      uncovered += best > 5.0;
    }
    EXPECT_GT(uncovered, 0) << GridName(kind);
  }
}

TEST(LatticeTest, CoveringSetCoversAndIsTight) {
  const Box region{{0, 0, 0}, {40, 30, 25}};
  for (GridKind kind : kAllGrids) {
    const Lattice lattice(kind, 5.0, GridFrame{{0.7, -1.1, 2.3}, 0.4, -0.25});
    const auto vs = lattice.VerticesIn(region, VertexSet::kCovering);
    const std::set<VertexIndex> cover(vs.begin(), vs.end());
    const auto inside = lattice.VerticesIn(region, VertexSet::kInside);
    for (const VertexIndex& v : inside) EXPECT_EQ(cover.count(v), 1u);
    // every sampled point's own cell is chosen, so it is within R_s of a chosen vertex; count
    // which chosen cells were hit
    Rng rng(11, 0, engine::StreamKind::kScenario, 5);
    std::set<VertexIndex> hit;
    for (int n = 0; n < 60000; ++n) {
      const Vec3 p = rng.InBox(region);
      const VertexIndex v = lattice.Nearest(p);
      ASSERT_EQ(cover.count(v), 1u) << GridName(kind);
      EXPECT_LE(engine::Distance(lattice.Position(v), p), 5.0 + 1e-9);
      hit.insert(v);
    }
    // exactness: a chosen cell that the sample missed must still meet the region, so a dense
    // sample of the region near that vertex finds a point whose nearest vertex it is (all but
    // at most three slivers at edges; the R_s-ball superset would add 1 / 56 / 40 / 19 cells here)
    int witnessed = 0, missed = 0;
    for (const VertexIndex& v : vs) {
      if (hit.count(v) != 0) continue;
      ++missed;
      const Vec3 c = lattice.Position(v);
      // the cell reaches at most R_s − (outside distance) into the region along each axis
      Box near{region.Clamp(c - Vec3{5, 5, 5}), region.Clamp(c + Vec3{5, 5, 5})};
      const Vec3 o = c - region.Clamp(c);
      near.min = {o.x > 0 ? region.max.x - (5 - o.x) : near.min.x,
                  o.y > 0 ? region.max.y - (5 - o.y) : near.min.y,
                  o.z > 0 ? region.max.z - (5 - o.z) : near.min.z};
      near.max = {o.x < 0 ? region.min.x + (5 + o.x) : near.max.x,
                  o.y < 0 ? region.min.y + (5 + o.y) : near.max.y,
                  o.z < 0 ? region.min.z + (5 + o.z) : near.max.z};
      bool found = false;
      for (int n = 0; n < 50000 && !found; ++n) found = lattice.Nearest(rng.InBox(near)) == v;
      witnessed += found;
    }
    EXPECT_GE(witnessed, missed - 3) << GridName(kind) << " " << witnessed << "/" << missed;
  }
}

TEST(LatticeTest, VertexKeyRoundTrips) {
  for (const VertexIndex v : {VertexIndex{0, 0, 0}, VertexIndex{-1, 2, -3},
                              VertexIndex{(1 << 20) - 1, -(1 << 20), 12345}}) {
    EXPECT_EQ(VertexFromKey(VertexKey(v)), v);
  }
  EXPECT_NE(VertexKey({1, 0, 0}), VertexKey({0, 1, 0}));
  EXPECT_NE(VertexKey({0, 0, -1}), VertexKey({0, -1, 0}));
}

TEST(LatticeTest, NamesParse) {
  for (GridKind kind : kAllGrids) {
    GridKind parsed = GridKind::kCube;
    ASSERT_TRUE(ParseGridKind(GridName(kind), parsed));
    EXPECT_EQ(parsed, kind);
  }
  GridKind k;
  EXPECT_FALSE(ParseGridKind("octahedron", k));
  Neighbourhood n;
  ASSERT_TRUE(ParseNeighbourhood("index27", n));
  EXPECT_EQ(n, Neighbourhood::kIndex27);
  EXPECT_FALSE(ParseNeighbourhood("all", n));
}

TEST(LatticeTest, CompareGridsOrdersByVolumetricQuotient) {
  const auto rows = CompareGrids(Box{{0, 0, 0}, {60, 60, 60}}, 5.0, VertexSet::kInside);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].kind, GridKind::kTruncatedOctahedron);
  EXPECT_DOUBLE_EQ(rows[0].ratio_to_truncated_octahedron, 1.0);
  for (size_t g = 1; g < 4; ++g) EXPECT_GT(rows[g].vertices, rows[0].vertices);
  EXPECT_GT(rows[1].vertices, rows[2].vertices);  // cube needs the most
  EXPECT_EQ(rows[1].vertices_mean, 0.0);          // no offsets asked for
}

TEST(LatticeTest, CompareGridsOverRandomOffsetsAveragesWhatRunsSee) {
  // 80 x 80 x 45 m, R_s = 10 m: about 100 truncated-octahedral vertices inside; the ratios over
  // random grid origins come near the volumetric quotients' (cube/TO 1.86, HP and RD 1.43)
  const Box region{{0, 0, 0}, {80, 80, 45}};
  const auto rows = CompareGrids(region, 10.0, VertexSet::kInside, 400);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NEAR(rows[0].vertices_mean, 100.0, 5.0);
  EXPECT_GT(rows[0].vertices_sd, 0.0);  // the count depends on where the grid lands
  EXPECT_DOUBLE_EQ(rows[0].ratio_mean, 1.0);
  EXPECT_NEAR(rows[1].ratio_mean, 1.86, 0.1);
  EXPECT_NEAR(rows[2].ratio_mean, 1.43, 0.1);
  EXPECT_NEAR(rows[3].ratio_mean, 1.43, 0.1);
  // the same origins every time
  EXPECT_EQ(CompareGrids(region, 10.0, VertexSet::kInside, 400)[1].vertices_mean,
            rows[1].vertices_mean);
}

}  // namespace
}  // namespace swarm3d::controllers
