#include "engine/proximity_sensor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm3d::engine {

ProximitySensor::ProximitySensor(const Box& region, double range_m, double noise_m, double skin_m,
                                 uint64_t seed, uint64_t trial)
    : region_(region),
      range_m_(range_m),
      noise_m_(noise_m),
      skin_m_(skin_m),
      noise_rng_(seed, trial, StreamKind::kProximity, 0) {}

void ProximitySensor::Sense(std::span<const Vec3> positions, std::span<const Vec3> velocities,
                            std::span<const uint8_t> sensing, double radius_m, WorkerPool& pool) {
  const auto n = static_cast<uint32_t>(positions.size());
  pairs_.Update(positions, {}, range_m_, skin_m_, nullptr, &pool, true);
  auto senses = [&](size_t i) { return sensing.empty() || sensing[i] != 0; };
  // the walls: distance from the centre to each face (−x, +x, −y, +y, −z, +z)
  auto faces = [&](const Vec3& p, double(&d)[6]) {
    d[0] = p.x - region_.min.x, d[1] = region_.max.x - p.x, d[2] = p.y - region_.min.y;
    d[3] = region_.max.y - p.y, d[4] = p.z - region_.min.z, d[5] = region_.max.z - p.z;
  };

  // what the views of the vehicles read (proximity.h), unless noise makes them stored
  positions_ = positions.data();
  velocities_ = velocities.data();
  radius_m_ = radius_m;
  noisy_ = noise_m_ > 0.0;

  // how many of the others each vehicle sees; with noise, where its stored sightings go (CSR)
  vehicle_count_.resize(n);
  wall_count_.resize(n);
  walls_.resize(6 * static_cast<size_t>(n));
  auto count = [&](size_t i) {
    vehicle_count_[i] =
        senses(i) ? static_cast<uint32_t>(pairs_.Neighbours(static_cast<uint32_t>(i)).size()) : 0;
  };
  if (noisy_) {
    vehicle_begin_.resize(n);
    uint32_t stored = 0;
    for (uint32_t i = 0; i < n; ++i) {
      count(i);
      vehicle_begin_[i] = stored;
      stored += vehicle_count_[i];
    }
    vehicles_.resize(stored);
  }

  // each vehicle writes its own walls into its six slots, in face order, normal into the
  // region; with noise it first stores its sightings of the others, and all of it runs in id
  // order on one thread (one seeded stream)
  auto fill = [&](size_t i) {
    if (!noisy_) count(i);
    wall_count_[i] = 0;
    if (!senses(i)) return;
    const Vec3 p = positions[i];
    auto noise = [&] {
      return Vec3{noise_rng_.Normal(0.0, noise_m_), noise_rng_.Normal(0.0, noise_m_),
                  noise_rng_.Normal(0.0, noise_m_)};
    };
    if (noisy_) {
      ProximitySighting* out = vehicles_.data() + vehicle_begin_[i];
      for (uint32_t j : pairs_.Neighbours(static_cast<uint32_t>(i))) {
        ProximitySighting s{positions[j] - p, velocities[j] - velocities[i], radius_m};
        s.relative_position_m += noise();
        s.relative_velocity_m_s += noise();
        *out++ = s;
      }
    }
    double d[6];
    faces(p, d);
    WallSighting* wall = walls_.data() + 6 * i;
    for (int f = 0; f < 6; ++f) {
      if (d[f] > range_m_) continue;
      Vec3 normal;
      const double sign = f % 2 == 0 ? 1.0 : -1.0;
      (f / 2 == 0 ? normal.x : (f / 2 == 1 ? normal.y : normal.z)) = sign;
      wall[wall_count_[i]++] = {normal, noisy_ ? d[f] + noise_rng_.Normal(0.0, noise_m_) : d[f]};
    }
  };
  if (noisy_) {
    for (uint32_t i = 0; i < n; ++i) fill(i);
  } else {
    pool.For(n, fill, kMinParallelCheap);
  }
}

double ProximitySensor::SmallestGap(std::span<const Vec3> positions, double radius_m,
                                    double max_step_m) const {
  const uint32_t n = pairs_.size();
  // a pair i–j at distance d at the Sense is now at least d − 2·max_step apart (a hair less, so
  // rounding never skips a pair that could be the closest)
  const double reach_m = 2.0 * max_step_m * (1.0 + 1e-9) + 1e-9;
  auto may_beat = [&](uint32_t i, double best2) {
    const double lower = std::sqrt(pairs_.ClosestSquared(i)) * (1.0 - 1e-12) - reach_m;
    return !(lower > 0.0) || lower * lower <= best2;  // (a NaN bound measures every pair)
  };
  auto closest2 = [&](uint32_t i, bool later_only, double best2) {
    for (uint32_t j : pairs_.Neighbours(i)) {
      if (!later_only || j > i) best2 = std::min(best2, SquaredNorm(positions[j] - positions[i]));
    }
    return best2;
  };
  // first the pairs of the vehicle that had the closest one, for a small bound; then every pair
  // (once, from its lower index) that may still come below it
  double best2 = std::numeric_limits<double>::infinity();
  uint32_t seed = n;
  for (uint32_t i = 0; i < n; ++i) {
    if (seed == n || pairs_.ClosestSquared(i) < pairs_.ClosestSquared(seed)) seed = i;
  }
  if (seed < n) best2 = closest2(seed, false, best2);
  for (uint32_t i = 0; i < n; ++i) {
    if (may_beat(i, best2)) best2 = closest2(i, true, best2);
  }
  return std::sqrt(best2) - 2.0 * radius_m;
}

}  // namespace swarm3d::engine
