// Vehicle profiles: the size, mass and motion limits of a UAV or AUV type (no Bullet here).
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace swarm3d::engine {

enum class Medium { kAir, kWater };

/// Physical size and motion limits of a vehicle type. Rates in rad/s, speeds in m/s.
struct VehicleProfile {
  std::string name = "quadrotor";
  Medium medium = Medium::kAir;
  double radius_m = 0.3;  ///< collision sphere radius
  double mass_kg = 1.5;
  double v_min_m_s = 0.0;  ///< 0 means the vehicle can hover and turn in place
  double v_max_m_s = 5.0;
  double q_max_rad_s = 1.5;  ///< pitch-rate bound |q|
  double r_max_rad_s = 1.5;  ///< yaw-rate bound |r|
  /// bound on the turn vector |u| = |dc/dt| = sqrt(q² + cos²θ r²) (thesis eq. 4); infinity = unused
  double u_max_rad_s = std::numeric_limits<double>::infinity();
  double a_max_m_s2 = 4.0;          ///< bound on |dv/dt|
  double pitch_limit_rad = 1.4835;  ///< bound on |θ| (85° by default; torpedo AUVs less)
};

/// The built-in profiles: quadrotor, fixed_wing, hovering_auv, torpedo_auv.
const std::vector<VehicleProfile>& BuiltinProfiles();
/// The built-in profile of that name, or nullptr.
const VehicleProfile* FindProfile(std::string_view name);

}  // namespace swarm3d::engine
