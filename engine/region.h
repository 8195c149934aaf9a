// The region M: an axis-aligned box bounded by six thin static box walls just outside it.
// Pure geometry (no Bullet); world.cpp turns the walls into static Bullet boxes.
#pragma once

#include <array>

#include "engine/types.h"

namespace swarm3d::engine {

/// One static wall: a box given by its centre and half extents, in metres.
struct WallBox {
  Vec3 center_m;
  Vec3 half_extents_m;
};

/// The bounded region and the walls that keep every vehicle inside it.
class Region {
 public:
  /// Walls of thickness_m just outside box; they overlap at the edges so corners are closed.
  Region(const Box& box, double thickness_m);

  const Box& box() const { return box_; }
  double wall_thickness_m() const { return thickness_m_; }
  /// The six walls in the order −x, +x, −y, +y, −z, +z.
  const std::array<WallBox, 6>& walls() const { return walls_; }
  /// The box shrunk by margin_m on every side (what a sphere of that radius can reach).
  Box Shrunk(double margin_m) const;

  /// Wall thickness a vehicle cannot tunnel through in one tick: several times v_max·dt.
  static double SafeThickness(double requested_m, double v_max_m_s, double dt_s);

 private:
  Box box_;
  double thickness_m_;
  std::array<WallBox, 6> walls_;
};

}  // namespace swarm3d::engine
