// Every vehicle's target sensor: the active targets within the sensing range R_s (thesis ch. 3:
// a vehicle detects a target within R_s of it), sorted by target id, and the finding of targets:
// the first vehicle, in id order, to see a target finds it. Many targets go into a grid; a few
// are scanned directly.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/agent.h"
#include "engine/comm_graph.h"
#include "engine/snapshot.h"
#include "engine/types.h"
#include "engine/worker_pool.h"
#include "engine/world_config.h"

namespace swarm3d::engine {

class TargetSensor {
 public:
  /// range_m: R_s; kAtVertices: only vehicles at their goal sense; chunks: the pool's threads.
  TargetSensor(double range_m, DetectMode mode, uint32_t vehicle_count, unsigned chunks);

  /// Senses for every live vehicle (at its goal, when detecting at vertices) at positions, on
  /// the pool's threads (the same sightings for any count), then marks each target first seen
  /// now as found at time_s and round, by the lowest id that sees it.
  void Sense(std::span<TargetState> targets, std::span<const Vec3> positions,
             std::span<const uint8_t> alive, std::span<const uint8_t> at_goal, double time_s,
             uint64_t round, WorkerPool& pool);

  /// Vehicle i's sightings of the last Sense, by target id.
  std::span<const TargetSighting> Sightings(uint32_t i) const {
    return {sightings_.data() + offsets_[i], sightings_.data() + offsets_[i + 1]};
  }

 private:
  double range_m_;
  DetectMode mode_;
  UniformGrid grid_;
  std::vector<Vec3> positions_;              // of the targets
  std::array<std::vector<double>, 3> axes_;  // the same, per axis, for the direct scan
  std::vector<TargetSighting> sightings_;    // CSR by vehicle
  std::vector<uint32_t> offsets_;
  std::vector<std::vector<TargetSighting>> chunk_sightings_;  // per worker chunk, joined after
  std::vector<uint32_t> chunk_first_;                         // first vehicle of each chunk
};

}  // namespace swarm3d::engine
