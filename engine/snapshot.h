// A const view of the world after a tick: what the runner records and the renderer draws.
#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "engine/types.h"

namespace swarm3d::engine {

enum class TargetKind { kStatic, kMoving, kIntruder };

/// State of one target. A target is found once it has been within R_s of a live vehicle.
struct TargetState {
  TargetId id;
  TargetKind kind = TargetKind::kStatic;
  Vec3 position_m;
  bool inside = true;               ///< intruders start outside the region
  bool active = true;               ///< false: an intruder waiting outside (not moving, unseen)
  double entry_time_s = -1;         ///< intruders: when it first came inside, −1 until then
  bool found = false;
  double first_detect_time_s = -1;  ///< −1 while not found
  uint64_t first_detect_round = 0;
  VehicleId found_by;
};

/// The world as the runner, the evaluators and the renderer see it after a tick.
struct Snapshot {
  double time_s = 0.0;
  uint64_t tick = 0;
  uint64_t round = 0;
  Box region;
  double sensing_range_m = 0.0;
  double comm_range_m = 0.0;
  std::vector<VehicleState> vehicles;  ///< in id order
  std::vector<TargetState> targets;    ///< in id order
  /// communication links (i < j) of the last round's graph
  std::vector<std::pair<uint32_t, uint32_t>> links;
  uint64_t collisions = 0;     ///< vehicle–vehicle contact onsets so far
  uint64_t wall_contacts = 0;  ///< vehicle–wall contact onsets so far
  /// smallest distance between two vehicle surfaces so far (over pairs within proximity range;
  /// +∞ while no pair has been that close), m
  double min_separation_m = std::numeric_limits<double>::infinity();
  uint64_t round_timeouts = 0;  ///< arrival rounds that ended by their timeout so far
};

}  // namespace swarm3d::engine
