// The frame recorder end to end: numbered PNGs of the scenario's size, written off-thread,
// stale frames cleared, and the text overlay present; the render thread's errors and its stop.
#include "render/frame_recorder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/png_writer.h"

namespace swarm3d::render {
namespace {

engine::Snapshot SmallScene() {
  engine::Snapshot s;
  s.region = {{0, 0, 0}, {20, 20, 10}};
  s.sensing_range_m = 3;
  for (uint32_t i = 0; i < 4; ++i) {
    engine::VehicleState v;
    v.id.value = i;
    v.pose.position_m = {4.0 + 4 * i, 10, 5};
    v.pose.yaw_rad = 0.5 * i;
    s.vehicles.push_back(v);
  }
  s.links = {{0, 1}, {1, 2}};
  s.targets.resize(1);
  s.targets[0].position_m = {10, 4, 3};
  return s;
}

TEST(FrameRecorderTest, WritesNumberedFramesOfTheRequestedSize) {
  const auto dir = std::filesystem::temp_directory_path() / "swarm3d_frames_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "frame_000009.png") << "stale";
  RenderSpec spec;
  spec.width = 200;
  spec.height = 120;
  engine::Snapshot s = SmallScene();
  engine::Overlay overlay;
  overlay.headline = "occupancy 25.0 %";
  overlay.points.push_back({{6, 6, 5}, engine::OverlayPoint::Style::kVacant});
  {
    FrameRecorder recorder(spec, dir.string(), "test scene");
    EXPECT_FALSE(std::filesystem::exists(dir / "frame_000009.png"));
    for (int k = 0; k < 3; ++k) {
      s.round = static_cast<uint64_t>(k);
      s.time_s = k * 0.5;
      s.vehicles[0].pose.position_m.x += 1.0;
      recorder.Capture(s, overlay);
    }
    EXPECT_EQ(recorder.Finish(), 3);
    EXPECT_THROW(recorder.Capture(s, overlay), std::logic_error);
  }
  for (int k = 1; k <= 3; ++k) {
    const Image image = ReadPng((dir / FrameFileName(k)).string());
    EXPECT_EQ(image.width, 200);
    EXPECT_EQ(image.height, 120);
    // the top-left corner holds the title text: some bright pixels there
    int bright = 0;
    for (int y = 0; y < 25; ++y) {
      for (int x = 0; x < 80; ++x) bright += image.Pixel(x, y)[0] > 150 ? 1 : 0;
    }
    EXPECT_GT(bright, 20) << k;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / FrameFileName(4)));
}

TEST(FrameRecorderTest, UncreatableFolderIsAClearError) {
  std::ofstream("/tmp/swarm3d_not_a_dir") << "x";
  RenderSpec spec;
  try {
    FrameRecorder recorder(spec, "/tmp/swarm3d_not_a_dir/frames", "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/swarm3d_not_a_dir/frames"), std::string::npos);
  }
}

TEST(FrameRecorderTest, AContextTheRenderThreadCannotMakeIsTheConstructorsError) {
  const auto dir = std::filesystem::temp_directory_path() / "swarm3d_frames_bad_size_test";
  RenderSpec spec;
  spec.width = 10;  // OSMesa refuses a buffer this tall
  spec.height = 100000;
  EXPECT_THROW(FrameRecorder(spec, dir.string(), "x"), std::runtime_error);
}

TEST(FrameRecorderTest, ARecorderDroppedBeforeFinishStopsAndKeepsOnlyWholeFrames) {
  const auto dir = std::filesystem::temp_directory_path() / "swarm3d_frames_dropped_test";
  std::filesystem::remove_all(dir);
  RenderSpec spec;
  spec.width = 160;
  spec.height = 90;
  const engine::Snapshot s = SmallScene();
  {
    FrameRecorder recorder(spec, dir.string(), "dropped");
    for (int k = 0; k < 6; ++k) recorder.Capture(s, {});
  }  // no Finish: the queued frames are dropped, the threads joined
  // whatever was written is a whole frame, numbered from 1 without gaps
  int written = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++written;
  }
  for (int k = 1; k <= written; ++k) {
    EXPECT_EQ(ReadPng((dir / FrameFileName(k)).string()).width, 160) << k;
  }
  EXPECT_LE(written, 6);
}

}  // namespace
}  // namespace swarm3d::render
