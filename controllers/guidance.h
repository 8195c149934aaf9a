// Guidance: flies a vehicle to a goal point under its limits — turn toward the goal at bounded
// rates, slow down to arrive, loiter around the goal when the vehicle cannot stop (v_min > 0).
#pragma once

#include "engine/types.h"
#include "engine/vehicle_profile.h"

namespace swarm3d::controllers {

struct GuidanceParams {
  double arrival_tolerance_m = 0.5;  ///< within this of the goal counts as arrived
  double heading_gain = 2.0;         ///< turn rate per radian of heading error, 1/s
  double loiter_radius_m = 0.0;      ///< 0 = derived from v_min and the turn-rate limits
};

class Guidance {
 public:
  Guidance() = default;
  Guidance(const engine::VehicleProfile& profile, const GuidanceParams& params);

  /// The command that flies `self` toward goal_m this tick; arrived is set when within tolerance
  /// (for v_min > 0 vehicles: within tolerance of the loiter circle's reach of the goal).
  engine::Command Steer(const engine::VehicleState& self, const engine::Vec3& goal_m,
                        double dt_s, bool& arrived) const;

  const GuidanceParams& params() const { return params_; }
  const engine::VehicleProfile& profile() const { return profile_; }

 private:
  engine::VehicleProfile profile_;
  GuidanceParams params_;
};

}  // namespace swarm3d::controllers
