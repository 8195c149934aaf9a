#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace swarm3d::render {

namespace {

using engine::kPi;
constexpr double kDegToRad = kPi / 180.0;
// the default view: from the front-left, looking slightly down
constexpr double kAzimuthDeg = -60.0;
constexpr double kElevationDeg = 24.0;
// share of the frame (half-extent over half-field) the region fills in fixed and orbit views
constexpr double kRegionFill = 0.86;
// the follow camera: the share its content fills, the share it never leaves, the narrowest
// view (a radius), and where it looks from: 125° round from the direction of travel, so the
// swarm flies away to the right of the frame
constexpr double kFollowFill = 0.75;
constexpr double kFollowKeepIn = 0.92;
constexpr double kFollowMinRadiusM = 6.0;
constexpr double kFollowWidenAtMost = 1.15;
// from higher than a region view, and higher still (up to kFollowTopDeg) the flatter the swarm
// (its height over its width below kFlatBelow), so a swarm spread over a layer still fills the
// frame's height
constexpr double kFollowElevationDeg = 38.0;
constexpr double kFollowTopDeg = 65.0;
constexpr double kFlatBelow = 0.9;
constexpr double kChaseDeg = -125.0;
// a vehicle's drawn half-length in a follow view, as a share of the framed size (a region view
// uses 1.8 % of the region's diagonal): a few vehicles, so they are drawn larger
constexpr double kFollowMarkerShare = 0.03;
// time constants of its lags (simulated seconds) and the speed below which the heading is kept
constexpr double kCentreLagS = 1.0;
constexpr double kZoomLagS = 1.2;
constexpr double kTurnLagS = 6.0;
constexpr double kMaxTurnDegS = 12.0;
constexpr double kMovingMS = 0.5;

Vec3 ViewDirection(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * kDegToRad;
  const double el = elevation_deg * kDegToRad;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

// the distance from centre at which every point (a sphere of pad_m) projects inside fill of
// the frame: for a point at (x, y) across and z toward the camera in view space,
// (|x| + pad) / (d − z) ≤ tan(half fov x)·fill, and likewise for y
double FitDistance(std::span<const Vec3> points, const Vec3& centre, double pad_m,
                   double azimuth_deg, double elevation_deg, double aspect, double fov_y_deg,
                   double fill) {
  const Vec3 back = ViewDirection(azimuth_deg, elevation_deg);
  const Vec3 right = engine::Normalized(engine::Cross(-back, Vec3{0, 0, 1}));
  const Vec3 up = engine::Cross(right, -back);
  const double tan_y = std::tan(0.5 * fov_y_deg * kDegToRad) * fill;
  const double tan_x = tan_y * aspect;
  double distance_m = 0.0;
  for (const Vec3& p : points) {
    const Vec3 r = p - centre;
    const double toward = engine::Dot(r, back) + pad_m;
    distance_m = std::max(distance_m, toward + (std::abs(engine::Dot(r, right)) + pad_m) / tan_x);
    distance_m = std::max(distance_m, toward + (std::abs(engine::Dot(r, up)) + pad_m) / tan_y);
  }
  return distance_m;
}

std::array<Vec3, 8> Corners(const engine::Box& box) {
  std::array<Vec3, 8> corners;
  for (int k = 0; k < 8; ++k) {
    corners[static_cast<size_t>(k)] = {(k & 1) ? box.max.x : box.min.x,
                                       (k & 2) ? box.max.y : box.min.y,
                                       (k & 4) ? box.max.z : box.min.z};
  }
  return corners;
}

Camera LookFrom(const Vec3& centre_m, double distance_m, double azimuth_deg, double elevation_deg) {
  Camera camera;
  camera.target_m = centre_m;
  camera.eye_m = centre_m + ViewDirection(azimuth_deg, elevation_deg) * distance_m;
  return camera;
}

// frames the region seen from azimuth_deg; orbiting views use the widest fit over a turn, so the
// camera does not zoom in and out as it circles
Camera AroundRegion(const engine::Box& box, double azimuth_deg, double aspect, bool orbit) {
  const double fov_y_deg = Camera{}.fov_y_deg;
  const std::array<Vec3, 8> corners = Corners(box);
  const Vec3 c = box.Center();
  double distance_m =
      FitDistance(corners, c, 0.0, azimuth_deg, kElevationDeg, aspect, fov_y_deg, kRegionFill);
  if (orbit) {
    for (int k = 0; k < 36; ++k) {
      distance_m = std::max(distance_m, FitDistance(corners, c, 0.0, 10.0 * k, kElevationDeg,
                                                    aspect, fov_y_deg, kRegionFill));
    }
  }
  return LookFrom(c, distance_m, azimuth_deg, kElevationDeg);
}

// a first-order lag's step: the share of the way to its target covered in dt_s
double LagStep(double dt_s, double lag_s) { return 1.0 - std::exp(-std::max(0.0, dt_s) / lag_s); }

// a − b as an angle in (−180°, 180°]
double AngleDiffDeg(double a_deg, double b_deg) {
  double d = std::fmod(a_deg - b_deg, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

}  // namespace

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += a(i, k) * b(k, j);
      r(i, j) = s;
    }
  }
  return r;
}

Mat4 ViewMatrix(const Camera& camera) {
  const Vec3 f = engine::Normalized(camera.target_m - camera.eye_m);
  const Vec3 s = engine::Normalized(engine::Cross(f, camera.up));
  const Vec3 u = engine::Cross(s, f);
  Mat4 v;
  v(0, 0) = s.x;
  v(0, 1) = s.y;
  v(0, 2) = s.z;
  v(0, 3) = -engine::Dot(s, camera.eye_m);
  v(1, 0) = u.x;
  v(1, 1) = u.y;
  v(1, 2) = u.z;
  v(1, 3) = -engine::Dot(u, camera.eye_m);
  v(2, 0) = -f.x;
  v(2, 1) = -f.y;
  v(2, 2) = -f.z;
  v(2, 3) = engine::Dot(f, camera.eye_m);
  v(3, 3) = 1.0;
  return v;
}

Mat4 ProjectionMatrix(const Camera& camera, double aspect) {
  const double t = 1.0 / std::tan(0.5 * camera.fov_y_deg * kDegToRad);
  const double n = camera.near_m;
  const double f = camera.far_m;
  Mat4 p;
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2.0 * f * n / (n - f);
  p(3, 2) = -1.0;
  return p;
}

bool ProjectToPixel(const Camera& camera, int width, int height, const Vec3& p_m, double& x_px,
                    double& y_px) {
  const Mat4 vp =
      ProjectionMatrix(camera, static_cast<double>(width) / height) * ViewMatrix(camera);
  const double clip[4] = {vp(0, 0) * p_m.x + vp(0, 1) * p_m.y + vp(0, 2) * p_m.z + vp(0, 3),
                          vp(1, 0) * p_m.x + vp(1, 1) * p_m.y + vp(1, 2) * p_m.z + vp(1, 3),
                          vp(2, 0) * p_m.x + vp(2, 1) * p_m.y + vp(2, 2) * p_m.z + vp(2, 3),
                          vp(3, 0) * p_m.x + vp(3, 1) * p_m.y + vp(3, 2) * p_m.z + vp(3, 3)};
  if (clip[3] <= 1e-12) return false;
  x_px = (clip[0] / clip[3] * 0.5 + 0.5) * width;
  y_px = (0.5 - clip[1] / clip[3] * 0.5) * height;
  return true;
}

void FitClipPlanes(Camera& camera, const engine::Box& region, std::span<const Vec3> points,
                   double pad_m) {
  const Vec3 forward = engine::Normalized(camera.target_m - camera.eye_m);
  double nearest_m = std::numeric_limits<double>::infinity();
  double farthest_m = 0.0;
  for (const Vec3& corner : Corners(region)) {
    const double depth = engine::Dot(corner - camera.eye_m, forward);
    nearest_m = std::min(nearest_m, depth);
    farthest_m = std::max(farthest_m, depth);
  }
  for (const Vec3& p : points) {
    const double depth = engine::Dot(p - camera.eye_m, forward);
    nearest_m = std::min(nearest_m, depth - pad_m);
    farthest_m = std::max(farthest_m, depth + pad_m);
  }
  camera.far_m = std::max(1.0, 1.02 * farthest_m + 0.1);
  camera.near_m = std::max({0.5 * nearest_m, 1e-4 * camera.far_m, 1e-3});
}

Camera CameraRig::Next(const engine::Snapshot& snapshot, const engine::Overlay& overlay) {
  const double aspect = static_cast<double>(spec_.width) / spec_.height;
  const engine::Box& region = snapshot.region;
  Camera camera;
  switch (spec_.camera) {
    case RenderSpec::Camera::kFixed:
      camera = AroundRegion(region, kAzimuthDeg, aspect, false);
      break;
    case RenderSpec::Camera::kOrbit:
      camera =
          AroundRegion(region, kAzimuthDeg + spec_.orbit_deg_per_s * snapshot.time_s, aspect, true);
      break;
    case RenderSpec::Camera::kFollow:
      camera = Follow(snapshot, overlay);
      break;
  }
  // the sensing spheres are the widest things drawn about a vehicle
  std::vector<Vec3> points;
  points.reserve(snapshot.vehicles.size());
  for (const auto& v : snapshot.vehicles) points.push_back(v.pose.position_m);
  FitClipPlanes(camera, region, points, snapshot.sensing_range_m + 1.0);
  return camera;
}

Camera CameraRig::Follow(const engine::Snapshot& snapshot, const engine::Overlay& overlay) {
  const double aspect = static_cast<double>(spec_.width) / spec_.height;
  const double fov_y_deg = Camera{}.fov_y_deg;
  // what is followed: the live vehicles, and the points that say where they are going
  std::vector<Vec3> points;
  Vec3 velocity_m_s;
  for (const auto& v : snapshot.vehicles) {
    if (!v.alive) continue;
    points.push_back(v.pose.position_m);
    velocity_m_s += engine::Centreline(v.pose) * v.speed_m_s;
  }
  const size_t live = points.size();
  if (live == 0) {
    started_ = false;
    return AroundRegion(snapshot.region, kAzimuthDeg, aspect, false);
  }
  velocity_m_s = velocity_m_s / static_cast<double>(live);
  for (const auto& p : overlay.points) {
    using Style = engine::OverlayPoint::Style;
    if (p.style == Style::kSlot || p.style == Style::kFictitious || p.style == Style::kGoal) {
      points.push_back(p.position_m);
    }
  }
  // aimed at the middle of the vehicles (slots far ahead would push them to one side)
  Vec3 lo = points.front(), hi = points.front();
  for (size_t i = 0; i < live; ++i) {
    const Vec3& p = points[i];
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 box_mid_m = 0.5 * (lo + hi);

  // the lags: each moves its share of the way in the simulated time since the last frame (a
  // snapshot from before the last frame starts the camera afresh)
  if (started_ && snapshot.time_s < time_s_) started_ = false;
  const bool first = !started_;
  const double dt_s = first ? 0.0 : snapshot.time_s - time_s_;
  const double centre_step = first ? 1.0 : LagStep(dt_s, kCentreLagS);
  const double zoom_step = first ? 1.0 : LagStep(dt_s, kZoomLagS);
  const double turn_step = first ? 1.0 : LagStep(dt_s, kTurnLagS);
  if (first) azimuth_deg_ = kAzimuthDeg;
  const double width_m = std::hypot(hi.x - lo.x, hi.y - lo.y);
  const double flatness = width_m > 1e-9 ? (hi.z - lo.z) / width_m : 1.0;
  const double wanted_deg =
      kFollowElevationDeg +
      (kFollowTopDeg - kFollowElevationDeg) * std::clamp(1.0 - flatness / kFlatBelow, 0.0, 1.0);
  elevation_deg_ = first ? wanted_deg : elevation_deg_ + (wanted_deg - elevation_deg_) * zoom_step;
  const double speed_xy = std::hypot(velocity_m_s.x, velocity_m_s.y);
  if (speed_xy > kMovingMS) {
    const double travel_deg = std::atan2(velocity_m_s.y, velocity_m_s.x) / kDegToRad;
    const double turn_deg = turn_step * AngleDiffDeg(travel_deg + kChaseDeg, azimuth_deg_);
    const double most_deg = first ? 180.0 : kMaxTurnDegS * dt_s;
    azimuth_deg_ += std::clamp(turn_deg, -most_deg, most_deg);
  }
  // centred as the view sees the vehicles: the middle of their extent across and up the view
  // (the box's middle alone can leave them to one side, and then they fill less of the frame)
  const Vec3 back = ViewDirection(azimuth_deg_, elevation_deg_);
  const Vec3 right = engine::Normalized(engine::Cross(-back, Vec3{0, 0, 1}));
  const Vec3 up = engine::Cross(right, -back);
  double r_lo = 0.0, r_hi = 0.0, u_lo = 0.0, u_hi = 0.0;
  for (size_t i = 0; i < live; ++i) {
    const Vec3 d = points[i] - box_mid_m;
    const double r = engine::Dot(d, right), u = engine::Dot(d, up);
    r_lo = i == 0 ? r : std::min(r_lo, r);
    r_hi = i == 0 ? r : std::max(r_hi, r);
    u_lo = i == 0 ? u : std::min(u_lo, u);
    u_hi = i == 0 ? u : std::max(u_hi, u);
  }
  const Vec3 aim_m = box_mid_m + right * (0.5 * (r_lo + r_hi)) + up * (0.5 * (u_lo + u_hi));
  const Vec3 led_m = first ? aim_m : centre_m_ + velocity_m_s * dt_s;
  centre_m_ = led_m + (aim_m - led_m) * centre_step;

  // zoom toward the framing share, but never so close that anything leaves the frame
  const double floor_m = kFollowMinRadiusM / (std::tan(0.5 * fov_y_deg * kDegToRad) * kFollowFill);
  // (slots and fictitious targets far ahead of vehicles still turning toward them may widen the
  // view only so far: the vehicles stay the larger part of it)
  const std::span<const Vec3> vehicles(points.data(), live);
  const double vehicles_m = FitDistance(vehicles, centre_m_, 0.0, azimuth_deg_, elevation_deg_,
                                        aspect, fov_y_deg, kFollowFill);
  const double all_m = FitDistance(points, centre_m_, 0.0, azimuth_deg_, elevation_deg_, aspect,
                                   fov_y_deg, kFollowFill);
  const double wanted_m = std::max(floor_m, std::min(all_m, kFollowWidenAtMost * vehicles_m));
  distance_m_ = first ? wanted_m : distance_m_ + (wanted_m - distance_m_) * zoom_step;
  // only the vehicles must stay in the frame: slots swing about while the consensus settles
  distance_m_ =
      std::max(distance_m_, FitDistance(vehicles, centre_m_, 0.0, azimuth_deg_, elevation_deg_,
                                        aspect, fov_y_deg, kFollowKeepIn));
  started_ = true;
  time_s_ = snapshot.time_s;
  // markers scale with the framed size at this zoom, so they grow and shrink smoothly too
  const double framed_m = 2.0 * distance_m_ * std::tan(0.5 * fov_y_deg * kDegToRad) * kFollowFill;
  Camera camera = LookFrom(centre_m_, distance_m_, azimuth_deg_, elevation_deg_);
  camera.marker_m = kFollowMarkerShare * framed_m;
  return camera;
}

Camera FrameCamera(const RenderSpec& spec, const engine::Snapshot& snapshot,
                   const engine::Overlay& overlay) {
  CameraRig rig(spec);
  return rig.Next(snapshot, overlay);
}

}  // namespace swarm3d::render
