// The camera's projection against closed-form pinhole maths, and the automatic framing.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace swarm3d::render {
namespace {

TEST(CameraTest, ProjectionMatchesAPinholeLookingDown) {
  Camera camera;
  camera.eye_m = {1, 2, 50};
  camera.target_m = {1, 2, 0};
  camera.up = {0, 1, 0};
  const double f = 1.0 / std::tan(20.0 * 3.14159265358979323846 / 180.0);
  for (const Vec3 p : {Vec3{1, 2, 0}, Vec3{4, -3, 10}, Vec3{-6, 7, 20}}) {
    double x = 0, y = 0;
    ASSERT_TRUE(ProjectToPixel(camera, 200, 100, p, x, y));
    const double depth = 50.0 - p.z;
    EXPECT_NEAR(x, 100.0 + (p.x - 1.0) * f / depth * 50.0, 1e-9);
    EXPECT_NEAR(y, 50.0 - (p.y - 2.0) * f / depth * 50.0, 1e-9);
  }
  double x = 0, y = 0;
  EXPECT_FALSE(ProjectToPixel(camera, 200, 100, {1, 2, 60}, x, y));
}

TEST(CameraTest, FixedAndOrbitFrameEveryCornerOfTheRegion) {
  engine::Snapshot snapshot;
  snapshot.region = {{-20, 0, 0}, {180, 60, 40}};
  RenderSpec spec;
  for (auto kind : {RenderSpec::Camera::kFixed, RenderSpec::Camera::kOrbit}) {
    spec.camera = kind;
    for (double t_s : {0.0, 37.0, 101.0}) {
      snapshot.time_s = t_s;
      const Camera camera = FrameCamera(spec, snapshot);
      double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
      for (int k = 0; k < 8; ++k) {
        const engine::Box& b = snapshot.region;
        const Vec3 corner{(k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y,
                          (k & 4) ? b.max.z : b.min.z};
        double x = 0, y = 0;
        ASSERT_TRUE(ProjectToPixel(camera, spec.width, spec.height, corner, x, y));
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
      }
      EXPECT_GE(min_x, 0.0);
      EXPECT_LE(max_x, spec.width);
      EXPECT_GE(min_y, 0.0);
      EXPECT_LE(max_y, spec.height);
      // and fills a good part of the frame
      EXPECT_GT(std::max((max_x - min_x) / spec.width, (max_y - min_y) / spec.height), 0.5);
    }
  }
}

TEST(CameraTest, OrbitTurnsWithSimulatedTime) {
  engine::Snapshot snapshot;
  snapshot.region = {{0, 0, 0}, {100, 100, 100}};
  RenderSpec spec;
  spec.camera = RenderSpec::Camera::kOrbit;
  spec.orbit_deg_per_s = 3.0;
  const Camera a = FrameCamera(spec, snapshot);
  snapshot.time_s = 30.0;  // 90 degrees later
  const Camera b = FrameCamera(spec, snapshot);
  const Vec3 da = a.eye_m - a.target_m, db = b.eye_m - b.target_m;
  EXPECT_NEAR(engine::Norm(da), engine::Norm(db), 1e-9);
  const double cos_turn =
      (da.x * db.x + da.y * db.y) / (std::hypot(da.x, da.y) * std::hypot(db.x, db.y));
  EXPECT_NEAR(cos_turn, 0.0, 1e-9);
  EXPECT_GT(da.x * db.y - da.y * db.x, 0.0);  // counter-clockwise seen from above
}

TEST(CameraTest, FollowCentresTheLiveVehicles) {
  engine::Snapshot snapshot;
  snapshot.region = {{0, 0, 0}, {100, 100, 100}};
  snapshot.vehicles.resize(3);
  snapshot.vehicles[0].pose.position_m = {10, 20, 30};
  snapshot.vehicles[1].pose.position_m = {20, 30, 40};
  snapshot.vehicles[2].pose.position_m = {90, 90, 90};
  snapshot.vehicles[2].alive = false;
  RenderSpec spec;
  spec.camera = RenderSpec::Camera::kFollow;
  const Camera camera = FrameCamera(spec, snapshot);
  EXPECT_NEAR(camera.target_m.x, 15.0, 1e-9);
  EXPECT_NEAR(camera.target_m.y, 25.0, 1e-9);
  EXPECT_NEAR(camera.target_m.z, 35.0, 1e-9);
}

TEST(CameraTest, FollowLooksAlongTheTravelAndMovesSmoothly) {
  // a 20 m tetrahedron flying north at 8 m/s through a 2 km region, a frame every 0.5 s
  engine::Snapshot snapshot;
  snapshot.region = {{-1000, -1000, -300}, {1000, 1000, 300}};
  const Vec3 offsets[4] = {{0, 0, 0}, {20, 0, 0}, {10, 17.3, 0}, {10, 5.8, 16.3}};
  snapshot.vehicles.resize(4);
  RenderSpec spec;
  spec.camera = RenderSpec::Camera::kFollow;
  CameraRig rig(spec);
  Camera previous;
  Vec3 previous_offset;
  for (int frame = 0; frame < 60; ++frame) {
    snapshot.time_s = 0.5 * frame;
    const Vec3 centre{0, -200 + 8.0 * snapshot.time_s, 0};
    for (int i = 0; i < 4; ++i) {
      auto& v = snapshot.vehicles[static_cast<size_t>(i)];
      v.pose.position_m = centre + offsets[i];
      v.pose.yaw_rad = 0.5 * engine::kPi;
      v.speed_m_s = 8.0;
    }
    const Camera camera = rig.Next(snapshot, {});
    SCOPED_TRACE("frame " + std::to_string(frame));
    double lo_y = 1e9, hi_y = -1e9;
    for (const auto& v : snapshot.vehicles) {
      double x = 0, y = 0;
      ASSERT_TRUE(ProjectToPixel(camera, spec.width, spec.height, v.pose.position_m, x, y));
      EXPECT_GT(x, 0.0);
      EXPECT_LT(x, spec.width);
      lo_y = std::min(lo_y, y);
      hi_y = std::max(hi_y, y);
    }
    EXPECT_GT(lo_y, 0.0);
    EXPECT_LT(hi_y, spec.height);
    EXPECT_GT((hi_y - lo_y) / spec.height, 1.0 / 3.0);
    // the camera looks into the swarm, and is led by its velocity: once the heading has
    // settled its aim keeps a fixed place in a steady swarm (no lag that grows)
    const Vec3 offset = camera.target_m - centre;
    EXPECT_LT(engine::Norm(offset - Vec3{10, 8.65, 8.15}), 12.0);
    if (frame > 30) EXPECT_LT(engine::Distance(offset, previous_offset), 0.2);
    previous_offset = offset;
    if (frame > 0) {
      EXPECT_LT(engine::Distance(camera.eye_m, previous.eye_m), 0.5 * 8.0 + 15.0);
    }
    previous = camera;
  }
  // once the heading has settled, the way ahead lies to the right of the frame and into it
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  ASSERT_TRUE(ProjectToPixel(previous, spec.width, spec.height, previous.target_m, x0, y0));
  ASSERT_TRUE(ProjectToPixel(previous, spec.width, spec.height, previous.target_m + Vec3{0, 10, 0},
                             x1, y1));
  EXPECT_GT(x1 - x0, 20.0);
  EXPECT_LT(y1, y0);
  EXPECT_GT(previous.marker_m, 0.0);
}

TEST(CameraTest, ClipPlanesHoldTheRegionFromInsideAndOutside) {
  const engine::Box region{{0, 0, 0}, {100, 50, 20}};
  for (const Vec3 eye : {Vec3{1, 1, 19}, Vec3{-300, -200, 120}}) {
    Camera camera;
    camera.eye_m = eye;
    camera.target_m = {50, 25, 10};
    FitClipPlanes(camera, region, {}, 0.0);
    const Vec3 forward = engine::Normalized(camera.target_m - camera.eye_m);
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner{(k & 1) ? 100.0 : 0.0, (k & 2) ? 50.0 : 0.0, (k & 4) ? 20.0 : 0.0};
      const double depth = engine::Dot(corner - eye, forward);
      EXPECT_LT(depth, camera.far_m);
      if (eye.x < 0) EXPECT_GT(depth, camera.near_m);
    }
    EXPECT_GT(camera.near_m, 0.0);
    EXPECT_LE(camera.near_m, eye.x < 0 ? 1e9 : 1e-3 * camera.far_m + 1e-3);
  }
}

}  // namespace
}  // namespace swarm3d::render
