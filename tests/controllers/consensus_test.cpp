#include "controllers/consensus.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "engine/rng.h"

namespace swarm3d::controllers {
namespace {

using engine::Vec3;

constexpr double kPi = 3.14159265358979323846;

// an undirected graph as neighbour lists
using Graph = std::vector<std::vector<size_t>>;

Graph FromEdges(size_t n, const std::vector<std::pair<size_t, size_t>>& edges) {
  Graph g(n);
  for (const auto& [a, b] : edges) {
    g[a].push_back(b);
    g[b].push_back(a);
  }
  return g;
}

Graph Path(size_t n) {
  std::vector<std::pair<size_t, size_t>> e;
  for (size_t i = 0; i + 1 < n; ++i) e.push_back({i, i + 1});
  return FromEdges(n, e);
}

Graph Ring(size_t n) {
  std::vector<std::pair<size_t, size_t>> e;
  for (size_t i = 0; i < n; ++i) e.push_back({i, (i + 1) % n});
  return FromEdges(n, e);
}

Graph Star(size_t n) {
  std::vector<std::pair<size_t, size_t>> e;
  for (size_t i = 1; i < n; ++i) e.push_back({0, i});
  return FromEdges(n, e);
}

// a random spanning tree plus random extra edges: connected, irregular
Graph RandomConnected(size_t n, engine::Rng& rng) {
  std::vector<std::pair<size_t, size_t>> e;
  for (size_t i = 1; i < n; ++i) e.push_back({static_cast<size_t>(rng.UniformInt(i)), i});
  for (size_t k = 0; k < n; ++k) {
    const size_t a = rng.UniformInt(n);
    const size_t b = rng.UniformInt(n);
    if (a != b) e.push_back({std::min(a, b), std::max(a, b)});
  }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return FromEdges(n, e);
}

// one synchronous round of eq. cons1 on every vertex
std::vector<Vec3> Round(const Graph& g, const std::vector<Vec3>& x) {
  std::vector<Vec3> next(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    std::vector<Vec3> nb;
    for (size_t j : g[i]) nb.push_back(x[j]);
    next[i] = ConsensusAverage(x[i], nb);
  }
  return next;
}

double MaxPairDistance(const std::vector<Vec3>& x) {
  double d = 0.0;
  for (const Vec3& a : x) {
    for (const Vec3& b : x) d = std::max(d, Distance(a, b));
  }
  return d;
}

std::vector<Vec3> RandomPoints(size_t n, engine::Rng& rng) {
  std::vector<Vec3> x;
  for (size_t i = 0; i < n; ++i) x.push_back(rng.InBox({{0, 0, 0}, {100, 50, 20}}));
  return x;
}

TEST(ConsensusTest, AveragesOwnAndNeighbours) {
  const std::vector<double> nb = {2.0, 6.0};
  EXPECT_DOUBLE_EQ(ConsensusAverage(1.0, nb), 3.0);
  EXPECT_DOUBLE_EQ(ConsensusAverage(4.0, std::span<const double>{}), 4.0);
  const std::vector<Vec3> nv = {{3, 0, -3}, {0, 6, 9}};
  const Vec3 v = ConsensusAverage(Vec3{0, 0, 3}, nv);
  EXPECT_DOUBLE_EQ(v.x, 1.0);
  EXPECT_DOUBLE_EQ(v.y, 2.0);
  EXPECT_DOUBLE_EQ(v.z, 3.0);
}

TEST(ConsensusTest, ConvergesOnConnectedGraphs) {
  engine::Rng rng(11, 0, engine::StreamKind::kScenario, 0);
  const std::vector<Graph> graphs = {Path(7), Ring(8), Star(6), RandomConnected(20, rng),
                                     RandomConnected(30, rng)};
  for (const Graph& g : graphs) {
    std::vector<Vec3> x = RandomPoints(g.size(), rng);
    const std::vector<Vec3> x0 = x;
    for (int k = 0; k < 2000 && MaxPairDistance(x) > 1e-9; ++k) x = Round(g, x);
    EXPECT_LT(MaxPairDistance(x), 1e-9) << "graph of " << g.size();
    // the agreed value lies in the convex hull of the start values (checked per axis)
    for (int axis = 0; axis < 3; ++axis) {
      double lo = x0[0][axis], hi = x0[0][axis];
      for (const Vec3& p : x0) {
        lo = std::min(lo, p[axis]);
        hi = std::max(hi, p[axis]);
      }
      EXPECT_GE(x[0][axis], lo);
      EXPECT_LE(x[0][axis], hi);
    }
  }
}

TEST(ConsensusTest, RegularGraphAgreesOnTheMean) {
  engine::Rng rng(12, 0, engine::StreamKind::kScenario, 0);
  const Graph g = Ring(9);  // every vertex has the same degree: the average is preserved
  std::vector<Vec3> x = RandomPoints(g.size(), rng);
  Vec3 mean;
  for (const Vec3& p : x) mean += p / static_cast<double>(x.size());
  for (int k = 0; k < 2000; ++k) x = Round(g, x);
  for (const Vec3& p : x) EXPECT_LT(Distance(p, mean), 1e-9);
}

TEST(ConsensusTest, DisconnectedComponentsAgreeOnlyWithin) {
  // two triangles, no edge between them
  const Graph g = FromEdges(6, {{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {3, 5}});
  std::vector<Vec3> x = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {10, 0, 0}, {11, 0, 0}, {12, 0, 0}};
  for (int k = 0; k < 200; ++k) x = Round(g, x);
  EXPECT_NEAR(x[0].x, 1.0, 1e-9);
  EXPECT_NEAR(x[5].x, 11.0, 1e-9);
}

TEST(ConsensusTest, CircularMeanWrapsThroughPi) {
  const double a = 170.0 * kPi / 180.0;
  const std::vector<double> nb = {-a};
  EXPECT_NEAR(std::abs(CircularMean(a, nb)), kPi, 1e-12);  // not 0, as a plain mean would be
  const std::vector<double> near_zero = {0.2, -0.1};
  EXPECT_NEAR(CircularMean(0.2, near_zero), std::atan2(std::sin(0.2) * 2 + std::sin(-0.1),
                                                       std::cos(0.2) * 2 + std::cos(-0.1)),
              1e-12);
  EXPECT_NEAR(CircularMean(7.0, std::span<const double>{}), 7.0 - 2.0 * kPi, 1e-12);
}

TEST(ConsensusTest, CircularMeanKeepsOwnWhenDirectionsCancel) {
  const std::vector<double> opposite = {kPi};
  EXPECT_DOUBLE_EQ(CircularMean(0.0, opposite), 0.0);
}

TEST(ConsensusTest, AnglesConvergeAcrossTheWrap) {
  // headings straddling ±π on a path: agreement near π, every value in (−π, π]
  const Graph g = Path(5);
  std::vector<double> x = {3.0, -3.0, 2.9, -2.95, 3.1};
  for (int k = 0; k < 500; ++k) {
    std::vector<double> next(x.size());
    for (size_t i = 0; i < x.size(); ++i) {
      std::vector<double> nb;
      for (size_t j : g[i]) nb.push_back(x[j]);
      next[i] = CircularMean(x[i], nb);
    }
    x = next;
  }
  for (double a : x) {
    EXPECT_GT(a, -kPi);
    EXPECT_LE(a, kPi);
    EXPECT_NEAR(std::cos(a), -1.0, 0.02);
    EXPECT_NEAR(engine::WrapAngle(a - x[0]), 0.0, 1e-9);
  }
}

struct ValueMessage : MessagePayload {
  explicit ValueMessage(double v) : value(v) {}
  double value;
};
struct OtherMessage : MessagePayload {};

TEST(ConsensusTest, FromInboxReadsOnlyItsPayloadType) {
  std::vector<Message> inbox = {
      {VehicleId{1}, std::make_shared<ValueMessage>(1.5)},
      {VehicleId{2}, std::make_shared<OtherMessage>()},
      {VehicleId{3}, nullptr},
      {VehicleId{4}, std::make_shared<ValueMessage>(-2.0)},
  };
  const std::vector<double> values =
      FromInbox<ValueMessage>(inbox, [](const ValueMessage& m) { return m.value; });
  ASSERT_EQ(values.size(), 2u);
  EXPECT_DOUBLE_EQ(values[0], 1.5);
  EXPECT_DOUBLE_EQ(values[1], -2.0);
}

}  // namespace
}  // namespace swarm3d::controllers
