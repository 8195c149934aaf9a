// What an algorithm hands the renderer to draw: points in world coordinates and a headline.
#pragma once

#include <string>
#include <vector>

#include "engine/types.h"

namespace swarm3d::engine {

/// Things the renderer may draw for an algorithm, in world coordinates.
struct OverlayPoint {
  enum class Style { kVacant, kOccupied, kSlot, kGoal };
  Vec3 position_m;
  Style style = Style::kVacant;
};

struct Overlay {
  std::vector<OverlayPoint> points;  ///< grid vertices, formation slots, goals
  std::string headline;              ///< e.g. "occupancy 87.0 %", "targets 2/3"
};

}  // namespace swarm3d::engine
