// The --video encoder: a clear message without ffmpeg, and ffmpeg run with the frame pattern.
#include "render/video.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace swarm3d::render {
namespace {

class VideoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test and process: ctest runs these tests in parallel
    dir_ = std::filesystem::temp_directory_path() /
           ("swarm3d_video_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "bin");
    const char* path = std::getenv("PATH");
    old_path_ = path == nullptr ? "" : path;
    setenv("PATH", (dir_ / "bin").c_str(), 1);
  }
  void TearDown() override {
    setenv("PATH", old_path_.c_str(), 1);
    std::filesystem::remove_all(dir_);
  }

  std::filesystem::path dir_;
  std::string old_path_;
};

TEST_F(VideoTest, WithoutFfmpegGivesAClearMessage) {
  EXPECT_EQ(FindFfmpeg(), "");
  std::string message;
  EXPECT_FALSE(EncodeVideo("/tmp/frames", "/tmp/run.mp4", 30, message));
  EXPECT_NE(message.find("ffmpeg is not installed"), std::string::npos) << message;
  EXPECT_NE(message.find("/tmp/frames/frame_%06d.png"), std::string::npos) << message;
}

TEST_F(VideoTest, RunsFfmpegWithTheFramePattern) {
  // a stand-in ffmpeg that records its arguments and writes the output file (its last one)
  const auto fake = dir_ / "bin" / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\necho \"$@\" > " << (dir_ / "args.txt").string()
                      << "\nfor last; do :; done\necho video > \"$last\"\n";
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  ASSERT_EQ(FindFfmpeg(), fake.string());
  std::string message;
  const std::string out = (dir_ / "run.mp4").string();
  EXPECT_TRUE(EncodeVideo("/x/frames", out, 24, message)) << message;
  EXPECT_TRUE(std::filesystem::exists(out));
  std::ifstream args(dir_ / "args.txt");
  std::string line;
  std::getline(args, line);
  EXPECT_NE(line.find("-framerate 24 -i /x/frames/frame_%06d.png"), std::string::npos) << line;
}

TEST_F(VideoTest, FailingFfmpegIsReportedNotThrown) {
  const auto fake = dir_ / "bin" / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nexit 3\n";
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  std::string message;
  EXPECT_FALSE(EncodeVideo("/x/frames", (dir_ / "run.mp4").string(), 30, message));
  EXPECT_NE(message.find("exit status 3"), std::string::npos) << message;
}

}  // namespace
}  // namespace swarm3d::render
