// PNG round trips (our libdeflate encoder, libpng's decoder), frame names, and the writer thread's
// queue and errors.
#include "render/png_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

namespace swarm3d::render {
namespace {

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarm3d_png_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

Image Pattern(int w, int h, int seed) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.Pixel(x, y);
      p[0] = static_cast<uint8_t>(x * 7 + seed);
      p[1] = static_cast<uint8_t>(y * 13 + seed);
      p[2] = static_cast<uint8_t>((x ^ y) + seed);
    }
  }
  return image;
}

TEST(PngWriterTest, RoundTripIsExact) {
  const auto path = (TempDir("round") / "a.png").string();
  const Image image = Pattern(37, 23, 5);
  WritePng(path, image);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(PngWriterTest, EveryFilterAndLevelDecodesExactlyThroughLibpng) {
  // our libdeflate encoder against libpng's decoder, odd sizes included (a 1-pixel-wide image
  // has no left neighbour for the sub filter)
  const auto dir = TempDir("filters");
  for (const auto [w, h] : {std::pair{37, 23}, std::pair{1, 5}, std::pair{4, 1}}) {
    const Image image = Pattern(w, h, 11);
    for (int filter : {PngOptions::kNone, PngOptions::kSub, PngOptions::kUp}) {
      for (int level : {1, 6, 12}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " filter " +
                     std::to_string(filter) + " level " + std::to_string(level));
        const auto path = (dir / "f.png").string();
        WritePng(path, image, {level, filter});
        const Image back = ReadPng(path);
        EXPECT_EQ(back.width, w);
        EXPECT_EQ(back.height, h);
        EXPECT_EQ(back.rgb, image.rgb);
      }
    }
  }
  // and the bytes are the same each time (frames must repeat byte for byte)
  EXPECT_EQ(EncodePng(Pattern(64, 32, 3)), EncodePng(Pattern(64, 32, 3)));
}

TEST(PngWriterTest, FrameNamesAreSixDigitsFromOne) {
  EXPECT_EQ(FrameFileName(1), "frame_000001.png");
  EXPECT_EQ(FrameFileName(42), "frame_000042.png");
  EXPECT_EQ(FrameFileName(123456), "frame_123456.png");
}

TEST(PngWriterTest, QueueWritesEveryImageInOrder) {
  const auto dir = TempDir("queue");
  {
    PngWriterQueue queue(2);
    for (int i = 1; i <= 6; ++i) queue.Push((dir / FrameFileName(i)).string(), Pattern(16, 8, i));
    EXPECT_EQ(queue.Finish(), 6);
  }
  for (int i = 1; i <= 6; ++i) {
    EXPECT_EQ(ReadPng((dir / FrameFileName(i)).string()).rgb, Pattern(16, 8, i).rgb) << i;
  }
}

TEST(PngWriterTest, WrittenImagesComeBackAsSpareBuffers) {
  const auto dir = TempDir("spare");
  PngWriterQueue queue(2);
  EXPECT_TRUE(queue.TakeSpare().rgb.empty());
  for (int i = 1; i <= 3; ++i) queue.Push((dir / FrameFileName(i)).string(), Pattern(16, 8, i));
  EXPECT_EQ(queue.Finish(), 3);
  // at most capacity spares are kept, each the size of a written image
  for (int k = 0; k < 2; ++k) EXPECT_EQ(queue.TakeSpare().rgb.size(), 16u * 8u * 3u) << k;
  EXPECT_TRUE(queue.TakeSpare().rgb.empty());
}

TEST(PngWriterTest, WriteErrorsNameTheFileAndSurfaceAtFinish) {
  const std::string bad = "/nonexistent_swarm3d_dir/frame_000001.png";
  EXPECT_THROW(
      {
        try {
          WritePng(bad, Pattern(4, 4, 0));
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find(bad), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
  PngWriterQueue queue;
  queue.Push(bad, Pattern(4, 4, 0));
  EXPECT_THROW(queue.Finish(), std::runtime_error);
  EXPECT_THROW(ReadPng("/nonexistent_swarm3d_dir/x.png"), std::runtime_error);
}

}  // namespace
}  // namespace swarm3d::render
