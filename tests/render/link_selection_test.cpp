// Which links a frame draws: a sparse graph whole; a dense one, each vehicle's few shortest
// (against a reference that sorts every vehicle's links), capped to the shortest of those.
#include "render/link_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "engine/rng.h"

namespace swarm3d::render {
namespace {

engine::Snapshot CompleteGraph(int n, uint64_t seed) {
  engine::Snapshot s;
  engine::Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    engine::VehicleState v;
    v.pose.position_m = {rng.Uniform(0, 50), rng.Uniform(0, 50), rng.Uniform(0, 20)};
    s.vehicles.push_back(v);
  }
  for (uint32_t i = 0; i < static_cast<uint32_t>(n); ++i) {
    for (uint32_t j = i + 1; j < static_cast<uint32_t>(n); ++j) s.links.emplace_back(i, j);
  }
  return s;
}

double Length2(const engine::Snapshot& s, size_t k) {
  const auto [i, j] = s.links[k];
  return engine::SquaredNorm(s.vehicles[i].pose.position_m - s.vehicles[j].pose.position_m);
}

// every vehicle's links sorted by (squared length, index), the first per_vehicle of each kept
std::vector<size_t> Reference(const engine::Snapshot& s, size_t per_vehicle, size_t cap) {
  std::set<size_t> kept;
  for (uint32_t v = 0; v < s.vehicles.size(); ++v) {
    std::vector<std::pair<double, size_t>> own;
    for (size_t k = 0; k < s.links.size(); ++k) {
      if (s.links[k].first == v || s.links[k].second == v) own.emplace_back(Length2(s, k), k);
    }
    std::sort(own.begin(), own.end());
    for (size_t r = 0; r < own.size() && r < per_vehicle; ++r) kept.insert(own[r].second);
  }
  std::vector<std::pair<double, size_t>> by_length;
  for (size_t k : kept) by_length.emplace_back(Length2(s, k), k);
  std::sort(by_length.begin(), by_length.end());
  if (by_length.size() > cap) by_length.resize(cap);
  std::vector<size_t> out;
  for (const auto& e : by_length) out.push_back(e.second);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(LinkSelectionTest, ASparseGraphIsDrawnWholeAndBadLinksNever) {
  engine::Snapshot s = CompleteGraph(5, 3);     // 10 links
  s.links.insert(s.links.begin() + 4, {2, 9});  // names a vehicle the snapshot lacks
  LinkSelection selection;
  const std::vector<size_t>& drawn = selection.Select(s, 10, 1, 10);
  ASSERT_EQ(drawn.size(), 10u);
  for (size_t r = 0; r < drawn.size(); ++r) EXPECT_EQ(drawn[r], r < 4 ? r : r + 1);
}

TEST(LinkSelectionTest, ADenseGraphKeepsEachVehiclesShortestLinks) {
  LinkSelection selection;
  for (uint64_t seed : {1u, 2u, 3u}) {
    const engine::Snapshot s = CompleteGraph(40, seed);  // 780 links
    for (size_t per_vehicle : {1u, 3u, 6u}) {
      EXPECT_EQ(selection.Select(s, 100, per_vehicle, 10000), Reference(s, per_vehicle, 10000))
          << seed << " " << per_vehicle;
    }
    // the cap keeps the shortest of those
    EXPECT_EQ(selection.Select(s, 100, 6, 25), Reference(s, 6, 25)) << seed;
    // every vehicle keeps a link, however far out it is
    std::vector<int> ends(s.vehicles.size(), 0);
    for (size_t k : selection.Select(s, 100, 1, 10000)) {
      ++ends[s.links[k].first];
      ++ends[s.links[k].second];
    }
    for (int count : ends) EXPECT_GE(count, 1);
  }
}

TEST(LinkSelectionTest, EqualLengthsTieByIndex) {
  // a square: its four sides equally long, its diagonals longer; one link a vehicle keeps the
  // side of lower index at each corner
  engine::Snapshot s;
  for (const engine::Vec3& p : {engine::Vec3{0, 0, 0}, engine::Vec3{1, 0, 0}, engine::Vec3{1, 1, 0},
                                engine::Vec3{0, 1, 0}}) {
    engine::VehicleState v;
    v.pose.position_m = p;
    s.vehicles.push_back(v);
  }
  s.links = {{0, 2}, {1, 3}, {0, 1}, {1, 2}, {2, 3}, {0, 3}};
  LinkSelection selection;
  // corners 0: sides 2 (0–1), 5 (0–3) → 2; 1: 2, 3 → 2; 2: 3, 4 → 3; 3: 4, 5 → 4
  EXPECT_EQ(selection.Select(s, 2, 1, 10), (std::vector<size_t>{2, 3, 4}));
}

}  // namespace
}  // namespace swarm3d::render
