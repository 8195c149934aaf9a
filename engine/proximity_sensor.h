// Every vehicle's proximity sensor: the other vehicles (failed ones too — they are still
// bodies) and the region walls within a short range, relative to the vehicle, every tick, with
// optional Gaussian noise from its own seeded stream. Also what the run learns from the same
// pairs: the smallest gap between two vehicle surfaces.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/comm_graph.h"
#include "engine/proximity.h"
#include "engine/rng.h"
#include "engine/types.h"
#include "engine/worker_pool.h"

namespace swarm3d::engine {

class ProximitySensor {
 public:
  /// range_m: sensing range; noise_m: σ of each component of a sighting's relative position (m)
  /// and velocity (m/s), 0 = exact; skin_m: Verlet skin of the neighbour lists.
  ProximitySensor(const Box& region, double range_m, double noise_m, double skin_m, uint64_t seed,
                  uint64_t trial);
  ProximitySensor(const ProximitySensor&) = delete;  // its views point into its own buffers
  ProximitySensor& operator=(const ProximitySensor&) = delete;

  /// Senses for every vehicle i with sensing[i] != 0 (others get nothing): every vehicle j ≠ i
  /// within range (in id order) and every wall within range (−x, +x, −y, +y, −z, +z), on the
  /// pool's threads (the same sightings for any count).
  void Sense(std::span<const Vec3> positions, std::span<const Vec3> velocities,
             std::span<const uint8_t> sensing, double radius_m, WorkerPool& pool);

  /// Vehicle i's sightings of the others, in id order (none when it does not sense). Without
  /// noise, worked out on access from the positions and velocities given to the last Sense,
  /// which must stay as they were while the view is read.
  ProximityView Vehicles(uint32_t i) const {
    if (noisy_) {
      return std::span<const ProximitySighting>(vehicles_.data() + vehicle_begin_[i],
                                                vehicle_count_[i]);
    }
    return {pairs_.Neighbours(i).data(), vehicle_count_[i], i, positions_, velocities_, radius_m_};
  }
  std::span<const WallSighting> Walls(uint32_t i) const {
    return {walls_.data() + 6 * static_cast<size_t>(i), wall_count_[i]};
  }

  /// The smallest centre distance, minus 2·radius_m, of the pairs found by the last Sense at
  /// positions (after the physics step); +∞ when no pair was within range. max_step_m bounds
  /// how far any vehicle has moved since the Sense: pairs that were farther apart then than
  /// the closest pair now plus twice that are not measured again (the same value as measuring
  /// every pair, in a fraction of the time).
  double SmallestGap(std::span<const Vec3> positions, double radius_m, double max_step_m) const;

  double range_m() const { return range_m_; }

 private:
  Box region_;
  double range_m_;
  double noise_m_;
  double skin_m_;
  Rng noise_rng_;
  CommGraph pairs_;  // every pair of vehicles within range
  // what the last Sense saw, for the views
  const Vec3* positions_ = nullptr;
  const Vec3* velocities_ = nullptr;
  double radius_m_ = 0.0;
  bool noisy_ = false;
  std::vector<uint32_t> vehicle_count_;  // sightings of each vehicle (0 when it does not sense)
  std::vector<uint32_t> vehicle_begin_;  // with noise: where they are stored in vehicles_
  std::vector<ProximitySighting> vehicles_;
  std::vector<WallSighting> walls_;  // six slots a vehicle, the first wall_count_[i] in use
  std::vector<uint8_t> wall_count_;
};

}  // namespace swarm3d::engine
