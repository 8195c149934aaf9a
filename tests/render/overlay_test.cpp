// The FreeType text overlay: a missing font is a clear error, text lands where it is drawn.
#include "render/overlay.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarm3d::render {
namespace {

int CountChanged(const Image& image, int x0, int y0, int x1, int y1) {
  int changed = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) changed += image.Pixel(x, y)[0] != 0 ? 1 : 0;
  }
  return changed;
}

TEST(OverlayTest, MissingFontNamesTheFile) {
  try {
    TextOverlay font("/no/such/font.ttf", 12);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/font.ttf"), std::string::npos);
  }
}

TEST(OverlayTest, TextIsDrawnInsideItsBoxOnly) {
  TextOverlay font(kDefaultFontPath, 16);
  Image image(200, 60);
  const std::string text = "round 12 · t = 3.50 s";
  const int width = font.TextWidth(text);
  EXPECT_GT(width, 100);
  EXPECT_LT(width, 200);
  font.DrawText(image, 10, 20, text, {1, 1, 1});
  EXPECT_GT(CountChanged(image, 10, 20, 10 + width, 20 + font.LineHeight()), 100);
  EXPECT_EQ(CountChanged(image, 0, 0, 200, 19), 0);
  EXPECT_EQ(CountChanged(image, 12 + width, 0, 200, 60), 0);
  // clipped at the image border without writing outside it
  font.DrawText(image, 190, 55, text, {1, 1, 1});
}

TEST(OverlayTest, HudPanelsAndLegendCoverTheirCorners) {
  TextOverlay title(kDefaultFontPath, 14);
  TextOverlay body(kDefaultFontPath, 11);
  Image image(320, 200);
  for (auto& c : image.rgb) c = 100;
  DrawHud(image, title, body, "demo", {"round 1", "occupancy 50.0 %"},
          {{{1, 0, 0}, "target not found"}});
  EXPECT_LT(image.Pixel(6, 6)[0], 100);                   // panel darkens the top-left
  EXPECT_EQ(image.Pixel(300, 100)[0], 100);               // the middle is untouched
  bool swatch = false;
  for (int y = 150; y < 200; ++y) {
    for (int x = 0; x < 40; ++x) {
      const uint8_t* p = image.Pixel(x, y);
      swatch = swatch || (p[0] == 255 && p[1] == 0 && p[2] == 0);
    }
  }
  EXPECT_TRUE(swatch);
}

TEST(OverlayTest, DecodesUtf8) {
  const auto codes = DecodeUtf8("a\xc2\xb0\xe2\x80\xa2\xff");
  ASSERT_EQ(codes.size(), 4u);
  EXPECT_EQ(codes[0], U'a');
  EXPECT_EQ(codes[1], U'\u00b0');
  EXPECT_EQ(codes[2], U'\u2022');
  EXPECT_EQ(codes[3], U'\ufffd');
}

TEST(OverlayTest, FillRectBlendsAndClips) {
  Image image(4, 4);
  FillRect(image, 2, 2, 10, 10, {1, 1, 1}, 0.5f);
  EXPECT_EQ(image.Pixel(3, 3)[0], 128);
  EXPECT_EQ(image.Pixel(1, 1)[0], 0);
}

TEST(OverlayTest, FillRectBlendsEveryValueOfEveryChannel) {
  // every byte value under a panel of three different channel values
  Image image(256, 1);
  for (int x = 0; x < 256; ++x) {
    for (int k = 0; k < 3; ++k) image.Pixel(x, 0)[k] = static_cast<uint8_t>((x + 85 * k) % 256);
  }
  const Image before = image;
  const Rgb colour{0.2f, 0.55f, 0.9f};
  const float opacity = 0.45f;
  FillRect(image, 0, 0, 256, 1, colour, opacity);
  const float channel[3] = {colour.r, colour.g, colour.b};
  for (int x = 0; x < 256; ++x) {
    for (int k = 0; k < 3; ++k) {
      const float v = static_cast<float>(before.Pixel(x, 0)[k]) * (1.0f - opacity) +
                      channel[k] * 255.0f * opacity;
      EXPECT_EQ(image.Pixel(x, 0)[k], std::lround(v)) << x << " " << k;
    }
  }
}

}  // namespace
}  // namespace swarm3d::render
