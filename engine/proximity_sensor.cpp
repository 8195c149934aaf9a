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
                            std::span<const uint8_t> sensing, double radius_m) {
  const auto n = static_cast<uint32_t>(positions.size());
  pairs_.Update(positions, {}, range_m_, skin_m_);
  vehicles_.clear();
  walls_.clear();
  vehicle_offsets_.assign(n + 1, 0);
  wall_offsets_.assign(n + 1, 0);
  const bool noisy = noise_m_ > 0.0;
  auto noise = [&] {
    return Vec3{noise_rng_.Normal(0.0, noise_m_), noise_rng_.Normal(0.0, noise_m_),
                noise_rng_.Normal(0.0, noise_m_)};
  };
  for (uint32_t i = 0; i < n; ++i) {
    vehicle_offsets_[i] = static_cast<uint32_t>(vehicles_.size());
    wall_offsets_[i] = static_cast<uint32_t>(walls_.size());
    if (!sensing.empty() && !sensing[i]) continue;
    const Vec3 p = positions[i];
    // the other vehicles, in id order
    for (uint32_t j : pairs_.Neighbours(i)) {
      ProximitySighting s{positions[j] - p, velocities[j] - velocities[i], radius_m};
      if (noisy) {
        s.relative_position_m += noise();
        s.relative_velocity_m_s += noise();
      }
      vehicles_.push_back(s);
    }
    // the walls: distance from the centre to each face, normal into the region
    const double faces[6] = {p.x - region_.min.x, region_.max.x - p.x, p.y - region_.min.y,
                             region_.max.y - p.y, p.z - region_.min.z, region_.max.z - p.z};
    for (int f = 0; f < 6; ++f) {
      if (faces[f] > range_m_) continue;
      Vec3 normal;
      const double sign = f % 2 == 0 ? 1.0 : -1.0;
      (f / 2 == 0 ? normal.x : (f / 2 == 1 ? normal.y : normal.z)) = sign;
      const double d = noisy ? faces[f] + noise_rng_.Normal(0.0, noise_m_) : faces[f];
      walls_.push_back({normal, d});
    }
  }
  vehicle_offsets_[n] = static_cast<uint32_t>(vehicles_.size());
  wall_offsets_[n] = static_cast<uint32_t>(walls_.size());
}

double ProximitySensor::SmallestGap(std::span<const Vec3> positions, double radius_m) const {
  double smallest2 = std::numeric_limits<double>::infinity();
  for (uint32_t i = 0; i < pairs_.size(); ++i) {
    for (uint32_t j : pairs_.Neighbours(i)) {
      if (j > i) smallest2 = std::min(smallest2, SquaredNorm(positions[j] - positions[i]));
    }
  }
  return std::sqrt(smallest2) - 2.0 * radius_m;
}

}  // namespace swarm3d::engine
