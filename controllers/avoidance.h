// Collision avoidance, the last stage of every agent's guidance: a safety filter between the
// command an algorithm wants and the vehicle. It turns the proximity sensor's sightings into ORCA
// half-spaces (controllers/orca.h; reciprocal, so two vehicles share each avoidance), picks the
// permitted velocity nearest the wanted one, and flies it within the vehicle's limits: a
// nonholonomic vehicle only moves along its heading, so it turns toward that velocity and takes
// the speed along its heading that the half-spaces permit (after Alonso-Mora et al., "Optimal
// reciprocal collision avoidance for multiple non-holonomic robots", DARS 2010).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "controllers/agent.h"
#include "controllers/orca.h"
#include "engine/proximity.h"
#include "engine/types.h"
#include "engine/vehicle_profile.h"
#include "engine/world_config.h"

namespace swarm3d::controllers {

/// Refuses (ParamError on key) points — grid vertices, formation slots — spacing_m apart when two
/// vehicles holding them would be closer than the safety distance 2·radius + separation margin.
void RequireSafeSpacing(const std::string& key, const std::string& what, double spacing_m,
                        const engine::WorldConfig& world);

class Avoidance {
 public:
  Avoidance() = default;
  Avoidance(const engine::VehicleProfile& profile, const engine::AvoidanceConfig& config,
            double dt_s);

  /// The command to fly instead of desired: desired itself when no sighting constrains it (or
  /// avoidance is off); otherwise the command nearest desired's velocity that keeps every
  /// vehicle and wall seen at least SafetyDistance() (walls: radius + margin) away over the
  /// horizon, within the profile's speed, acceleration and turn-rate limits.
  /// intended (optional) is the velocity desired turns and accelerates toward; without it, the
  /// velocity desired flies next tick. goal_distance_m is how far the vehicle is going (a vehicle
  /// beyond it is not in the way).
  engine::Command Filter(const Observation& observation, const engine::Command& desired,
                         const engine::Vec3* intended_m_s = nullptr,
                         double goal_distance_m = std::numeric_limits<double>::infinity()) const;
  /// Filter, given heading = engine::Centreline(observation.self.pose), which the caller has
  /// already worked out (Guidance::Fly: its sines and cosines were a fifth of a run's time).
  engine::Command Filter(const Observation& observation, const engine::Vec3& heading,
                         const engine::Command& desired, const engine::Vec3* intended_m_s,
                         double goal_distance_m) const;

  /// Centre-to-centre distance kept from another vehicle of the same size: 2·radius + margin, m.
  double SafetyDistance() const { return 2.0 * profile_.radius_m + config_.separation_margin_m; }
  double time_horizon_s() const { return horizon_s_; }
  /// Centre distance the filter keeps from another vehicle of the same size: the safety distance
  /// plus the tracking slack, m.
  double KeepOutDistance() const { return SafetyDistance() + slack_m_; }
  /// Gap kept between the vehicle's surface and a wall, m.
  double WallClearance() const { return 0.5 * config_.separation_margin_m + slack_m_; }
  bool enabled() const { return config_.enabled; }

 private:
  /// The wanted velocity turned right for vehicles on its path short of the goal (breaks
  /// head-on symmetry).
  engine::Vec3 RightOfWay(const Observation& observation, const engine::Vec3& preferred,
                          const engine::Vec3& velocity_m_s, double goal_distance_m) const;
  /// The unit direction of the step past a vehicle at other_m (relative) on the path `along`
  /// (combined_m: the centre distance kept from it; closing_m_s: own velocity minus its). Past a
  /// moving one, to the right of the closing velocity, along the walls too near to step into;
  /// past a standing one, the sideways direction that clears it in the shortest step the walls
  /// leave room for. Zero when there is none.
  engine::Vec3 SideStep(const Observation& observation, const engine::Vec3& along,
                        const engine::Vec3& other_m, const engine::Vec3& closing_m_s,
                        double combined_m, bool standing) const;
  /// The ORCA half-spaces of every wall and vehicle sighted: first the hard ones (walls, and
  /// vehicles already within the keep-out distance), whose count it returns.
  size_t BuildPlanes(const Observation& observation, const engine::Vec3& velocity_m_s) const;
  /// The direction to turn toward for the safe velocity: itself, or, when it is steeper than
  /// the pitch limit, the heading at the limit whose bearing makes the most progress along it.
  engine::Vec3 FlyableDirection(const engine::Pose& pose, const engine::Vec3& safe,
                                double speed_now_m_s, size_t hard) const;
  /// Rates that turn the heading toward direction, within the rate limits.
  void TurnToward(const engine::Pose& pose, const engine::Vec3& direction,
                  engine::Command& command) const;
  /// The reachable speed along heading nearest wanted_m_s that keeps every plane, or, when none
  /// does, that keeps the first `hard` planes, or else that breaks them least.
  double SpeedAlong(const engine::Vec3& heading, double speed_now_m_s, double wanted_m_s,
                    size_t hard) const;
  /// How far the best speed this tick reaches along heading breaks the worst of the first `hard`
  /// planes, m/s (0 when it keeps them all).
  double HardViolation(const engine::Vec3& heading, double speed_now_m_s, size_t hard) const;
  /// Zeroes command's turn, braking along the present heading, when the turned heading (the
  /// heading after a tick of command's rates) breaks the hard planes and the present one breaks
  /// them less.
  void HoldHeadingIfTurnBreaksHard(const Observation& observation, const engine::Vec3& heading,
                                   const engine::Vec3& turned, size_t hard,
                                   engine::Command& command) const;
  /// The speed in [lo, hi] along heading that breaks the worst of planes [first, last) least
  /// (of equal ones, the nearest wanted_m_s).
  double LeastViolation(const engine::Vec3& heading, size_t first, size_t last, double lo,
                        double hi, double wanted_m_s) const;

  engine::VehicleProfile profile_;
  engine::AvoidanceConfig config_{false, 0.0, 0.0};
  double dt_s_ = 0.01;
  double horizon_s_ = 1.0;
  double slack_m_ = 0.0;  ///< added to the combined radius: the tracking error of v_min > 0
  mutable std::vector<OrcaPlane> planes_;  // scratch, reused every tick
};

}  // namespace swarm3d::controllers
