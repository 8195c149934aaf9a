#include "controllers/guidance.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "controllers/turn_rate.h"

namespace swarm3d::controllers {

using engine::Command;
using engine::Vec3;

namespace {

using engine::kPi;
// a hovering vehicle only moves while its heading is within this angle of the wanted direction
constexpr double kTurnInPlaceRad = kPi / 3.0;
// the derived loiter circle is this many times the tightest turn at v_min
constexpr double kLoiterSlack = 1.5;
// gain of the orbit vector field: the wanted heading bends from radial to tangent within about
// one loiter radius of the circle
constexpr double kOrbitGain = 1.0;
// below this horizontal distance (relative to the goal distance) the bearing is undefined
constexpr double kVerticalEpsilon = 1e-9;
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

}  // namespace

Guidance::Guidance(const engine::VehicleProfile& profile, const GuidanceParams& params,
                   const engine::AvoidanceConfig& avoidance, double dt_s)
    : profile_(profile), params_(params), avoidance_(profile, avoidance, dt_s), dt_s_(dt_s) {
  if (profile_.v_min_m_s > 0.0) {
    // the tightest level turn at v_min bounds any flyable loiter circle
    const double turn_rate_max = std::min(profile_.r_max_rad_s, profile_.u_max_rad_s);
    const double tightest_m = profile_.v_min_m_s / turn_rate_max;
    loiter_radius_m_ = params_.loiter_radius_m > 0.0
                           ? std::max(params_.loiter_radius_m, tightest_m)
                           : kLoiterSlack * tightest_m;
    arrival_radius_m_ = loiter_radius_m_ + params_.arrival_tolerance_m;
  } else {
    loiter_radius_m_ = 0.0;
    arrival_radius_m_ = params_.arrival_tolerance_m;
  }
}

Command Guidance::Fly(const Observation& o, const Vec3& goal_in_m, bool& arrived) const {
  // a goal nearer a sensed wall than the vehicle can hold it (its radius and clearance, and, when
  // it cannot stop, room for its horizontal loiter circle and a turn onto it) is held that far
  // from the wall instead
  Vec3 goal_m = goal_in_m;
  if (avoidance_.enabled()) {
    for (const engine::WallSighting& w : o.walls) {
      const bool side_wall = std::abs(w.inward_normal.z) < 0.5;
      const double keep_m =
          profile_.radius_m + avoidance_.WallClearance() + (side_wall ? 2.0 * loiter_radius_m_ : 0.0);
      const double goal_from_wall_m = w.distance_m + Dot(w.inward_normal, goal_m - o.self.pose.position_m);
      if (goal_from_wall_m < keep_m) goal_m += w.inward_normal * (keep_m - goal_from_wall_m);
    }
  }
  Vec3 intended_m_s;
  const uint64_t yaw_bits = std::bit_cast<uint64_t>(o.self.pose.yaw_rad);
  const uint64_t pitch_bits = std::bit_cast<uint64_t>(o.self.pose.pitch_rad);
  if (!heading_known_ || yaw_bits != heading_yaw_bits_ || pitch_bits != heading_pitch_bits_) {
    heading_ = engine::Centreline(o.self.pose);
    heading_yaw_bits_ = yaw_bits;
    heading_pitch_bits_ = pitch_bits;
    heading_known_ = true;
  }
  const Vec3 heading = heading_;
  const Command wanted = Steer(o.self, heading, goal_m, dt_s_, arrived, &intended_m_s);
  if (!avoidance_.enabled()) return wanted;
  // a goal another vehicle sits on (within the safety distance of it) cannot be reached: it
  // counts as reached from a safety distance beyond that vehicle
  const double distance_m = Distance(o.self.pose.position_m, goal_m);
  const double keep_out_m = avoidance_.SafetyDistance();
  if (!arrived && distance_m <= arrival_radius_m_ + 2.0 * keep_out_m) {
    const Vec3 to_goal = goal_m - o.self.pose.position_m;
    for (const engine::ProximitySighting& s : o.proximity) {
      if (Distance(s.relative_position_m, to_goal) < keep_out_m) {
        arrived = true;
        break;
      }
    }
  }
  // aim to be there within the avoidance horizon, no faster: near a goal behind another vehicle
  // a fast aim makes the permitted velocity a fast orbit round it instead of a slow approach
  const double aim_m_s = Norm(intended_m_s);
  const double approach_m_s = distance_m / avoidance_.time_horizon_s();
  if (aim_m_s > approach_m_s && aim_m_s > 0.0) intended_m_s *= approach_m_s / aim_m_s;
  return avoidance_.Filter(o, heading, wanted, &intended_m_s, distance_m);
}

Command Guidance::Steer(const engine::VehicleState& self, const Vec3& goal_m, double dt_s,
                        bool& arrived, Vec3* intended_velocity_m_s) const {
  return Steer(self, engine::Centreline(self.pose), goal_m, dt_s, arrived, intended_velocity_m_s);
}

Command Guidance::Steer(const engine::VehicleState& self, const Vec3& heading, const Vec3& goal_m,
                        double dt_s, bool& arrived, Vec3* intended_velocity_m_s) const {
  const engine::VehicleProfile& pf = profile_;
  const engine::Pose& pose = self.pose;
  const Vec3 to_goal = goal_m - pose.position_m;
  const double distance_m = Norm(to_goal);
  const double horizontal_m = std::hypot(to_goal.x, to_goal.y);
  const bool bearing_defined = horizontal_m > kVerticalEpsilon * std::max(distance_m, 1.0);
  const bool can_hover = pf.v_min_m_s <= 0.0;
  arrived = distance_m <= arrival_radius_m_;
  const double cruise_m_s = params_.cruise_speed_m_s > 0.0
                                ? std::clamp(params_.cruise_speed_m_s, pf.v_min_m_s, pf.v_max_m_s)
                                : pf.v_max_m_s;

  // the speed this tick may reach, whatever is wanted: |dv| ≤ a_max·dt inside [v_min, v_max]
  auto reachable = [&](double v_m_s) {
    const double dv = pf.a_max_m_s2 * dt_s;
    v_m_s = Clamp(v_m_s, self.speed_m_s - dv, self.speed_m_s + dv);
    return Clamp(v_m_s, pf.v_min_m_s, pf.v_max_m_s);
  };

  // a hovering vehicle close enough holds its heading and brakes to a stop
  if (can_hover && distance_m <= 0.5 * params_.arrival_tolerance_m) {
    if (intended_velocity_m_s != nullptr) *intended_velocity_m_s = {};
    return {reachable(0.0), 0.0, 0.0};
  }

  double yaw_wanted_rad = pose.yaw_rad;
  double pitch_wanted_rad = 0.0;
  double yaw_feedforward_rad_s = 0.0;
  double speed_wanted_m_s = 0.0;
  if (can_hover) {
    // straight at the goal; brake so it can stop there: v ≤ sqrt(2·a_max·d) and v ≤ d/dt
    if (bearing_defined) yaw_wanted_rad = std::atan2(to_goal.y, to_goal.x);
    pitch_wanted_rad = std::atan2(-to_goal.z, horizontal_m);
    speed_wanted_m_s = std::min({cruise_m_s, std::sqrt(2.0 * pf.a_max_m_s2 * distance_m),
                                 distance_m / dt_s});
  } else {
    // orbit vector field about the goal: radial far out, tangent on the loiter circle, outward
    // inside it; the orbit sense keeps the goal on the side it is already on
    const double radius_m = loiter_radius_m_;
    const double side = heading.x * to_goal.y - heading.y * to_goal.x;
    const double sense = side >= 0.0 ? 1.0 : -1.0;
    if (bearing_defined) {
      const double bearing_rad = std::atan2(-to_goal.y, -to_goal.x);
      yaw_wanted_rad =
          bearing_rad +
          sense * (kPi / 2.0 + std::atan(kOrbitGain * (horizontal_m - radius_m) / radius_m));
      // feed forward how fast the bearing from the goal turns, so the orbit is tracked
      if (horizontal_m >= 0.5 * radius_m) {
        const Vec3 v = heading * self.speed_m_s;
        yaw_feedforward_rad_s =
            (-to_goal.x * v.y + to_goal.y * v.x) / (horizontal_m * horizontal_m);
      }
    }
    // climb or dive over the remaining horizontal run, at least one loiter radius (a helix)
    pitch_wanted_rad = std::atan2(-to_goal.z, std::max(horizontal_m - radius_m, radius_m));
    // slow to v_min by the loiter circle: v² ≤ v_min² + 2·a_max·(d − R)
    speed_wanted_m_s = std::min(
        cruise_m_s, std::sqrt(pf.v_min_m_s * pf.v_min_m_s +
                              2.0 * pf.a_max_m_s2 * std::max(0.0, distance_m - radius_m)));
  }
  pitch_wanted_rad = Clamp(pitch_wanted_rad, -pf.pitch_limit_rad, pf.pitch_limit_rad);

  // turn rates: proportional on heading error, saturated, within the turn-vector bound
  // |u| = sqrt(q² + cos²θ·r²) ≤ u_max (thesis eq. 4)
  const double k = params_.heading_gain;
  const double pitch_error_rad = pitch_wanted_rad - pose.pitch_rad;
  const double yaw_error_rad = engine::WrapAngle(yaw_wanted_rad - pose.yaw_rad);
  double q = TurnRate(k, pitch_error_rad, pf.q_max_rad_s, dt_s);
  double r = Clamp(yaw_feedforward_rad_s + TurnRate(k, yaw_error_rad, kUnbounded, dt_s),
                   -pf.r_max_rad_s, pf.r_max_rad_s);
  const double cos_pitch = std::cos(pose.pitch_rad);
  const double u = std::sqrt(q * q + cos_pitch * cos_pitch * r * r);
  if (u > pf.u_max_rad_s) {
    q *= pf.u_max_rad_s / u;
    r *= pf.u_max_rad_s / u;
  }

  // speed: slow down while the heading is off the wanted direction (tighter turns)
  const double cos_off = Dot(heading, engine::Centreline(yaw_wanted_rad, pitch_wanted_rad));
  double speed_m_s = 0.0;
  if (can_hover) {
    const double cos_limit = std::cos(kTurnInPlaceRad);
    speed_m_s = speed_wanted_m_s * Clamp((cos_off - cos_limit) / (1.0 - cos_limit), 0.0, 1.0);
  } else {
    speed_m_s = pf.v_min_m_s + (speed_wanted_m_s - pf.v_min_m_s) * std::max(0.0, cos_off);
  }
  if (intended_velocity_m_s != nullptr) {
    *intended_velocity_m_s = engine::Centreline(yaw_wanted_rad, pitch_wanted_rad) *
                             std::clamp(speed_wanted_m_s, pf.v_min_m_s, cruise_m_s);
  }
  return {reachable(speed_m_s), q, r};
}

}  // namespace swarm3d::controllers
