#include "engine/vehicle.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/rng.h"

namespace swarm3d::engine {

namespace {
// redraws of one position before min_spacing_m is declared unsatisfiable
constexpr int kMaxPlacementRedraws = 1000;

double Finite(double v) { return std::isfinite(v) ? v : 0.0; }
double ClampAbs(double v, double bound) { return std::clamp(v, -bound, bound); }

// an incremental bucket grid over the placement box, so the spacing check is O(1) per draw
class SpacingGrid {
 public:
  SpacingGrid(const Box& box, double spacing_m, size_t expected)
      : box_(box), spacing_m_(spacing_m) {
    const Vec3 size = box.Size();
    cell_m_ = spacing_m;
    const double max_cells = std::max(64.0, 2.0 * static_cast<double>(expected));
    for (;;) {
      const double cells = (std::floor(size.x / cell_m_) + 1) * (std::floor(size.y / cell_m_) + 1) *
                           (std::floor(size.z / cell_m_) + 1);
      if (cells <= max_cells) break;
      cell_m_ *= std::max(1.01, std::cbrt(cells / max_cells));
    }
    for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int64_t>(std::floor(size[a] / cell_m_)) + 1;
    cells_.resize(static_cast<size_t>(dims_[0] * dims_[1] * dims_[2]));
  }

  bool Free(const Vec3& p) const {
    int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max<int64_t>(0, Coord(p[a] - spacing_m_, a));
      hi[a] = std::min<int64_t>(dims_[a] - 1, Coord(p[a] + spacing_m_, a));
    }
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t x = lo[0]; x <= hi[0]; ++x)
          for (const Vec3& q : cells_[Index(x, y, z)])
            if (SquaredNorm(q - p) < spacing_m_ * spacing_m_) return false;
    return true;
  }

  void Add(const Vec3& p) {
    const int64_t x = std::clamp<int64_t>(Coord(p.x, 0), 0, dims_[0] - 1);
    const int64_t y = std::clamp<int64_t>(Coord(p.y, 1), 0, dims_[1] - 1);
    const int64_t z = std::clamp<int64_t>(Coord(p.z, 2), 0, dims_[2] - 1);
    cells_[Index(x, y, z)].push_back(p);
  }

 private:
  int64_t Coord(double v, int axis) const {
    return static_cast<int64_t>(std::floor((v - box_.min[axis]) / cell_m_));
  }
  size_t Index(int64_t x, int64_t y, int64_t z) const {
    return static_cast<size_t>((z * dims_[1] + y) * dims_[0] + x);
  }
  Box box_;
  double spacing_m_;
  double cell_m_ = 1.0;
  int64_t dims_[3] = {1, 1, 1};
  std::vector<std::vector<Vec3>> cells_;
};

// body orientation and centreline of a heading, from half-angle sines and cosines only:
// q = (cos ψ/2 + k sin ψ/2)(cos θ/2 + j sin θ/2) turns the body x axis onto
// c = Rz(ψ)·Ry(θ)·x̂ (eq. 2, θ positive nose down), with cos θ = ch² − sh², sin θ = 2·sh·ch
struct Heading {
  btQuaternion rotation;
  Vec3 centreline;
};

Heading HeadingOf(double yaw_rad, double pitch_rad) {
  const double sy = std::sin(0.5 * yaw_rad), cy = std::cos(0.5 * yaw_rad);
  const double sp = std::sin(0.5 * pitch_rad), cp = std::cos(0.5 * pitch_rad);
  const double cos_pitch = cp * cp - sp * sp, sin_pitch = 2.0 * sp * cp;
  const double cos_yaw = cy * cy - sy * sy, sin_yaw = 2.0 * sy * cy;
  return {btQuaternion(static_cast<btScalar>(-sy * sp), static_cast<btScalar>(cy * sp),
                       static_cast<btScalar>(sy * cp), static_cast<btScalar>(cy * cp)),
          {cos_pitch * cos_yaw, cos_pitch * sin_yaw, -sin_pitch}};
}
}  // namespace

Command ClampCommand(const VehicleProfile& profile, double speed_now_m_s, double pitch_rad,
                     const Command& cmd, double dt_s) {
  Command out;
  // eq. 5: V_min ≤ v ≤ V_max, then the acceleration bound around the previous speed
  const double dv = profile.a_max_m_s2 * dt_s;
  out.speed_m_s = std::clamp(Finite(cmd.speed_m_s), profile.v_min_m_s, profile.v_max_m_s);
  out.speed_m_s = std::clamp(out.speed_m_s, speed_now_m_s - dv, speed_now_m_s + dv);
  out.pitch_rate_rad_s = ClampAbs(Finite(cmd.pitch_rate_rad_s), profile.q_max_rad_s);
  out.yaw_rate_rad_s = ClampAbs(Finite(cmd.yaw_rate_rad_s), profile.r_max_rad_s);
  // eq. 4: |u| ≤ u_max with |u| = sqrt(q² + cos²θ·r²); scale q and r together
  if (std::isfinite(profile.u_max_rad_s)) {
    const double cp = std::cos(pitch_rad);
    const double u = std::sqrt(out.pitch_rate_rad_s * out.pitch_rate_rad_s +
                               cp * cp * out.yaw_rate_rad_s * out.yaw_rate_rad_s);
    if (u > profile.u_max_rad_s) {
      // a hair under the bound, so rounding in the scaling cannot push |u| over it
      const double s = profile.u_max_rad_s / u * (1.0 - 1e-12);
      out.pitch_rate_rad_s *= s;
      out.yaw_rate_rad_s *= s;
    }
  }
  return out;
}

void AdvanceHeading(const VehicleProfile& profile, const Command& applied, double dt_s,
                    Pose& pose) {
  pose.pitch_rad =
      ClampAbs(pose.pitch_rad + applied.pitch_rate_rad_s * dt_s, profile.pitch_limit_rad);
  // |r·dt| < π for any sane dt, so one step of wrapping suffices; WrapAngle otherwise
  const double yaw = pose.yaw_rad + applied.yaw_rate_rad_s * dt_s;
  pose.yaw_rad = yaw > kPi ? yaw - 2.0 * kPi : (yaw <= -kPi ? yaw + 2.0 * kPi : yaw);
  if (!(pose.yaw_rad > -kPi && pose.yaw_rad <= kPi)) pose.yaw_rad = WrapAngle(yaw);
}

std::vector<Pose> PlaceVehicles(const WorldConfig& config) {
  const PlacementConfig& pc = config.placement;
  const uint32_t n = config.vehicle_count;
  Rng rng(config.seed, config.trial, StreamKind::kPlacement, 0);
  std::vector<Pose> poses(n);

  if (pc.kind == PlacementConfig::Kind::kList) {
    if (pc.positions_m.size() != n) {
      throw std::invalid_argument("placement: the list has " +
                                  std::to_string(pc.positions_m.size()) + " positions for " +
                                  std::to_string(n) + " vehicles");
    }
    for (uint32_t i = 0; i < n; ++i) poses[i].position_m = pc.positions_m[i];
  } else {
    // the placement box clipped to where a sphere of the vehicle's radius fits in the region
    const double r = config.profile.radius_m;
    const Box& region = config.region;
    const Box box{
        {std::max(pc.box.min.x, region.min.x + r), std::max(pc.box.min.y, region.min.y + r),
         std::max(pc.box.min.z, region.min.z + r)},
        {std::min(pc.box.max.x, region.max.x - r), std::min(pc.box.max.y, region.max.y - r),
         std::min(pc.box.max.z, region.max.z - r)}};
    if (!(box.min.x <= box.max.x && box.min.y <= box.max.y && box.min.z <= box.max.z)) {
      throw std::invalid_argument("placement: the box does not meet the region");
    }
    const bool spaced = pc.min_spacing_m > 0.0;
    const bool connected = pc.connected_within_m > 0.0;
    SpacingGrid grid(box, spaced ? pc.min_spacing_m : 1.0, spaced ? n : 0);
    // within connected_within_m of a vehicle placed before i (a linear scan: the option is for
    // the small fleets whose consensus needs a connected start)
    const auto joins = [&](const Vec3& p, uint32_t i) {
      if (!connected || i == 0) return true;
      for (uint32_t j = 0; j < i; ++j) {
        if (Distance(p, poses[j].position_m) <= pc.connected_within_m) return true;
      }
      return false;
    };
    for (uint32_t i = 0; i < n; ++i) {
      Vec3 p = rng.InBox(box);
      for (int redraw = 0; (spaced && !grid.Free(p)) || !joins(p, i); ++redraw) {
        if (redraw == kMaxPlacementRedraws) {
          throw std::invalid_argument(
              "placement: cannot keep min_spacing_m = " + std::to_string(pc.min_spacing_m) +
              (connected ? " within connected_within_m = " + std::to_string(pc.connected_within_m) +
                               " of another"
                         : std::string()) +
              " for vehicle " + std::to_string(i));
        }
        p = rng.InBox(box);
      }
      if (spaced) grid.Add(p);
      poses[i].position_m = p;
    }
  }

  // headings: yaw uniform in (−π, π] or fixed; pitch 0
  const bool listed = pc.kind == PlacementConfig::Kind::kList && pc.headings_rad.size() == n;
  for (uint32_t i = 0; i < n; ++i) {
    const double yaw = listed ? pc.headings_rad[i] : pc.yaw_rad;
    poses[i].yaw_rad = pc.random_heading ? kPi - 2.0 * kPi * rng.Uniform() : WrapAngle(yaw);
    poses[i].pitch_rad = 0.0;
  }
  return poses;
}

Vehicle::Vehicle(const VehicleProfile& profile, btCollisionShape* shape, const Pose& pose,
                 double dt_s)
    : profile_(&profile), applied_speed_m_s_(profile.v_min_m_s) {
  const btScalar mass = static_cast<btScalar>(profile.mass_kg);
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  info.m_friction = 0;
  info.m_restitution = 0;
  info.m_startWorldTransform.setOrigin(btVector3(static_cast<btScalar>(pose.position_m.x),
                                                 static_cast<btScalar>(pose.position_m.y),
                                                 static_cast<btScalar>(pose.position_m.z)));
  oriented_yaw_bits_ = ~std::bit_cast<uint64_t>(pose.yaw_rad);  // differs: Orient computes
  Orient(pose.yaw_rad, pose.pitch_rad);
  info.m_startWorldTransform.setRotation(KeptRotation());
  body_ = std::make_unique<btRigidBody>(info);
  body_->setAngularFactor(0);
  // the heading is set, never integrated: no angular velocity, so no gyroscopic term to compute
  // (Bullet's default flag cost 5 % of a crowded tick for nothing)
  body_->setFlags(body_->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  body_->setActivationState(DISABLE_DEACTIVATION);
  // swept-sphere CCD as a second line of defence against tunnelling through a wall, where a
  // tick's motion (v_max·dt, twice that after a contact's push) can reach its threshold; below,
  // Bullet would predict every body's motion each tick only to find it under the threshold
  const double ccd_threshold_m = 0.5 * profile.radius_m;
  if (2.0 * profile.v_max_m_s * dt_s >= ccd_threshold_m) {
    body_->setCcdMotionThreshold(static_cast<btScalar>(ccd_threshold_m));
    body_->setCcdSweptSphereRadius(static_cast<btScalar>(ccd_threshold_m));
  }
}

Vehicle::~Vehicle() = default;
Vehicle::Vehicle(Vehicle&&) noexcept = default;
Vehicle& Vehicle::operator=(Vehicle&&) noexcept = default;

void Vehicle::Actuate(const Command& cmd, double dt_s, VehicleState& state) {
  const Command applied =
      ClampCommand(*profile_, applied_speed_m_s_, state.pose.pitch_rad, cmd, dt_s);
  applied_speed_m_s_ = applied.speed_m_s;
  AdvanceHeading(*profile_, applied, dt_s, state.pose);
  // orient the body and, eq. 1: ξ' = v·c along the new centreline
  Orient(state.pose.yaw_rad, state.pose.pitch_rad);
  body_->getWorldTransform().setRotation(KeptRotation());
  const Vec3 v = centreline_ * applied.speed_m_s;
  body_->setLinearVelocity(btVector3(static_cast<btScalar>(v.x), static_cast<btScalar>(v.y),
                                     static_cast<btScalar>(v.z)));
}

btQuaternion Vehicle::KeptRotation() const {
  return {static_cast<btScalar>(rotation_[0]), static_cast<btScalar>(rotation_[1]),
          static_cast<btScalar>(rotation_[2]), static_cast<btScalar>(rotation_[3])};
}

void Vehicle::Orient(double yaw_rad, double pitch_rad) {
  const uint64_t yaw_bits = std::bit_cast<uint64_t>(yaw_rad);
  const uint64_t pitch_bits = std::bit_cast<uint64_t>(pitch_rad);
  if (yaw_bits == oriented_yaw_bits_ && pitch_bits == oriented_pitch_bits_) return;
  const Heading h = HeadingOf(yaw_rad, pitch_rad);
  rotation_[0] = h.rotation.x();
  rotation_[1] = h.rotation.y();
  rotation_[2] = h.rotation.z();
  rotation_[3] = h.rotation.w();
  centreline_ = h.centreline;
  oriented_yaw_bits_ = yaw_bits;
  oriented_pitch_bits_ = pitch_bits;
}

void Vehicle::Halt() {
  applied_speed_m_s_ = 0.0;
  body_->setLinearVelocity(btVector3(0, 0, 0));
}

Vec3 Vehicle::BodyPosition() const {
  const btVector3& o = body_->getWorldTransform().getOrigin();
  return {o.x(), o.y(), o.z()};
}

void Vehicle::ReadBack(double dt_s, VehicleState& state) const {
  const Vec3 p = BodyPosition();
  const double step_m = Distance(p, state.pose.position_m);
  state.speed_m_s = step_m / dt_s;
  state.path_length_m += step_m;
  state.pose.position_m = p;
}

}  // namespace swarm3d::engine
