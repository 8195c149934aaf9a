#include "controllers/consensus.h"

#include <cmath>

namespace swarm3d::controllers {

namespace {

// resultant lengths below this (per value) have no meaningful direction
constexpr double kNoDirection = 1e-12;

}  // namespace

double ConsensusAverage(double own, std::span<const double> neighbours) {
  double sum = own;
  for (double v : neighbours) sum += v;
  return sum / static_cast<double>(1 + neighbours.size());
}

engine::Vec3 ConsensusAverage(const engine::Vec3& own, std::span<const engine::Vec3> neighbours) {
  engine::Vec3 sum = own;
  for (const engine::Vec3& v : neighbours) sum += v;
  return sum / static_cast<double>(1 + neighbours.size());
}

bool LocallyAgreed(const engine::Vec3& before, const engine::Vec3& after,
                   std::span<const engine::Vec3> neighbours, double tolerance_m) {
  if (Distance(before, after) > tolerance_m) return false;
  for (const engine::Vec3& v : neighbours) {
    if (Distance(v, after) > tolerance_m) return false;
  }
  return true;
}

double CircularMean(double own_rad, std::span<const double> neighbours_rad) {
  // average the unit vectors (cos, sin) and take the angle of the result
  double c = std::cos(own_rad);
  double s = std::sin(own_rad);
  for (double a : neighbours_rad) {
    c += std::cos(a);
    s += std::sin(a);
  }
  const double n = static_cast<double>(1 + neighbours_rad.size());
  if (std::hypot(c, s) < kNoDirection * n) return engine::WrapAngle(own_rad);
  return engine::WrapAngle(std::atan2(s, c));
}

}  // namespace swarm3d::controllers
