// The camera's projection against closed-form pinhole maths, and the automatic framing.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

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
  const double cos_turn = (da.x * db.x + da.y * db.y) /
                          (std::hypot(da.x, da.y) * std::hypot(db.x, db.y));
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

}  // namespace
}  // namespace swarm3d::render
