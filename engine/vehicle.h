// One vehicle: its rigid body (Bullet, hidden behind forward declarations), the clamping of a
// Command to the profile's limits, the heading integration (thesis eq. 1–5) and the read-back of
// the pose after a physics step. Also the initial placement of a fleet.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/types.h"
#include "engine/vehicle_profile.h"
#include "engine/world_config.h"

class btQuaternion;
class btRigidBody;
class btCollisionShape;

namespace swarm3d::engine {

/// The command a vehicle actually applies: cmd clamped to the profile's limits.
/// speed_now_m_s is the speed applied on the previous tick, pitch_rad the current pitch θ.
/// Non-finite inputs count as 0; v ∈ [v_min, v_max] (eq. 5), |Δv| ≤ a_max·dt, |q| ≤ q_max,
/// |r| ≤ r_max and, when u_max is finite, |u| = sqrt(q² + cos²θ·r²) ≤ u_max (eq. 4).
Command ClampCommand(const VehicleProfile& profile, double speed_now_m_s, double pitch_rad,
                     const Command& cmd, double dt_s);

/// Integrates the heading of pose by an already clamped command: θ += q·dt (kept within the
/// pitch limit), ψ += r·dt (wrapped into (−π, π]).
void AdvanceHeading(const VehicleProfile& profile, const Command& applied, double dt_s, Pose& pose);

/// Initial poses of config.vehicle_count vehicles from config.placement, drawn from the
/// stream (seed, trial, kPlacement, 0). Throws std::invalid_argument when they cannot be placed.
std::vector<Pose> PlaceVehicles(const WorldConfig& config);

/// A vehicle's rigid body and the state behind its actuation.
class Vehicle {
 public:
  /// A dynamic sphere body of the profile's mass at pose, using the shared shape, stepped by dt_s
  /// (which decides whether swept-sphere CCD could ever act on it).
  Vehicle(const VehicleProfile& profile, btCollisionShape* shape, const Pose& pose, double dt_s);
  ~Vehicle();
  Vehicle(Vehicle&&) noexcept;
  Vehicle& operator=(Vehicle&&) noexcept;

  btRigidBody* body() const { return body_.get(); }
  /// The body's position (single precision, as Bullet holds it), m.
  Vec3 BodyPosition() const;
  /// Speed applied on the last tick (before contacts), m/s.
  double applied_speed_m_s() const { return applied_speed_m_s_; }

  /// Clamps cmd, advances the heading of state, orients the body along (ψ, θ) and sets its
  /// velocity to v·c (eq. 1–2).
  void Actuate(const Command& cmd, double dt_s, VehicleState& state);
  /// A failed vehicle: zero velocity, applied speed 0.
  void Halt();
  /// Reads the body's position after the step: achieved speed |Δp|/dt and path length.
  void ReadBack(double dt_s, VehicleState& state) const;

 private:
  // the body's orientation and centreline for the heading angles last actuated (bit patterns),
  // reused while the angles stay the same: a hovering or straight-flying vehicle needs no
  // sines and cosines
  void Orient(double yaw_rad, double pitch_rad);
  btQuaternion KeptRotation() const;

  const VehicleProfile* profile_;
  std::unique_ptr<btRigidBody> body_;
  double applied_speed_m_s_;
  uint64_t oriented_yaw_bits_ = 0;
  uint64_t oriented_pitch_bits_ = 0;
  double rotation_[4] = {0, 0, 0, 1};  // x y z w, Bullet's scalars held exactly
  Vec3 centreline_;
};

}  // namespace swarm3d::engine
