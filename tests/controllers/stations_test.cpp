#include "controllers/stations.h"

#include <gtest/gtest.h>

#include <set>
#include <tuple>
#include <vector>

namespace swarm3d::controllers {
namespace {

using engine::Vec3;

const engine::Box kRoom{{-100, -100, -100}, {100, 100, 100}};

TEST(StationPointTest, StationsAreSpacedAndStartAtThePoint) {
  const Vec3 base{1, 2, 3};
  for (bool hover : {true, false}) {
    EXPECT_EQ(StationPoint(base, 0, 1.5, hover, kRoom), base);
    std::vector<Vec3> points;
    for (int32_t k = 0; k < 60; ++k) points.push_back(StationPoint(base, k, 1.5, hover, kRoom));
    for (size_t i = 0; i < points.size(); ++i) {
      for (size_t j = i + 1; j < points.size(); ++j) {
        EXPECT_GE(Distance(points[i], points[j]), 1.5 - 1e-9) << i << " " << j;
      }
    }
    // the first shell of a hovering vehicle's stations lies one spacing from the point
    if (hover) {
      EXPECT_NEAR(Distance(points[1], base), 1.5, 1e-12);
    }
  }
}

TEST(StationPointTest, SkipsStationsBeyondTheWalls) {
  // a point in a corner of the reachable box: every station stays inside it
  const engine::Box allowed{{0, 0, 0}, {10, 10, 10}};
  std::set<std::tuple<double, double, double>> seen;
  for (int32_t k = 0; k < 20; ++k) {
    const Vec3 p = StationPoint({0, 0, 0}, k, 1.0, true, allowed);
    EXPECT_TRUE(allowed.Contains(p)) << k;
    seen.insert({p.x, p.y, p.z});
  }
  EXPECT_EQ(seen.size(), 20u);  // and they stay distinct
}

TEST(AssignStationTest, AloneTakesThePointItself) {
  EXPECT_EQ(AssignStation(7, 5, {}), 0);
  EXPECT_EQ(AssignStation(7, kNoStation, {}), 0);
}

TEST(AssignStationTest, KeepsItsStationAndNewcomersTakeFreeOnes) {
  // 3 holds 0, 5 holds 1; newcomer 4 takes 2 (the lowest free), the holders keep theirs
  const std::vector<StationClaim> heard_by_4 = {{3, 0}, {5, 1}};
  EXPECT_EQ(AssignStation(4, kNoStation, heard_by_4), 2);
  EXPECT_EQ(AssignStation(3, 0, std::vector<StationClaim>{{5, 1}, {4, kNoStation}}), 0);
  EXPECT_EQ(AssignStation(5, 1, std::vector<StationClaim>{{3, 0}, {4, kNoStation}}), 1);
}

TEST(AssignStationTest, EveryHolderComputesTheSameDistinctAssignment) {
  // six vehicles, two claiming the same station, two with none: all who hear all agree
  const std::vector<StationClaim> all = {{0, 2}, {1, 2}, {2, kNoStation}, {3, 0},
                                         {4, kNoStation}, {5, 7}};
  std::set<int32_t> stations;
  for (const StationClaim& self : all) {
    std::vector<StationClaim> others;
    for (const StationClaim& c : all) {
      if (c.id != self.id) others.push_back(c);
    }
    stations.insert(AssignStation(self.id, self.index, others));
  }
  EXPECT_EQ(stations.size(), all.size());
  // the lower id keeps the contested station
  EXPECT_EQ(AssignStation(0, 2, std::vector<StationClaim>{{1, 2}}), 2);
  EXPECT_NE(AssignStation(1, 2, std::vector<StationClaim>{{0, 2}}), 2);
}

}  // namespace
}  // namespace swarm3d::controllers
