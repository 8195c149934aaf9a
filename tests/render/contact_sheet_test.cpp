// The contact sheet: which frames it picks (first, last, evenly between), that each cell holds
// the right frame shrunk and captioned, and a clear error for a frame that is not there.
#include "render/contact_sheet.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/png_writer.h"
#include "tests/scenarios/test_dir.h"

namespace swarm3d::render {
namespace {

namespace fs = std::filesystem;

TEST(ContactSheetTest, PicksTwelveEvenlySpacedFramesWithTheFirstAndTheLast) {
  EXPECT_EQ(ContactSheetFrames(0), std::vector<int>{});
  EXPECT_EQ(ContactSheetFrames(3), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(ContactSheetFrames(12).size(), 12u);
  EXPECT_EQ(ContactSheetFrames(7, 1), std::vector<int>{7});
  const std::vector<int> hundred = ContactSheetFrames(100);
  ASSERT_EQ(hundred.size(), 12u);
  EXPECT_EQ(hundred.front(), 1);
  EXPECT_EQ(hundred.back(), 100);
  for (size_t k = 1; k < hundred.size(); ++k) {
    EXPECT_GT(hundred[k], hundred[k - 1]);
    EXPECT_NEAR(hundred[k] - hundred[k - 1], 99.0 / 11.0, 1.0);  // evenly spaced
  }
  const std::vector<int> thirteen = ContactSheetFrames(13);
  EXPECT_EQ(thirteen.front(), 1);
  EXPECT_EQ(thirteen.back(), 13);
}

class ContactSheetFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarm3d_contact_sheet_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // frame k is a flat grey of level 10·k, so a cell tells which frame it shows
  void WriteFrames(int count, std::vector<std::string>& captions) {
    for (int k = 1; k <= count; ++k) {
      Image frame(200, 120);
      for (auto& byte : frame.rgb) byte = static_cast<uint8_t>(10 * k);
      WritePng((dir_ / FrameFileName(k)).string(), frame);
      captions.push_back("round " + std::to_string(k));
    }
  }

  fs::path dir_;
};

TEST_F(ContactSheetFilesTest, EachCellHoldsItsFrameShrunkUnderItsCaption) {
  std::vector<std::string> captions;
  WriteFrames(20, captions);
  const std::string sheet_path = (dir_ / "frames.png").string();
  WriteContactSheet(dir_.string(), captions, 20, "test", sheet_path);
  const Image sheet = ReadPng(sheet_path);
  // 4 columns of 50 px thumbnails (a quarter of 200) with 5 gaps of 8 px
  EXPECT_EQ(sheet.width, 4 * 50 + 5 * 8);
  const std::vector<int> chosen = ContactSheetFrames(20);
  for (int column = 0; column < 4; ++column) {
    // down the middle of the column: the flat greys of its three cells, top to bottom, each
    // 30 px high (a quarter of 120)
    const int x = 8 + column * (50 + 8) + 25;
    std::vector<int> greys;
    int run = 0, level = -1;
    for (int y = 0; y <= sheet.height; ++y) {
      const uint8_t* p = y < sheet.height ? sheet.Pixel(x, y) : nullptr;
      const bool grey = p != nullptr && p[0] == p[1] && p[1] == p[2];
      if (grey && p[0] == level) {
        ++run;
        continue;
      }
      if (run == 30) greys.push_back(level);
      run = grey ? 1 : 0;
      level = grey ? p[0] : -1;
    }
    EXPECT_EQ(greys, (std::vector<int>{10 * chosen[column], 10 * chosen[column + 4],
                                       10 * chosen[column + 8]}))
        << "column " << column;
  }
}

TEST_F(ContactSheetFilesTest, AMissingFrameIsAnErrorNamingIt) {
  std::vector<std::string> captions;
  WriteFrames(5, captions);
  fs::remove(dir_ / FrameFileName(3));
  try {
    WriteContactSheet(dir_.string(), captions, 5, "test", (dir_ / "frames.png").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("frame_000003.png"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "frames.png"));
  // more frames than captions is refused, not read past
  EXPECT_THROW(
      WriteContactSheet(dir_.string(), captions, 6, "test", (dir_ / "frames.png").string()),
      std::runtime_error);
}

}  // namespace
}  // namespace swarm3d::render
