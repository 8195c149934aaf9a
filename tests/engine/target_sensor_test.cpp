#include "engine/target_sensor.h"

#include <gtest/gtest.h>

#include <vector>

#include "engine/rng.h"

namespace swarm3d::engine {
namespace {

constexpr double kRangeM = 6.0;
const Box kBox{{0, 0, 0}, {60, 60, 60}};

std::vector<TargetState> RandomTargets(size_t n, uint64_t seed) {
  Rng rng(seed);
  std::vector<TargetState> targets(n);
  for (size_t k = 0; k < n; ++k) {
    targets[k].id = TargetId{static_cast<uint32_t>(k)};
    targets[k].position_m = rng.InBox(kBox);
    targets[k].active = k % 7 != 3;  // some intruders still waiting outside
  }
  return targets;
}

TEST(TargetSensor, SightingsAndFindersEqualEveryPairChecked) {
  // 6 targets are scanned directly, 300 go into a grid; 900 vehicles (past kMinParallelCheap)
  for (size_t count : {6u, 300u}) {
    for (DetectMode mode : {DetectMode::kAlongPath, DetectMode::kAtVertices}) {
      for (unsigned threads : {1u, 2u}) {
        SCOPED_TRACE(testing::Message() << count << " targets, threads " << threads);
        Rng rng(4);
        std::vector<Vec3> vehicles(900);
        for (Vec3& p : vehicles) p = rng.InBox(kBox);
        std::vector<uint8_t> alive(vehicles.size(), 1), at_goal(vehicles.size(), 1);
        for (size_t i = 0; i < vehicles.size(); i += 5) alive[i] = 0;
        for (size_t i = 1; i < vehicles.size(); i += 3) at_goal[i] = 0;
        std::vector<TargetState> targets = RandomTargets(count, 9);
        // the first ones 1 m from a live vehicle at its goal, so every kind of target is seen
        for (size_t k = 0; k < count && 2 + 15 * k < vehicles.size(); ++k)
          targets[k].position_m = vehicles[2 + 15 * k] + Vec3{1, 0, 0};
        WorkerPool pool(threads);
        TargetSensor sensor(kRangeM, mode, static_cast<uint32_t>(vehicles.size()), threads);
        sensor.Sense(targets, vehicles, alive, at_goal, 2.5, 7, pool);

        std::vector<int> finder(count, -1);
        for (uint32_t i = 0; i < vehicles.size(); ++i) {
          std::vector<uint32_t> expected;
          const bool senses = alive[i] && (mode == DetectMode::kAlongPath || at_goal[i]);
          for (uint32_t k = 0; k < count && senses; ++k) {
            if (targets[k].active &&
                SquaredNorm(targets[k].position_m - vehicles[i]) <= kRangeM * kRangeM) {
              expected.push_back(k);
              if (finder[k] < 0) finder[k] = static_cast<int>(i);
            }
          }
          const auto seen = sensor.Sightings(i);
          ASSERT_EQ(seen.size(), expected.size()) << "vehicle " << i;
          for (size_t s = 0; s < seen.size(); ++s) {
            EXPECT_EQ(seen[s].id.value, expected[s]);
            EXPECT_EQ(seen[s].position_m, targets[expected[s]].position_m);
          }
        }
        int found = 0;
        for (uint32_t k = 0; k < count; ++k) {
          EXPECT_EQ(targets[k].found, finder[k] >= 0) << "target " << k;
          if (finder[k] < 0) continue;
          ++found;
          EXPECT_EQ(targets[k].found_by.value, static_cast<uint32_t>(finder[k]));
          EXPECT_EQ(targets[k].first_detect_time_s, 2.5);
          EXPECT_EQ(targets[k].first_detect_round, 7u);
        }
        EXPECT_GT(found, 0) << "some target should be seen";
      }
    }
  }
}

TEST(TargetSensor, AFoundTargetKeepsItsFinder) {
  std::vector<TargetState> targets = RandomTargets(1, 1);
  targets[0].position_m = {10, 10, 10};
  targets[0].active = true;
  const std::vector<Vec3> vehicles = {{10, 10, 12}, {10, 10, 11}};
  const std::vector<uint8_t> alive = {0, 1}, at_goal = {1, 1};
  WorkerPool pool(1);
  TargetSensor sensor(kRangeM, DetectMode::kAlongPath, 2, 1);
  sensor.Sense(targets, vehicles, alive, at_goal, 1.0, 3, pool);
  EXPECT_EQ(targets[0].found_by.value, 1u);  // vehicle 0 has failed
  const std::vector<uint8_t> both = {1, 1};
  sensor.Sense(targets, vehicles, both, at_goal, 2.0, 4, pool);
  EXPECT_EQ(targets[0].found_by.value, 1u);
  EXPECT_EQ(targets[0].first_detect_time_s, 1.0);
  EXPECT_EQ(sensor.Sightings(0).size(), 1u);  // it is still seen
}

}  // namespace
}  // namespace swarm3d::engine
