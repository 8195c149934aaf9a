// Basic value types shared by every layer: ids, Vec3, Box, Pose, vehicle commands and states.
// SI units throughout; world frame is right-handed with z up.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>

namespace swarm3d::engine {

inline constexpr double kPi = 3.14159265358979323846;

/// Strong id of a vehicle: its index in the scenario, stable for the whole run.
struct VehicleId {
  uint32_t value = 0;
  friend bool operator==(VehicleId, VehicleId) = default;
  friend auto operator<=>(VehicleId, VehicleId) = default;
};

/// Strong id of a target: its index in the world's target list.
struct TargetId {
  uint32_t value = 0;
  friend bool operator==(TargetId, TargetId) = default;
  friend auto operator<=>(TargetId, TargetId) = default;
};

/// A 3D vector in metres (or any SI quantity), double precision.
struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;

  constexpr Vec3() = default;
  constexpr Vec3(double x_in, double y_in, double z_in) : x(x_in), y(y_in), z(z_in) {}

  constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  constexpr Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator/(double s) const { return {x / s, y / s, z / s}; }
  constexpr Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  constexpr double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

constexpr Vec3 operator*(double s, const Vec3& v) { return v * s; }
constexpr double Dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double SquaredNorm(const Vec3& v) { return Dot(v, v); }
inline double Norm(const Vec3& v) { return std::sqrt(Dot(v, v)); }
inline double Distance(const Vec3& a, const Vec3& b) { return Norm(a - b); }
/// Unit vector along v, or the zero vector when v is (numerically) zero.
inline Vec3 Normalized(const Vec3& v) {
  const double n = Norm(v);
  return n > 1e-12 ? v / n : Vec3{};
}

/// An axis-aligned box [min, max] in metres.
struct Box {
  Vec3 min;
  Vec3 max;

  Vec3 Size() const { return max - min; }
  Vec3 Center() const { return (min + max) * 0.5; }
  double Volume() const { const Vec3 s = Size(); return s.x * s.y * s.z; }
  bool Contains(const Vec3& p, double margin_m = 0.0) const {
    return p.x >= min.x + margin_m && p.x <= max.x - margin_m && p.y >= min.y + margin_m &&
           p.y <= max.y - margin_m && p.z >= min.z + margin_m && p.z <= max.z - margin_m;
  }
  /// The point of the box (shrunk by margin_m on every side) nearest p.
  Vec3 Clamp(const Vec3& p, double margin_m = 0.0) const {
    auto c = [](double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); };
    return {c(p.x, min.x + margin_m, max.x - margin_m), c(p.y, min.y + margin_m, max.y - margin_m),
            c(p.z, min.z + margin_m, max.z - margin_m)};
  }
};

/// Pose of a vehicle: position and heading angles (no roll).
/// Heading (centreline) c = (cosθ cosψ, cosθ sinψ, −sinθ), thesis eq. 2.
struct Pose {
  Vec3 position_m;
  double yaw_rad = 0.0;    ///< ψ, about the world z axis
  double pitch_rad = 0.0;  ///< θ, positive is nose down (thesis eq. 2)
};

/// Unit centreline vector of heading angles (yaw ψ, pitch θ), thesis eq. 2.
inline Vec3 Centreline(double yaw_rad, double pitch_rad) {
  const double cp = std::cos(pitch_rad);
  return {cp * std::cos(yaw_rad), cp * std::sin(yaw_rad), -std::sin(pitch_rad)};
}
inline Vec3 Centreline(const Pose& p) { return Centreline(p.yaw_rad, p.pitch_rad); }

/// Yaw ψ and pitch θ of a (non-zero) direction, the inverse of Centreline.
inline void HeadingAngles(const Vec3& dir, double& yaw_rad, double& pitch_rad) {
  const Vec3 c = Normalized(dir);
  yaw_rad = std::atan2(c.y, c.x);
  const double s = -c.z;
  pitch_rad = std::asin(s < -1.0 ? -1.0 : (s > 1.0 ? 1.0 : s));
}

/// Angle wrapped into (−π, π].
inline double WrapAngle(double a_rad) {
  a_rad = std::fmod(a_rad + kPi, 2.0 * kPi);
  if (a_rad <= 0.0) a_rad += 2.0 * kPi;
  return a_rad - kPi;
}

/// What a controller asks of its vehicle for the next tick; the vehicle clamps it to its limits.
struct Command {
  double speed_m_s = 0.0;         ///< v along the centreline
  double pitch_rate_rad_s = 0.0;  ///< q = dθ/dt
  double yaw_rate_rad_s = 0.0;    ///< r = dψ/dt
};

/// Kinematic state of a vehicle as the engine reports it after a tick.
struct VehicleState {
  VehicleId id;
  Pose pose;
  double speed_m_s = 0.0;      ///< speed achieved over the last tick (after contacts)
  double path_length_m = 0.0;  ///< distance travelled since the start
  bool alive = true;           ///< false once the vehicle has failed
};

}  // namespace swarm3d::engine

template <>
struct std::hash<swarm3d::engine::VehicleId> {
  size_t operator()(swarm3d::engine::VehicleId id) const noexcept { return id.value; }
};
