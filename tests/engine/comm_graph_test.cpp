#include "engine/comm_graph.h"

#include <gtest/gtest.h>

#include <vector>

#include "engine/rng.h"

namespace swarm3d::engine {
namespace {

std::vector<Vec3> RandomPoints(size_t n, const Box& box, uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> points(n);
  for (Vec3& p : points) p = rng.InBox(box);
  return points;
}

void ExpectSameGraph(const CommGraph& a, const CommGraph& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.edge_count(), b.edge_count());
  for (uint32_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.ClosestSquared(i), b.ClosestSquared(i)) << "closest neighbour of " << i;
    const auto na = a.Neighbours(i);
    const auto nb = b.Neighbours(i);
    ASSERT_EQ(std::vector<uint32_t>(na.begin(), na.end()),
              std::vector<uint32_t>(nb.begin(), nb.end()))
        << "neighbours of " << i;
  }
}

TEST(CommGraph, EqualsBruteForceOnRandomPointSets) {
  const Box box{{-20, 5, 0}, {30, 40, 12}};
  for (size_t n : {0u, 1u, 2u, 17u, 200u, 1500u}) {
    for (double range : {0.5, 3.0, 9.0, 100.0}) {
      const auto points = RandomPoints(n, box, n * 31 + static_cast<uint64_t>(range * 10));
      CommGraph grid, brute;
      grid.Build(points, {}, range);
      brute.BuildBruteForce(points, {}, range);
      SCOPED_TRACE("n " + std::to_string(n) + " range " + std::to_string(range));
      ExpectSameGraph(grid, brute);
    }
  }
}

TEST(CommGraph, ExcludedPointsHaveNoEdges) {
  const auto points = RandomPoints(400, {{0, 0, 0}, {10, 10, 10}}, 7);
  std::vector<uint8_t> include(points.size());
  Rng rng(3);
  for (auto& f : include) f = rng.Bernoulli(0.7) ? 1 : 0;
  CommGraph grid, brute;
  grid.Build(points, include, 2.0);
  brute.BuildBruteForce(points, include, 2.0);
  ExpectSameGraph(grid, brute);
  for (uint32_t i = 0; i < grid.size(); ++i) {
    if (!include[i]) {
      EXPECT_TRUE(grid.Neighbours(i).empty());
    }
    for (uint32_t j : grid.Neighbours(i)) EXPECT_TRUE(include[j]);
  }
}

TEST(CommGraph, ClusteredAndDegeneratePointSets) {
  // all points on one spot, on a line, and two far clusters (grid cell growth is exercised)
  std::vector<Vec3> same(50, Vec3{1, 2, 3});
  std::vector<Vec3> line, clusters;
  for (int i = 0; i < 300; ++i) line.push_back({0.37 * i, 0, 0});
  Rng rng(11);
  for (int i = 0; i < 300; ++i) {
    const Vec3 c = i % 2 ? Vec3{0, 0, 0} : Vec3{1e5, -1e5, 3e4};
    clusters.push_back(c + rng.UnitSphere() * rng.Uniform(0, 4));
  }
  for (const auto* points : {&same, &line, &clusters}) {
    CommGraph grid, brute;
    grid.Build(*points, {}, 1.0);
    brute.BuildBruteForce(*points, {}, 1.0);
    ExpectSameGraph(grid, brute);
  }
  CommGraph g;
  g.Build(same, {}, 0.1);
  EXPECT_EQ(g.edge_count(), 50u * 49u / 2u);
}

TEST(CommGraph, LinksListEachEdgeOnceInOrder) {
  const std::vector<Vec3> points{{0, 0, 0}, {1, 0, 0}, {5, 0, 0}, {0.5, 0.5, 0}};
  CommGraph g;
  g.Build(points, {}, 1.0);
  std::vector<std::pair<uint32_t, uint32_t>> links;
  g.Links(links);
  const std::vector<std::pair<uint32_t, uint32_t>> expected{{0, 1}, {0, 3}, {1, 3}};
  EXPECT_EQ(links, expected);
}

TEST(CommGraph, RebuildReusesBuffers) {
  // a second build over a same-sized set must give the brute-force answer too (no stale state)
  CommGraph grid, brute;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const auto points = RandomPoints(500, {{0, 0, 0}, {20, 20, 20}}, seed);
    grid.Build(points, {}, 2.5);
    brute.BuildBruteForce(points, {}, 2.5);
    ExpectSameGraph(grid, brute);
  }
}

TEST(CommGraph, UpdateEqualsBruteForceAsPointsMoveAndDrop) {
  // small moves reuse the candidate lists, big jumps and a returning point force a rebuild;
  // every step must equal the brute-force graph
  // (600 points, past kMinParallelCheap: with a pool of 1, 2 and 3 threads)
  for (unsigned threads : {1u, 2u, 3u}) {
    SCOPED_TRACE(threads);
    WorkerPool pool(threads);
    auto points = RandomPoints(600, {{0, 0, 0}, {25, 25, 25}}, 21);
    std::vector<uint8_t> include(points.size(), 1);
    Rng rng(4);
    CommGraph updated, brute;
    std::vector<std::pair<uint32_t, uint32_t>> links, expected_links;
    for (int step = 0; step < 60; ++step) {
      const double move_m = step % 15 == 14 ? 3.0 : 0.1;
      for (Vec3& p : points) p += rng.UnitSphere() * rng.Uniform(0.0, move_m);
      if (step == 20) include[5] = include[77] = 0;
      if (step == 40) include[5] = 1;
      // every other step also asks for the links of the same pass
      updated.Update(points, include, 2.5, 1.0, step % 2 == 0 ? &links : nullptr,
                     threads == 1 ? nullptr : &pool, true);
      brute.BuildBruteForce(points, include, 2.5);
      SCOPED_TRACE(step);
      ExpectSameGraph(updated, brute);
      if (step % 2 == 0) {
        brute.Links(expected_links);
        EXPECT_EQ(links, expected_links);
      }
    }
  }
}

TEST(UniformGrid, ForEachWithinMatchesBruteForceForAnyRadius) {
  const auto points = RandomPoints(800, {{0, 0, 0}, {30, 10, 10}}, 5);
  UniformGrid grid;
  grid.Build(points, {}, 2.0);
  EXPECT_EQ(grid.size(), points.size());
  Rng rng(9);
  for (int q = 0; q < 50; ++q) {
    const Vec3 p = rng.InBox({{-5, -5, -5}, {35, 15, 15}});
    const double radius = rng.Uniform(0.0, 8.0);
    std::vector<uint32_t> got, want;
    grid.ForEachWithin(p, radius, [&](uint32_t k, double d2) {
      EXPECT_DOUBLE_EQ(d2, SquaredNorm(points[k] - p));
      got.push_back(k);
    });
    for (uint32_t k = 0; k < points.size(); ++k) {
      if (SquaredNorm(points[k] - p) <= radius * radius) want.push_back(k);
    }
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want);
    std::vector<uint32_t> appended(3, 99);  // a buffer with 3 entries already used
    const size_t used = grid.AppendWithin(p, radius, appended, 3);
    ASSERT_GE(appended.size(), used);
    EXPECT_EQ(appended[0], 99u);
    appended.resize(used);
    appended.erase(appended.begin(), appended.begin() + 3);
    std::sort(appended.begin(), appended.end());
    EXPECT_EQ(appended, want);
  }
}

}  // namespace
}  // namespace swarm3d::engine
