#include "controllers/avoidance.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

#include "controllers/params.h"
#include "controllers/turn_rate.h"

namespace swarm3d::controllers {

using engine::Command;
using engine::Vec3;

namespace {

// the heading turns toward the safe velocity at this rate per radian of error, 1/s
constexpr double kTurnGain = 3.0;
// a safe velocity slower than this share of v_max gives no direction worth turning to
constexpr double kDirectionFloor = 0.05;
// the filter leaves a command alone when the safe velocity is this close to the wanted one, m/s
constexpr double kUnchanged_m_s = 1e-9;
// a vehicle that can hover strays from the safe velocity by about this share of its radius
// while it turns onto it
constexpr double kHoverSlack = 0.5;
// share of the wanted speed turned to the right of a vehicle on the wanted path
constexpr double kRightOfWay = 0.5;
// a side step left shorter than this (squared, of a unit step) by the walls is blocked
constexpr double kBlockedStep = 0.01;
// a vehicle is in the way when it flies at least this share of v_max, and not within
// acos(kSameWayCos) of this one's direction (oncoming or crossing, not overtaken)
constexpr double kOncomingFloor = 0.1;
constexpr double kSameWayCos = 0.5;
// walls are avoided over this many avoidance horizons (nothing reciprocates)
constexpr double kWallHorizons = 2.0;
// a vehicle that can stop may close on a wall at the speed it can still brake from within the
// room left (the stopping-distance barrier of braking-based collision avoidance; cf. Ames et
// al., "Control barrier function based quadratic programs", IEEE TAC 2017), with this share of
// its acceleration kept for the braking: the horizon law alone (v_n ≤ room/2τ) makes the last
// metres to a goal by a wall an exponential crawl
constexpr double kWallBrakeShare = 0.5;
// speed along the heading judges a plane kept when it is broken by less than this, m/s: a
// vehicle held exactly at a wall's clearance (where guidance puts goals near walls) has a plane
// asking it to part at 1e-13 m/s, which a heading a hair toward the wall cannot give at any speed
constexpr double kPlaneTolerance_m_s = 1e-3;
// two vehicles already inside each other's safety distance part within this share of the
// horizon (RVO2 parts them within one of its 0.25 s steps; one 0.01 s tick would ask for speeds
// no vehicle has, and a crowd would freeze in the least-violation fallback)
constexpr double kPartingHorizons = 0.2;
// a safe velocity on the boundary of a hard plane (a wall, a vehicle within the keep-out
// distance) is turned toward this far off the boundary, a unit direction plus this times the
// plane's normal (about 3°)
constexpr double kBoundaryTilt = 0.05;

// the speeds one tick can reach from speed_now_m_s: |Δv| ≤ a_max·dt inside [v_min, v_max]
struct SpeedRange {
  double lo_m_s, hi_m_s;
};
SpeedRange ReachableSpeeds(const engine::VehicleProfile& profile, double dt_s,
                           double speed_now_m_s) {
  const double dv = profile.a_max_m_s2 * dt_s;
  return {Clamp(speed_now_m_s - dv, profile.v_min_m_s, profile.v_max_m_s),
          Clamp(speed_now_m_s + dv, profile.v_min_m_s, profile.v_max_m_s)};
}

// direction, tilted off the boundaries of the first `hard` planes that safe lies on. The turn
// toward a direction is proportional, so a heading turning onto a boundary direction approaches
// it for ever from the side it starts on: a vehicle at a wall's clearance (room 0) with its nose
// a little into the wall crawled at the ~1 mm/s the plane's tolerance permits for seconds while
// its pitch decayed toward level. Aimed a little off the boundary, the heading crosses onto the
// permitted side in finite time
Vec3 TiltOffBounds(const Vec3& direction, const Vec3& safe, const std::vector<OrcaPlane>& planes,
                   size_t hard) {
  Vec3 tilted = direction;
  bool on_bound = false;
  for (size_t k = 0; k < hard; ++k) {
    const OrcaPlane& plane = planes[k];
    if (Dot(plane.normal, safe) - Dot(plane.normal, plane.point) > kPlaneTolerance_m_s) continue;
    tilted += plane.normal * kBoundaryTilt;
    on_bound = true;
  }
  return on_bound ? engine::Normalized(tilted) : direction;
}

// the heading after one tick of command's pitch and yaw rates; `heading` (the pose's own) when
// the angles come out the same, bit for bit (no turn: no sines and cosines)
Vec3 TurnedHeading(const engine::Pose& pose, const Vec3& heading, const Command& command,
                   double dt_s) {
  engine::Pose turned = pose;
  turned.yaw_rad += command.yaw_rate_rad_s * dt_s;
  turned.pitch_rad += command.pitch_rate_rad_s * dt_s;
  if (std::bit_cast<uint64_t>(turned.yaw_rad) == std::bit_cast<uint64_t>(pose.yaw_rad) &&
      std::bit_cast<uint64_t>(turned.pitch_rad) == std::bit_cast<uint64_t>(pose.pitch_rad)) {
    return heading;
  }
  return engine::Centreline(turned);
}

}  // namespace

void RequireSafeSpacing(const std::string& key, const std::string& what, double spacing_m,
                        const engine::WorldConfig& world) {
  const double safety_m = 2.0 * world.profile.radius_m + world.avoidance.separation_margin_m;
  if (spacing_m >= safety_m) return;
  char message[256];
  std::snprintf(message, sizeof message,
                "%s are %.3g m apart, closer than the safety distance 2·radius + "
                "guidance.separation_margin = %.3g m",
                what.c_str(), spacing_m, safety_m);
  throw ParamError(key, message);
}

Avoidance::Avoidance(const engine::VehicleProfile& profile, const engine::AvoidanceConfig& config,
                     double dt_s)
    : profile_(profile),
      config_(config),
      dt_s_(dt_s),
      horizon_s_(config.time_horizon_s > 0.0 ? config.time_horizon_s
                                              : engine::AvoidanceHorizon(profile)),
      // a vehicle that cannot stop strays from the safe velocity by about its tightest turn
      // while it turns onto it (the tracking error of non-holonomic ORCA)
      slack_m_(profile.v_min_m_s > 0.0
                   ? profile.v_min_m_s / std::min(profile.r_max_rad_s, profile.u_max_rad_s)
                   : kHoverSlack * profile.radius_m) {}

Vec3 Avoidance::RightOfWay(const Observation& o, const Vec3& preferred, const Vec3& velocity_m_s,
                           double goal_distance_m) const {
  // ORCA alone brakes two vehicles that meet exactly head on to a standstill a safety distance
  // apart (and two crossing at right angles in the middle); the rule of the road breaks the tie:
  // a moving vehicle, oncoming or crossing, on the wanted path within the horizon turns the
  // wanted velocity to the right (z up). Both do it, so they pass each other. Only for vehicles
  // short of the goal. A standing vehicle counts only once this one has stopped too: ORCA's
  // geometry steers round one a little off the path, but one exactly on it (a vehicle holding
  // the station this one must pass to reach its own) leaves it at a standstill facing it, the
  // local minimum of velocity obstacles; a bias while still moving makes a vehicle circle it.
  const double speed = Norm(preferred);
  if (speed <= 1e-9) return preferred;
  const Vec3 along = preferred / speed;
  const bool stopped = Norm(velocity_m_s) < kOncomingFloor * profile_.v_max_m_s;
  Vec3 bias;
  for (const engine::ProximitySighting& s : o.proximity) {
    const Vec3& p = s.relative_position_m;
    const double ahead_m = Dot(p, along);
    const double combined_m = profile_.radius_m + s.radius_m + config_.separation_margin_m + slack_m_;
    if (ahead_m <= 0.0 || ahead_m > combined_m + 2.0 * speed * horizon_s_) continue;
    if (ahead_m + combined_m >= goal_distance_m) continue;
    const Vec3 other_velocity = velocity_m_s + s.relative_velocity_m_s;
    const double other_speed = Norm(other_velocity);
    const bool standing = other_speed < kOncomingFloor * profile_.v_max_m_s;
    if (standing) {
      if (!stopped) continue;
    } else if (Dot(other_velocity, along) > kSameWayCos * other_speed) {
      continue;
    }
    if (Norm(p - along * ahead_m) >= combined_m) continue;
    bias += SideStep(o, along, p, velocity_m_s - other_velocity, combined_m, standing) *
            (kRightOfWay * speed);
  }
  return preferred + bias;
}

Vec3 Avoidance::SideStep(const Observation& o, const Vec3& along, const Vec3& other_m,
                         const Vec3& closing_m_s, double combined_m, bool standing) const {
  // to the right with z up; climbing or diving straight, to the right of +x. Past a moving
  // vehicle, the right of the closing velocity (own minus the other's), not of the own path:
  // the other's closing velocity is its negative, so the two steps are opposite and the pair
  // parts whatever their paths (each taking the right of its own path, two vehicles passing
  // vertically, one climbing, one diving slightly off the vertical, stepped the same way and met)
  const Vec3 basis = standing || SquaredNorm(closing_m_s) < 1e-12 ? along : closing_m_s;
  Vec3 right = Cross(basis, Vec3{0, 0, 1});
  if (SquaredNorm(right) < 1e-6 * SquaredNorm(basis)) right = Cross(basis, Vec3{1, 0, 0});
  right = engine::Normalized(right);
  // how far the walls let the vehicle move along unit direction d, m
  const auto room_along = [&](const Vec3& d) {
    double room_m = std::numeric_limits<double>::infinity();
    for (const engine::WallSighting& w : o.walls) {
      const double toward = -Dot(d, w.inward_normal);
      if (toward <= 1e-12) continue;
      const double free_m = std::max(0.0, w.distance_m - profile_.radius_m - WallClearance());
      room_m = std::min(room_m, free_m / toward);
    }
    return room_m;
  };
  if (standing) {
    // a vehicle holding its station does not reciprocate: of the sideways directions (across
    // the path: away from the other, and the eight of right and up), the one the walls have room
    // for that clears it soonest: the turn onto it at the turn-rate limit, then the step at the
    // right-of-way speed. Away from walls it is the side ORCA's geometry already steers to (a
    // rule that fought it held a vehicle at a standstill on the floor of the region); at the edge
    // of two walls it is the way out along one of them. The turn keeps the choice as the vehicle
    // turns onto it: by the step alone two ways about as short took turns with the wanted path's
    // small changes, and the vehicle turned in place between them below the other for rounds
    const Vec3 off = other_m - along * Dot(other_m, along);  // the other's offset from the path
    const Vec3 up = Cross(right, along);
    const double k = std::sqrt(0.5);
    const Vec3 candidates[9] = {off * -1.0,       right,           -right,
                                up,               -up,             (right + up) * k,
                                (right - up) * k, (up - right) * k, (right + up) * -k};
    const Vec3 heading = engine::Centreline(o.self.pose);
    const double turn_rad_s = std::min(profile_.q_max_rad_s, profile_.r_max_rad_s);
    const double step_m_s = kRightOfWay * profile_.v_max_m_s;
    Vec3 best;
    double best_s = std::numeric_limits<double>::infinity();
    for (const Vec3& c : candidates) {
      if (SquaredNorm(c) < 1e-12) continue;
      const Vec3 d = engine::Normalized(c);
      // the step x along d after which the other is combined_m off the path:
      // |x·d − off|² = combined², the larger root
      const double b = Dot(d, off);
      const double step_m =
          b + std::sqrt(std::max(0.0, b * b - SquaredNorm(off) + combined_m * combined_m));
      if (step_m > room_along(d)) continue;
      const double turn_s = std::acos(Clamp(Dot(heading, d), -1.0, 1.0)) / turn_rad_s;
      const double time_s = turn_s + step_m / step_m_s;
      if (time_s < best_s - 1e-9) {
        best_s = time_s;
        best = d;
      }
    }
    return best;
  }
  // two moving vehicles both take their right, so they part. A step into a wall nearer than the
  // pass needs cannot be flown (the wall's plane holds the vehicle where it leads): the step keeps
  // its part along such walls, or, with none left, goes left
  const auto along_walls = [&](Vec3 step) {
    for (const engine::WallSighting& w : o.walls) {
      if (w.distance_m - profile_.radius_m - WallClearance() >= combined_m) continue;
      const double into = -Dot(step, w.inward_normal);
      if (into > 0.0) step += w.inward_normal * into;
    }
    return step;
  };
  Vec3 step = along_walls(right);
  if (SquaredNorm(step) < kBlockedStep) step = along_walls(-right);
  return SquaredNorm(step) < kBlockedStep ? Vec3{} : engine::Normalized(step);
}

size_t Avoidance::BuildPlanes(const Observation& o, const Vec3& velocity_m_s) const {
  planes_.clear();
  // walls are static: the vehicle takes all of it, keeping radius + half the margin (and its
  // tracking slack) off the face
  for (const engine::WallSighting& w : o.walls) {
    const double clearance_m = profile_.radius_m + WallClearance();
    const double room_m = w.distance_m - clearance_m;
    // ⟨n, v⟩ ≥ −room/τ: approach the wall no faster than it can be reached within the horizon;
    // inside the clearance already: back off within the parting time
    double limit_m_s = room_m >= 0.0 ? -room_m / (kWallHorizons * horizon_s_)
                                     : -room_m / std::max(dt_s_, kPartingHorizons * horizon_s_);
    if (room_m >= 0.0 && profile_.v_min_m_s <= 0.0) {
      // or, a vehicle that can stop, no faster than it can still brake from along its heading:
      // braking at a_b from speed s along a heading h closes s²·⟨h, −n⟩/2a_b = s·v_n/2a_b, so
      // v_n ≤ 2·a_b·room/s, with s the fastest speed this tick reaches (head on, s = v_n, it is
      // v_n ≤ √(2·a_b·room); a vehicle grazing the wall at speed must come slower across it, as
      // braking takes it along the wall as much as toward it)
      const double brake_m_s2 = kWallBrakeShare * profile_.a_max_m_s2;
      const double fastest_m_s =
          std::min(profile_.v_max_m_s, Norm(velocity_m_s) + profile_.a_max_m_s2 * dt_s_);
      const double braking_m_s = std::min(std::sqrt(2.0 * brake_m_s2 * room_m),
                                          2.0 * brake_m_s2 * room_m / fastest_m_s);
      limit_m_s = std::min(limit_m_s, -braking_m_s);
    }
    planes_.push_back({w.inward_normal * limit_m_s, w.inward_normal});
  }
  // other vehicles: reciprocal, each takes half of the avoidance (ORCA); those within the keep-out
  // distance first, hard like the walls, then the others
  size_t hard = planes_.size();
  for (int pass = 0; pass < 2; ++pass) {
    for (const engine::ProximitySighting& s : o.proximity) {
      const Vec3& p = s.relative_position_m;
      const double safety_m = profile_.radius_m + s.radius_m + config_.separation_margin_m;
      const double combined_m = safety_m + slack_m_;
      const double distance_sq = SquaredNorm(p);
      const bool close = distance_sq < combined_m * combined_m;
      if (close != (pass == 0)) continue;
      const Vec3 other_velocity = velocity_m_s + s.relative_velocity_m_s;
      if (close && distance_sq >= safety_m * safety_m) {
        // inside the tracking slack, outside the safety distance: approach no faster than the
        // room left can be closed within the horizon, ⟨n, v_A − v_B⟩ ≥ −room/τ with n pointing
        // away from B, each taking half. ORCA's own plane here would ask a vehicle at rest to
        // part at a fraction of a mm/s, which no speed one tick's acceleration reaches along a
        // heading across the other's bearing gives, and would hold it there for ever
        const double distance_m = std::sqrt(distance_sq);
        const Vec3 n = p * (-1.0 / distance_m);
        const double room_m = distance_m - safety_m;
        const double change_m_s = -room_m / horizon_s_ - Dot(n, velocity_m_s - other_velocity);
        planes_.push_back({velocity_m_s + n * (0.5 * change_m_s), n});
        continue;
      }
      planes_.push_back(OrcaHalfSpace(p, velocity_m_s, other_velocity, combined_m, horizon_s_,
                                      std::max(dt_s_, kPartingHorizons * horizon_s_), 0.5));
    }
    if (pass == 0) hard = planes_.size();
  }
  return hard;
}

void Avoidance::TurnToward(const engine::Pose& pose, const Vec3& direction, Command& command) const {
  double yaw_rad = pose.yaw_rad, pitch_rad = pose.pitch_rad;
  engine::HeadingAngles(direction, yaw_rad, pitch_rad);
  // a (nearly) vertical direction keeps the yaw, whose bearing it does not define; a pitch
  // beyond the vehicle's limit is flown at the limit
  if (std::hypot(direction.x, direction.y) <= 0.05) yaw_rad = pose.yaw_rad;
  pitch_rad = Clamp(pitch_rad, -profile_.pitch_limit_rad, profile_.pitch_limit_rad);
  double q = TurnRate(kTurnGain, pitch_rad - pose.pitch_rad, profile_.q_max_rad_s, dt_s_);
  double r = TurnRate(kTurnGain, engine::WrapAngle(yaw_rad - pose.yaw_rad), profile_.r_max_rad_s,
                      dt_s_);
  // |u| = sqrt(q² + cos²θ·r²) ≤ u_max (thesis eq. 4)
  const double cos_pitch = std::cos(pose.pitch_rad);
  const double u = std::sqrt(q * q + cos_pitch * cos_pitch * r * r);
  if (u > profile_.u_max_rad_s) {
    q *= profile_.u_max_rad_s / u * (1.0 - 1e-12);
    r *= profile_.u_max_rad_s / u * (1.0 - 1e-12);
  }
  command.pitch_rate_rad_s = q;
  command.yaw_rate_rad_s = r;
}

Vec3 Avoidance::FlyableDirection(const engine::Pose& pose, const Vec3& safe, double speed_now_m_s,
                                  size_t hard) const {
  const Vec3 direction = safe / Norm(safe);
  double yaw_rad = pose.yaw_rad, pitch_rad = 0.0;
  engine::HeadingAngles(direction, yaw_rad, pitch_rad);
  const double limit = profile_.pitch_limit_rad;
  if (std::abs(pitch_rad) <= limit) return direction;
  // steeper than the pitch limit: the heading keeps a horizontal part cos(limit) whose bearing
  // the direction hardly defines. Pointed at a wall the vehicle climbs beside, the wall's plane
  // permits no speed at all (a vehicle stood for ever at a corner of the region). Of the
  // direction's own bearing, the bearing away from the hard planes (walls, close vehicles) and
  // the current one, the heading that makes the most progress along the safe velocity is flown.
  const double pitch_flown = Clamp(pitch_rad, -limit, limit);
  Vec3 away;
  for (size_t k = 0; k < hard; ++k) away += Vec3{planes_[k].normal.x, planes_[k].normal.y, 0.0};
  double candidates[3] = {pose.yaw_rad, 0.0, 0.0};
  int count = 1;
  if (std::hypot(direction.x, direction.y) > 1e-12) candidates[count++] = yaw_rad;
  if (std::hypot(away.x, away.y) > 1e-9) candidates[count++] = std::atan2(away.y, away.x);
  Vec3 best = engine::Centreline(pose.yaw_rad, pitch_flown);
  double best_progress = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < count; ++c) {
    const Vec3 heading = engine::Centreline(candidates[c], pitch_flown);
    const double speed = SpeedAlong(heading, speed_now_m_s, Dot(safe, heading), hard);
    const double progress = speed * Dot(heading, direction);
    if (progress > best_progress + 1e-12) {
      best_progress = progress;
      best = heading;
    }
  }
  return best;
}

double Avoidance::SpeedAlong(const Vec3& heading, double speed_now_m_s, double wanted_m_s,
                             size_t hard) const {
  const auto [lo, hi] = ReachableSpeeds(profile_, dt_s_, speed_now_m_s);
  // each plane bounds s·⟨n, c⟩ ≥ ⟨n, point⟩: an interval of permitted speeds along c, first of
  // the hard planes (walls), then of all
  auto permitted = [&](size_t count, double& low, double& high) {
    low = lo;
    high = hi;
    for (size_t k = 0; k < count; ++k) {
      const OrcaPlane& plane = planes_[k];
      const double a = Dot(plane.normal, heading);
      const double b = Dot(plane.normal, plane.point) - kPlaneTolerance_m_s;
      if (std::abs(a) <= 1e-12) {
        if (b > 0.0) low = std::numeric_limits<double>::infinity();  // no speed along c helps
      } else if (a > 0.0) {
        low = std::max(low, b / a);
      } else {
        high = std::min(high, b / a);
      }
    }
    return low <= high;
  };
  double low = lo, high = hi;
  if (permitted(planes_.size(), low, high)) return Clamp(wanted_m_s, low, high);
  // no reachable speed keeps every plane: the vehicle cannot yet fly the safe velocity along its
  // heading (the tracking lag of non-holonomic ORCA while the turn brings the heading round).
  // Within what the hard planes permit (walls, and vehicles already within the keep-out
  // distance), it takes the speed that breaks the others least, no faster than the safe
  // velocity's component along the heading: a heading that still points into another's velocity
  // obstacle brakes. (That component, flown as it was, let two vehicles turning onto nearly the
  // same course from either side close at 3 m/s from 1.6 m while each turned, and meet.) When
  // even the hard planes cannot be kept, the reachable speed that breaks them least
  if (permitted(hard, low, high)) {
    const double wanted = Clamp(wanted_m_s, low, high);
    return LeastViolation(heading, hard, planes_.size(), low, wanted, wanted);
  }
  return LeastViolation(heading, 0, hard, lo, hi, wanted_m_s);
}

double Avoidance::LeastViolation(const Vec3& heading, size_t first, size_t last, double lo,
                                 double hi, double wanted_m_s) const {
  // how far speed s along the heading breaks the worst of the planes [first, last)
  auto worst = [&](double s) {
    double v = -std::numeric_limits<double>::infinity();
    for (size_t k = first; k < last; ++k) {
      v = std::max(v, Dot(planes_[k].normal, planes_[k].point) - s * Dot(planes_[k].normal, heading));
    }
    return v;
  };
  // the worst violation is convex and piecewise linear in s: its minimum is at an end of the
  // interval or where two planes' violations cross, or anywhere on a flat bottom (where the
  // speed nearest the wanted one is taken)
  double best_s = Clamp(wanted_m_s, lo, hi), best_v = worst(best_s);
  auto consider = [&](double s) {
    if (!(s >= lo && s <= hi)) return;
    const double v = worst(s);
    if (v < best_v - 1e-12 ||
        (v <= best_v + 1e-12 && std::abs(s - wanted_m_s) < std::abs(best_s - wanted_m_s))) {
      best_s = s;
      best_v = v;
    }
  };
  consider(lo);
  consider(hi);
  for (size_t i = first; i < last; ++i) {
    for (size_t j = i + 1; j < last; ++j) {
      const double ai = Dot(planes_[i].normal, heading), aj = Dot(planes_[j].normal, heading);
      if (std::abs(ai - aj) <= 1e-12) continue;
      consider((Dot(planes_[i].normal, planes_[i].point) - Dot(planes_[j].normal, planes_[j].point)) /
               (ai - aj));
    }
  }
  return best_s;
}

Command Avoidance::Filter(const Observation& o, const Command& desired,
                          const Vec3* intended_m_s, double goal_distance_m) const {
  if (!config_.enabled || (o.proximity.empty() && o.walls.empty())) return desired;
  return Filter(o, engine::Centreline(o.self.pose), desired, intended_m_s, goal_distance_m);
}

Command Avoidance::Filter(const Observation& o, const Vec3& heading, const Command& desired,
                          const Vec3* intended_m_s, double goal_distance_m) const {
  if (!config_.enabled || (o.proximity.empty() && o.walls.empty())) return desired;
  const engine::Pose& pose = o.self.pose;
  const Vec3 velocity = heading * o.self.speed_m_s;

  // the velocity the wanted command aims at: the heading it turns to at the speed it heads for
  // (the next tick's velocity alone, a turn and an acceleration limit away from the aim, would
  // shrink under every projection and never get there)
  // (the heading desired turns to, worked out once, when it is needed)
  Vec3 turned_desired;
  bool turned_known = false;
  auto desired_turned = [&] {
    if (!turned_known) turned_desired = TurnedHeading(pose, heading, desired, dt_s_);
    turned_known = true;
    return turned_desired;
  };
  Vec3 aim;
  if (intended_m_s != nullptr) {
    aim = *intended_m_s;
  } else {
    aim = desired_turned() * Clamp(desired.speed_m_s, profile_.v_min_m_s, profile_.v_max_m_s);
  }
  const Vec3 preferred = RightOfWay(o, aim, velocity, goal_distance_m);

  // the permitted velocity nearest it (ORCA)
  const size_t hard = BuildPlanes(o, velocity);
  bool feasible = false;
  Vec3 safe = SolveOrca(planes_, profile_.v_max_m_s, preferred, &feasible, hard);
  if (feasible && SquaredNorm(safe - aim) <= kUnchanged_m_s * kUnchanged_m_s) {
    // the aim is safe; so must the wanted command be on its way there (a turn toward a safe aim
    // can sweep the heading through a wall or a vehicle): its speed along the heading it turns to
    // is kept within what the planes permit. (A right-of-way step the planes permit is flown
    // below: the wanted command ignores it, and two vehicles side by side, each heading a
    // little toward the other, stood still for the round's timeout.)
    Command command = desired;
    command.speed_m_s = SpeedAlong(desired_turned(), o.self.speed_m_s, desired.speed_m_s, hard);
    HoldHeadingIfTurnBreaksHard(o, heading, desired_turned(), hard, command);
    return command;
  }
  // a vehicle that cannot stop, wanting to turn back through another's side, would fly on beside
  // it for ever (each keeps the other from turning): it turns back the other way round instead
  if (profile_.v_min_m_s > 0.0 && Dot(preferred, heading) < 0.0) {
    const Vec3 along = heading * Dot(preferred, heading);
    const Vec3 mirrored = along - (preferred - along);
    bool mirrored_feasible = false;
    const Vec3 other = SolveOrca(planes_, profile_.v_max_m_s, mirrored, &mirrored_feasible, hard);
    if (SquaredNorm(other - mirrored) + 1e-12 < SquaredNorm(safe - preferred)) {
      safe = other;
      feasible = mirrored_feasible;
    }
  }

  // fly it: turn toward it, and take the permitted speed along the heading this tick gives
  Command command = desired;
  const double safe_speed = Norm(safe);
  if (safe_speed > kDirectionFloor * profile_.v_max_m_s) {
    const Vec3 direction = FlyableDirection(pose, safe, o.self.speed_m_s, hard);
    TurnToward(pose, TiltOffBounds(direction, safe, planes_, hard), command);
  }
  const Vec3 turned_heading = TurnedHeading(pose, heading, command, dt_s_);
  command.speed_m_s =
      SpeedAlong(turned_heading, o.self.speed_m_s, Dot(safe, turned_heading), hard);
  HoldHeadingIfTurnBreaksHard(o, heading, turned_heading, hard, command);
  return command;
}

double Avoidance::HardViolation(const Vec3& heading, double speed_now_m_s, size_t hard) const {
  const auto [lo, hi] = ReachableSpeeds(profile_, dt_s_, speed_now_m_s);
  const double s = LeastViolation(heading, 0, hard, lo, hi, lo);
  double worst = 0.0;
  for (size_t k = 0; k < hard; ++k) {
    worst = std::max(worst, Dot(planes_[k].normal, planes_[k].point) - kPlaneTolerance_m_s -
                                s * Dot(planes_[k].normal, heading));
  }
  return worst;
}

void Avoidance::HoldHeadingIfTurnBreaksHard(const Observation& o, const Vec3& heading,
                                            const Vec3& turned, size_t hard,
                                            Command& command) const {
  // a turn the speed cannot follow is not taken: a turn toward a wall (or a vehicle within the
  // keep-out distance) sweeps the heading's part toward it up faster than braking takes the
  // speed off, so the turned heading can break a hard plane at every speed the tick reaches
  // (a safe aim along a wall reached by turning through it). Then, if the present heading
  // breaks them less, the heading is held and the vehicle brakes along it, until it is slow
  // enough to turn. Only while it moves: at a standstill a turn adds no speed toward anything,
  // and a vehicle at rest a safety distance from another, whose every turn toward its goal
  // broke the parting plane a little more, stood there for a round's timeout
  if (profile_.v_min_m_s > 0.0 || hard == 0) return;
  if (o.self.speed_m_s < kOncomingFloor * profile_.v_max_m_s) return;
  if (command.pitch_rate_rad_s == 0.0 && command.yaw_rate_rad_s == 0.0) return;
  const double broken = HardViolation(turned, o.self.speed_m_s, hard);
  if (broken <= 0.0) return;
  if (HardViolation(heading, o.self.speed_m_s, hard) >= broken) return;
  command.pitch_rate_rad_s = 0.0;
  command.yaw_rate_rad_s = 0.0;
  command.speed_m_s = SpeedAlong(heading, o.self.speed_m_s, 0.0, hard);
}

}  // namespace swarm3d::controllers
