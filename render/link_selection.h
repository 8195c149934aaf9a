// Which communication links a frame draws. A sparse graph is drawn whole. In a dense one (the
// coverage demo's R_c links almost every pair of its 121 vehicles: ~4 000 links) thousands of
// crossing lines only veil the swarm and cost a third of a frame, so each vehicle keeps its few
// shortest links: the neighbourhood structure, everywhere in the swarm. (The shortest links of
// the whole graph, drawn before, all sat in the dense middle and left the edge of the swarm
// unlinked.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/snapshot.h"

namespace swarm3d::render {

class LinkSelection {
 public:
  /// The indices into snapshot.links of the links to draw, ascending (so the blend does not
  /// depend on the selection's order): all valid links when there are at most all_up_to; else
  /// each link that is one of the per_vehicle shortest of either of its vehicles, and of those
  /// at most cap, the shortest. Lengths tie by link index. Links naming a vehicle the snapshot
  /// lacks are never drawn.
  const std::vector<size_t>& Select(const engine::Snapshot& snapshot, size_t all_up_to,
                                    size_t per_vehicle, size_t cap);

 private:
  // kept from frame to frame for their capacity
  std::vector<std::pair<double, size_t>> links_;  // (squared length, index) of the valid links
  std::vector<uint32_t> start_;                   // each vehicle's slice of ends_ (CSR)
  std::vector<uint32_t> fill_;
  std::vector<std::pair<double, size_t>> ends_;  // the links of each vehicle
  std::vector<uint8_t> keep_;                    // by link index
  std::vector<size_t> drawn_;
};

}  // namespace swarm3d::render
