#include "render/trail_history.h"

#include <algorithm>

namespace swarm3d::render {

void TrailHistory::Record(const engine::Snapshot& snapshot, int max_points) {
  const size_t keep = static_cast<size_t>(std::max(0, max_points));
  auto append = [keep](std::deque<engine::Vec3>& trail, const engine::Vec3& p) {
    trail.push_back(p);
    while (trail.size() > keep) trail.pop_front();
  };
  vehicles_.resize(snapshot.vehicles.size());
  for (size_t i = 0; i < snapshot.vehicles.size(); ++i) {
    append(vehicles_[i], snapshot.vehicles[i].pose.position_m);
  }
  targets_.resize(snapshot.targets.size());
  for (size_t i = 0; i < snapshot.targets.size(); ++i) {
    if (snapshot.targets[i].kind != engine::TargetKind::kStatic) {
      append(targets_[i], snapshot.targets[i].position_m);
    }
  }
}

}  // namespace swarm3d::render
