#include "engine/proximity_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "engine/rng.h"

namespace swarm3d::engine {
namespace {

constexpr double kRangeM = 4.0;
constexpr double kRadiusM = 0.3;
const Box kRegion{{0, 0, 0}, {30, 30, 30}};

std::vector<Vec3> RandomPoints(size_t n, uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> points(n);
  for (Vec3& p : points) p = rng.InBox(kRegion);
  return points;
}

// the smallest gap at `now` over the pairs within range at `then`, pair by pair
double BruteSmallestGap(const std::vector<Vec3>& then, const std::vector<Vec3>& now) {
  double smallest2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < then.size(); ++i) {
    for (size_t j = i + 1; j < then.size(); ++j) {
      if (SquaredNorm(then[j] - then[i]) <= kRangeM * kRangeM) {
        smallest2 = std::min(smallest2, SquaredNorm(now[j] - now[i]));
      }
    }
  }
  return std::sqrt(smallest2) - 2.0 * kRadiusM;
}

TEST(ProximitySensor, EachVehicleSeesTheOthersWithinRangeInIdOrder) {
  // 900 vehicles (past kMinParallelCheap), the failed ones sense nothing but are still seen
  const std::vector<Vec3> positions = RandomPoints(900, 3);
  std::vector<Vec3> velocities(positions.size());
  Rng rng(8);
  for (Vec3& v : velocities) v = rng.UnitSphere() * 2.0;
  std::vector<uint8_t> sensing(positions.size(), 1);
  sensing[4] = sensing[400] = 0;
  for (unsigned threads : {1u, 2u, 3u}) {
    SCOPED_TRACE(threads);
    WorkerPool pool(threads);
    ProximitySensor sensor(kRegion, kRangeM, 0.0, 1.0, 1, 0);
    sensor.Sense(positions, velocities, sensing, kRadiusM, pool);
    for (uint32_t i = 0; i < positions.size(); ++i) {
      std::vector<uint32_t> expected;
      if (sensing[i] != 0) {
        for (uint32_t j = 0; j < positions.size(); ++j) {
          if (j != i && SquaredNorm(positions[j] - positions[i]) <= kRangeM * kRangeM)
            expected.push_back(j);
        }
      }
      const auto seen = sensor.Vehicles(i);
      ASSERT_EQ(seen.size(), expected.size()) << "vehicle " << i;
      for (size_t k = 0; k < seen.size(); ++k) {
        const uint32_t j = expected[k];
        EXPECT_EQ(seen[k].relative_position_m, positions[j] - positions[i]);
        EXPECT_EQ(seen[k].relative_velocity_m_s, velocities[j] - velocities[i]);
        EXPECT_EQ(seen[k].radius_m, kRadiusM);
      }
    }
  }
}

TEST(ProximitySensor, SmallestGapEqualsEveryPairMeasuredAfterTheStep) {
  // steps of up to max_step in any direction, from tiny (most pairs are not measured again) to
  // larger than the closest pair's distance (every pair may have become the closest)
  for (double max_step_m : {0.0, 0.01, 0.3, 2.0}) {
    SCOPED_TRACE(max_step_m);
    const std::vector<Vec3> then = RandomPoints(1500, 11);
    std::vector<Vec3> now = then;
    Rng rng(5);
    for (Vec3& p : now) p += rng.UnitSphere() * rng.Uniform(0.0, max_step_m);
    WorkerPool pool(1);
    ProximitySensor sensor(kRegion, kRangeM, 0.0, 1.0, 1, 0);
    sensor.Sense(then, std::vector<Vec3>(then.size()), {}, kRadiusM, pool);
    double step_m = 0.0;
    for (size_t i = 0; i < then.size(); ++i) step_m = std::max(step_m, Distance(now[i], then[i]));
    EXPECT_EQ(sensor.SmallestGap(now, kRadiusM, step_m), BruteSmallestGap(then, now));
  }
}

TEST(ProximitySensor, APairThatClosesByTwiceTheLongestStepIsStillMeasured) {
  // still vehicles, and two more apart from them, 1.5 steps farther apart than the closest pair;
  // each of the two steps toward the other: they end half a step closer than that pair, which
  // only a bound of twice the step finds (one step would skip them)
  for (double step_m : {0.01, 0.1, 0.25}) {  // below the closest distance: no pair crosses
    SCOPED_TRACE(step_m);
    std::vector<Vec3> then = RandomPoints(200, 17);
    for (Vec3& p : then) p = p * (2.0 / 3.0);  // in [0, 20]³: the two at x ≈ 26 see only each other
    const double closest_m = BruteSmallestGap(then, then) + 2.0 * kRadiusM;
    const double apart_m = closest_m + 1.5 * step_m;
    ASSERT_LT(apart_m, kRangeM);
    then.push_back({26.0, 26.0, 26.0});
    then.push_back({26.0 + apart_m, 26.0, 26.0});
    std::vector<Vec3> now = then;
    now[then.size() - 2].x += step_m;
    now[then.size() - 1].x -= step_m;
    WorkerPool pool(1);
    ProximitySensor sensor(kRegion, kRangeM, 0.0, 1.0, 1, 0);
    sensor.Sense(then, std::vector<Vec3>(then.size()), {}, kRadiusM, pool);
    const double gap_m = sensor.SmallestGap(now, kRadiusM, step_m);
    EXPECT_EQ(gap_m, BruteSmallestGap(then, now));
    EXPECT_NEAR(gap_m + 2.0 * kRadiusM, closest_m - 0.5 * step_m, 1e-9);
  }
}

TEST(ProximitySensor, SmallestGapWithoutPairsIsInfinite) {
  const std::vector<Vec3> positions = {{1, 1, 1}, {20, 20, 20}};
  WorkerPool pool(1);
  ProximitySensor sensor(kRegion, kRangeM, 0.0, 1.0, 1, 0);
  sensor.Sense(positions, std::vector<Vec3>(2), {}, kRadiusM, pool);
  EXPECT_EQ(sensor.SmallestGap(positions, kRadiusM, 0.0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace swarm3d::engine
