#include "engine/region.h"

#include <algorithm>
#include <stdexcept>

namespace swarm3d::engine {

namespace {
// a wall is at least this many ticks of travel thick, so no single step can cross it
constexpr double kTicksOfTravel = 8.0;
}  // namespace

Region::Region(const Box& box, double thickness_m) : box_(box), thickness_m_(thickness_m) {
  const Vec3 size = box.Size();
  if (!(size.x > 0.0 && size.y > 0.0 && size.z > 0.0)) {
    throw std::invalid_argument("region: box must have a positive size on every axis");
  }
  if (!(thickness_m > 0.0)) throw std::invalid_argument("region: wall thickness must be > 0");

  // each wall spans its face plus the thickness on every side, so neighbouring walls overlap
  const Vec3 c = box.Center();
  const double h = 0.5 * thickness_m;
  const Vec3 half = size * 0.5 + Vec3{thickness_m, thickness_m, thickness_m};
  walls_[0] = {{box.min.x - h, c.y, c.z}, {h, half.y, half.z}};
  walls_[1] = {{box.max.x + h, c.y, c.z}, {h, half.y, half.z}};
  walls_[2] = {{c.x, box.min.y - h, c.z}, {half.x, h, half.z}};
  walls_[3] = {{c.x, box.max.y + h, c.z}, {half.x, h, half.z}};
  walls_[4] = {{c.x, c.y, box.min.z - h}, {half.x, half.y, h}};
  walls_[5] = {{c.x, c.y, box.max.z + h}, {half.x, half.y, h}};
}

Box Region::Shrunk(double margin_m) const {
  return {box_.min + Vec3{margin_m, margin_m, margin_m},
          box_.max - Vec3{margin_m, margin_m, margin_m}};
}

double Region::SafeThickness(double requested_m, double v_max_m_s, double dt_s) {
  return std::max(requested_m, kTicksOfTravel * v_max_m_s * dt_s);
}

}  // namespace swarm3d::engine
