// The trails drawn behind vehicles and moving targets: their last positions, one per frame.
#pragma once

#include <deque>
#include <vector>

#include "engine/snapshot.h"

namespace swarm3d::render {

/// Past positions of vehicles and moving targets, one point per captured frame.
class TrailHistory {
 public:
  /// Appends the snapshot's positions, keeping at most max_points per trail.
  void Record(const engine::Snapshot& snapshot, int max_points);
  const std::vector<std::deque<engine::Vec3>>& Vehicles() const { return vehicles_; }
  const std::vector<std::deque<engine::Vec3>>& Targets() const { return targets_; }

 private:
  std::vector<std::deque<engine::Vec3>> vehicles_;
  std::vector<std::deque<engine::Vec3>> targets_;  // empty deques for static targets
};

}  // namespace swarm3d::render
