// What an algorithm hands the renderer to draw: points in world coordinates, what each kind of
// point means for this algorithm (the frame's legend), and a headline.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/types.h"

namespace swarm3d::engine {

/// Things the renderer may draw for an algorithm, in world coordinates.
struct OverlayPoint {
  /// How a point is drawn (over everything else): kVacant a small grey dot, kOccupied a teal
  /// ring and kSlot a violet ring, both visible around a vehicle on them, kGoal a yellow dot,
  /// kFictitious a small white dot, kVisited a small teal dot (a vertex a search has seen).
  enum class Style { kVacant, kOccupied, kSlot, kGoal, kFictitious, kVisited };
  static constexpr size_t kStyleCount = 6;
  static_assert(static_cast<size_t>(Style::kVisited) + 1 == kStyleCount);
  Vec3 position_m;
  Style style = Style::kVacant;
};

struct Overlay {
  std::vector<OverlayPoint> points;  ///< grid vertices, formation slots, goals
  /// What each style means here, by Style index ("vertex visited", "fictitious target"); the
  /// legend names a style that is drawn by its label ("" = a generic name).
  std::array<std::string, OverlayPoint::kStyleCount> labels;
  std::string headline;  ///< e.g. "occupancy 87.0 %", "targets 2/3"

  void Label(OverlayPoint::Style style, std::string text) {
    labels[static_cast<size_t>(style)] = std::move(text);
  }
};

}  // namespace swarm3d::engine
