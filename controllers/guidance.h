// Guidance: flies a vehicle to a goal point under its limits — turn toward the goal at bounded
// rates, slow down to arrive, loiter around the goal when the vehicle cannot stop (v_min > 0) —
// and, last, passes the command through collision avoidance (controllers/avoidance.h).
#pragma once

#include <cstdint>

#include "controllers/agent.h"
#include "controllers/avoidance.h"
#include "engine/proximity.h"
#include "engine/types.h"
#include "engine/vehicle_profile.h"

namespace swarm3d::controllers {

struct GuidanceParams {
  double arrival_tolerance_m = 0.5;  ///< within this of the goal counts as arrived
  double heading_gain = 2.0;         ///< turn rate per radian of heading error, 1/s
  double loiter_radius_m = 0.0;      ///< 0 = derived from v_min and the turn-rate limits
  double cruise_speed_m_s = 0.0;     ///< fastest speed flown toward a goal; 0 = v_max
};

/// Arrival rule. A vehicle that can hover (v_min = 0) flies straight at the goal, turning in
/// place first when its heading is far off, and has arrived within arrival_tolerance_m of it.
/// A vehicle that cannot stop (v_min > 0) converges onto a horizontal loiter circle of radius
/// LoiterRadius() centred on the goal (spiralling up or down to the goal's height when it is
/// steeply above or below), and has arrived within LoiterRadius() + arrival_tolerance_m of it.
/// The loiter radius is 1.5·v_min / min(r_max, u_max), so the orbit is flyable at v_min with
/// turn authority to spare, or loiter_radius_m when set (never below the tightest turn at v_min);
/// a goal inside the vehicle's turning circle is therefore reached by the orbit, never circled
/// at a distance forever.
class Guidance {
 public:
  Guidance() = default;
  /// Guidance for one vehicle; avoidance configures the safety filter Fly applies last.
  Guidance(const engine::VehicleProfile& profile, const GuidanceParams& params,
           const engine::AvoidanceConfig& avoidance = {}, double dt_s = 0.01);

  /// What an agent calls every tick: Steer toward goal_m from the observed state, then the
  /// collision-avoidance filter on the proximity sightings. arrived as for Steer, and also when
  /// the goal is taken: within a safety distance of it with another vehicle sensed nearer to it
  /// (two vehicles sent to one point never wait for each other).
  engine::Command Fly(const Observation& observation, const engine::Vec3& goal_m,
                      bool& arrived) const;

  /// The command that flies `self` toward goal_m this tick, without avoidance; arrived is set
  /// when within tolerance (for v_min > 0 vehicles: within tolerance of the loiter circle's
  /// reach of the goal).
  /// intended_velocity_m_s (optional) receives the velocity the command turns and accelerates
  /// toward (the wanted heading at the wanted speed).
  engine::Command Steer(const engine::VehicleState& self, const engine::Vec3& goal_m,
                        double dt_s, bool& arrived,
                        engine::Vec3* intended_velocity_m_s = nullptr) const;
  /// Steer, given heading = engine::Centreline(self.pose): Fly works it out once for Steer and
  /// the avoidance filter.
  engine::Command Steer(const engine::VehicleState& self, const engine::Vec3& heading,
                        const engine::Vec3& goal_m, double dt_s, bool& arrived,
                        engine::Vec3* intended_velocity_m_s) const;

  const GuidanceParams& params() const { return params_; }
  const engine::VehicleProfile& profile() const { return profile_; }
  /// Radius of the loiter circle about the goal, m (0 for vehicles that can hover).
  double LoiterRadius() const { return loiter_radius_m_; }
  /// Distance from the goal within which Steer reports arrival, m (see the arrival rule above).
  double ArrivalRadius() const { return arrival_radius_m_; }
  const Avoidance& avoidance() const { return avoidance_; }
  /// Spacing of the stations vehicles sent to one point hold about it (controllers/stations.h):
  /// wide enough for a vehicle to pass between two held stations (twice the distance avoidance
  /// keeps), plus the arrival tolerance, m. Closer stations would wall a vehicle in.
  double StationSpacing() const {
    return 2.0 * avoidance_.KeepOutDistance() + params_.arrival_tolerance_m;
  }

 private:
  engine::VehicleProfile profile_;
  GuidanceParams params_;
  Avoidance avoidance_;
  double dt_s_ = 0.01;
  double loiter_radius_m_ = 0.0;
  double arrival_radius_m_ = GuidanceParams{}.arrival_tolerance_m;
  // Fly's heading (engine::Centreline of the pose) for the angles it last saw, by bit pattern:
  // a vehicle holding its heading needs no sines and cosines (each agent owns its guidance)
  mutable uint64_t heading_yaw_bits_ = 0;
  mutable uint64_t heading_pitch_bits_ = 0;
  mutable bool heading_known_ = false;
  mutable engine::Vec3 heading_;
};

}  // namespace swarm3d::controllers
