#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace swarm3d::render {

namespace {

using engine::kPi;
constexpr double kDegToRad = kPi / 180.0;
// the default view: from the front-left, looking slightly down
constexpr double kAzimuthDeg = -60.0;
constexpr double kElevationDeg = 24.0;

Vec3 ViewDirection(double azimuth_deg) {
  const double az = azimuth_deg * kDegToRad;
  const double el = kElevationDeg * kDegToRad;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

// the distance from the box centre at which every corner of the box projects inside the
// frame with a margin: for a corner at (x, y) across and z toward the camera in view space,
// |x| / (d − z) ≤ tan(half fov x)·fill, and likewise for y
double FitDistance(const engine::Box& box, double azimuth_deg, double aspect, double fov_y_deg) {
  constexpr double kFill = 0.86;
  const Vec3 back = ViewDirection(azimuth_deg);
  const Vec3 right = engine::Normalized(engine::Cross(-back, Vec3{0, 0, 1}));
  const Vec3 up = engine::Cross(right, -back);
  const double tan_y = std::tan(0.5 * fov_y_deg * kDegToRad) * kFill;
  const double tan_x = tan_y * aspect;
  const Vec3 c = box.Center();
  double distance_m = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner{(k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y,
                      (k & 4) ? box.max.z : box.min.z};
    const Vec3 r = corner - c;
    const double toward = engine::Dot(r, back);
    distance_m = std::max(distance_m, toward + std::abs(engine::Dot(r, right)) / tan_x);
    distance_m = std::max(distance_m, toward + std::abs(engine::Dot(r, up)) / tan_y);
  }
  return distance_m;
}

Camera LookFrom(const Vec3& centre_m, double distance_m, double radius_m, double azimuth_deg) {
  Camera camera;
  camera.target_m = centre_m;
  camera.eye_m = centre_m + ViewDirection(azimuth_deg) * distance_m;
  camera.near_m = std::max(1e-3, 0.5 * (distance_m - radius_m));
  camera.far_m = distance_m + 2.0 * radius_m;
  return camera;
}

// frames a box seen from azimuth_deg; orbiting views use the widest fit over a turn, so the
// camera does not zoom in and out as it circles
Camera AroundBox(const engine::Box& box, double azimuth_deg, double aspect, bool orbit) {
  const double fov_y_deg = Camera{}.fov_y_deg;
  double distance_m = FitDistance(box, azimuth_deg, aspect, fov_y_deg);
  if (orbit) {
    for (int k = 0; k < 36; ++k) {
      distance_m = std::max(distance_m, FitDistance(box, 10.0 * k, aspect, fov_y_deg));
    }
  }
  return LookFrom(box.Center(), distance_m, 0.5 * engine::Norm(box.Size()), azimuth_deg);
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
  v(0, 0) = s.x; v(0, 1) = s.y; v(0, 2) = s.z; v(0, 3) = -engine::Dot(s, camera.eye_m);
  v(1, 0) = u.x; v(1, 1) = u.y; v(1, 2) = u.z; v(1, 3) = -engine::Dot(u, camera.eye_m);
  v(2, 0) = -f.x; v(2, 1) = -f.y; v(2, 2) = -f.z; v(2, 3) = engine::Dot(f, camera.eye_m);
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
  const Mat4 vp = ProjectionMatrix(camera, static_cast<double>(width) / height) *
                  ViewMatrix(camera);
  const double clip[4] = {
      vp(0, 0) * p_m.x + vp(0, 1) * p_m.y + vp(0, 2) * p_m.z + vp(0, 3),
      vp(1, 0) * p_m.x + vp(1, 1) * p_m.y + vp(1, 2) * p_m.z + vp(1, 3),
      vp(2, 0) * p_m.x + vp(2, 1) * p_m.y + vp(2, 2) * p_m.z + vp(2, 3),
      vp(3, 0) * p_m.x + vp(3, 1) * p_m.y + vp(3, 2) * p_m.z + vp(3, 3)};
  if (clip[3] <= 1e-12) return false;
  x_px = (clip[0] / clip[3] * 0.5 + 0.5) * width;
  y_px = (0.5 - clip[1] / clip[3] * 0.5) * height;
  return true;
}

Camera FrameCamera(const RenderSpec& spec, const engine::Snapshot& snapshot) {
  const double aspect = static_cast<double>(spec.width) / spec.height;
  const engine::Box& region = snapshot.region;
  switch (spec.camera) {
    case RenderSpec::Camera::kFixed:
      return AroundBox(region, kAzimuthDeg, aspect, false);
    case RenderSpec::Camera::kOrbit:
      return AroundBox(region, kAzimuthDeg + spec.orbit_deg_per_s * snapshot.time_s, aspect, true);
    case RenderSpec::Camera::kFollow:
      break;
  }
  // follow: centre of the live vehicles, framing their spread plus the sensing radius (never
  // tighter than a fifth of the region, so a rendezvous does not zoom in without bound)
  Vec3 centre_m;
  int live = 0;
  for (const auto& v : snapshot.vehicles) {
    if (!v.alive) continue;
    centre_m += v.pose.position_m;
    ++live;
  }
  if (live == 0) return AroundBox(region, kAzimuthDeg, aspect, false);
  centre_m = centre_m / live;
  double spread_m = 0.0;
  for (const auto& v : snapshot.vehicles) {
    if (v.alive) spread_m = std::max(spread_m, engine::Distance(v.pose.position_m, centre_m));
  }
  const double half_m = std::max(spread_m + snapshot.sensing_range_m,
                                 0.1 * engine::Norm(region.Size()));
  const engine::Box around{centre_m - Vec3{half_m, half_m, half_m},
                           centre_m + Vec3{half_m, half_m, half_m}};
  return AroundBox(around, kAzimuthDeg, aspect, false);
}

}  // namespace swarm3d::render
