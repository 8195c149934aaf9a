// The frames of real runs, seen through the camera the recorder uses: the follow camera keeps
// every formation scenario's vehicles large (at least a third of the frame's height) and inside
// every frame and moves smoothly, and a formation scenario's default camera
// is the follow camera. Frames repeat byte for byte for a scenario and seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/world.h"
#include "render/camera.h"
#include "scenarios/loader.h"
#include "scenarios/runner.h"
#include "tests/scenarios/test_dir.h"

namespace swarm3d::scenarios {
namespace {

std::string ScenarioPath(const std::string& name) {
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  return std::string(root ? root : ".") + "/scenarios/" + name + ".yaml";
}

class FollowFramesTest : public ::testing::TestWithParam<const char*> {};

TEST_P(FollowFramesTest, KeepsTheFormingSwarmLargeAndInsideEveryFrame) {
  Warnings warnings;
  const Scenario scenario = LoadScenarioFile(ScenarioPath(GetParam()), {}, &warnings);
  ASSERT_EQ(scenario.render.camera, render::RenderSpec::Camera::kFollow);  // the default
  const render::RenderSpec& spec = scenario.render;
  RunOptions options;
  options.allow_frames = false;
  ScenarioRun run(scenario, options);
  render::CameraRig rig(spec);
  const double every_s = spec.every_seconds > 0 ? spec.every_seconds : 0.5;
  double next_frame_s = 0.0;
  int frames = 0;
  double min_height_share = 1.0;
  int small_frames = 0;  // where the vehicles span less than a third of the frame's height
  render::Camera previous;
  do {
    const engine::Snapshot& snapshot = run.world().snapshot();
    if (snapshot.time_s + 1e-9 < next_frame_s) continue;
    next_frame_s += every_s;
    const render::Camera camera = rig.Next(snapshot, run.algorithm().Draw(snapshot));
    double lo_x = 1e18, hi_x = -1e18, lo_y = 1e18, hi_y = -1e18;
    for (const auto& v : snapshot.vehicles) {
      double x = 0, y = 0;
      ASSERT_TRUE(render::ProjectToPixel(camera, spec.width, spec.height, v.pose.position_m, x, y));
      lo_x = std::min(lo_x, x);
      hi_x = std::max(hi_x, x);
      lo_y = std::min(lo_y, y);
      hi_y = std::max(hi_y, y);
    }
    SCOPED_TRACE("frame at t = " + std::to_string(snapshot.time_s) + " s");
    // inside the frame, and at least a third of its height
    EXPECT_GE(lo_x, 0.0);
    EXPECT_LE(hi_x, spec.width);
    EXPECT_GE(lo_y, 0.0);
    EXPECT_LE(hi_y, spec.height);
    const double height_share = (hi_y - lo_y) / spec.height;
    min_height_share = std::min(min_height_share, height_share);
    small_frames += height_share < 1.0 / 3.0 ? 1 : 0;
    // smooth: between frames half a second apart the view turns and zooms only a little
    if (frames > 0) {
      const engine::Vec3 a = previous.eye_m - previous.target_m;
      const engine::Vec3 b = camera.eye_m - camera.target_m;
      const double turn_rad =
          std::acos(std::clamp(engine::Dot(a, b) / (engine::Norm(a) * engine::Norm(b)), -1.0, 1.0));
      EXPECT_LT(turn_rad, 0.2);
      EXPECT_LT(std::abs(engine::Norm(b) / engine::Norm(a) - 1.0), 0.25);
    }
    previous = camera;
    ++frames;
  } while (!run.Tick());
  // every formation spans at least a third of the height in every frame
  EXPECT_GT(frames, 20);
  EXPECT_EQ(small_frames, 0);
  EXPECT_GE(min_height_share, 1.0 / 3.0);
  RecordProperty("min_height_share", std::to_string(min_height_share));
}

INSTANTIATE_TEST_SUITE_P(Formations, FollowFramesTest,
                         ::testing::Values("formation_tetrahedron_4", "formation_3d_5",
                                           "formation_anonymous_5", "formation_anonymous_6",
                                           "formation_edge_6", "formation_random_6"));

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(FramesTest, FramesAreBitIdenticalForAScenarioAndSeedWhateverTheThreads) {
  // the follow camera keeps state from frame to frame; the frames still repeat byte for byte
  Warnings warnings;
  const Scenario scenario = LoadScenarioFile(
      ScenarioPath("formation_tetrahedron_4"),
      {"render.enabled=true", "render.size=[320, 180]", "stop.max_seconds=4"}, &warnings);
  const auto root = test_support::FreshTestDir("swarm3d_frames_identical_");
  std::vector<std::filesystem::path> dirs;
  std::vector<RunResult> results;
  for (unsigned threads : {1u, 2u, 1u}) {
    RunOptions options;
    options.frames_dir = (root / std::to_string(dirs.size())).string();
    options.threads = threads;
    options.measured_threads = false;  // every tick on all of them
    results.push_back(RunScenario(scenario, options));
    EXPECT_GT(results.back().frames_written, 5);
    EXPECT_EQ(results.back().frames_written, results.front().frames_written);
    EXPECT_EQ(results.back().state_hash, results.front().state_hash);
    dirs.emplace_back(options.frames_dir);
  }
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dirs[0])) {
    const std::string first = ReadBytes(entry.path());
    ASSERT_FALSE(first.empty());
    for (size_t k = 1; k < dirs.size(); ++k) {
      EXPECT_EQ(ReadBytes(dirs[k] / entry.path().filename()), first)
          << entry.path().filename() << " differs in run " << k;
    }
    ++compared;
  }
  EXPECT_EQ(compared, results.front().frames_written);
  std::filesystem::remove_all(root);
}

TEST(FramesTest, OnlyFormationsDefaultToTheFollowCamera) {
  Warnings warnings;
  const Scenario coverage =
      LoadScenarioFile(ScenarioPath("coverage_truncated_octahedron"), {}, &warnings);
  EXPECT_EQ(coverage.render.camera, render::RenderSpec::Camera::kOrbit);
  const Scenario fixed =
      LoadScenarioFile(ScenarioPath("formation_tetrahedron_4"), {"render.camera=fixed"}, &warnings);
  EXPECT_EQ(fixed.render.camera, render::RenderSpec::Camera::kFixed);
}

}  // namespace
}  // namespace swarm3d::scenarios
