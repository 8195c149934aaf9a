// What a vehicle's proximity sensor reports every tick: the other vehicles and the region walls
// within its short proximity range, relative to itself. The onboard collision avoidance reads it.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/types.h"
#include "engine/vehicle_profile.h"

namespace swarm3d::engine {

/// Another vehicle within proximity range, as this vehicle senses it (world axes).
struct ProximitySighting {
  Vec3 relative_position_m;     ///< p_j − p_i, from this vehicle's centre to the other's
  Vec3 relative_velocity_m_s;   ///< v_j − v_i
  double radius_m = 0.0;        ///< the other's collision radius
};

/// A region wall within proximity range.
struct WallSighting {
  Vec3 inward_normal;       ///< unit normal of the wall, pointing into the region
  double distance_m = 0.0;  ///< from this vehicle's centre to the wall's face (< 0 beyond it)
};

/// Onboard collision avoidance, as every agent's guidance applies it (see controllers/avoidance.h).
struct AvoidanceConfig {
  bool enabled = true;               ///< false: commands go to the vehicle unfiltered
  double separation_margin_m = 0.3;  ///< kept between two vehicles' surfaces, m
  double time_horizon_s = 0.0;       ///< ORCA's horizon τ; 0 = AvoidanceHorizon(profile)
};

/// The time a vehicle needs to get out of another's way: to brake from v_max when it can hover,
/// to turn about when it cannot stop (v_min > 0); at least 1 s.
inline double AvoidanceHorizon(const VehicleProfile& p) {
  constexpr double kHalfTurn = 3.14159265358979323846;
  const double turn_rate = std::min(p.r_max_rad_s, p.u_max_rad_s);
  const double horizon = p.v_min_m_s > 0.0 ? kHalfTurn / turn_rate
                                           : (p.v_max_m_s - p.v_min_m_s) / p.a_max_m_s2;
  return std::max(1.0, horizon);
}

/// The default proximity range: what two vehicles close at v_max within the avoidance horizon,
/// plus the safety distance 2·radius + margin, and never below four body diameters.
inline double DefaultProximityRange(const VehicleProfile& p, double separation_margin_m) {
  const double safety_m = 2.0 * p.radius_m + separation_margin_m;
  return std::max(8.0 * p.radius_m, 2.0 * p.v_max_m_s * AvoidanceHorizon(p) + safety_m);
}

}  // namespace swarm3d::engine
