#include "render/contact_sheet.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "render/overlay.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace swarm3d::render {

namespace {

constexpr int kColumns = 4;
constexpr int kShrink = 4;  // a thumbnail is a quarter of the frame's width and height
constexpr int kGapPx = 8;

// the mean of each kShrink × kShrink block: a box filter, exact and deterministic
Image Shrink(const Image& frame) {
  Image small(std::max(1, frame.width / kShrink), std::max(1, frame.height / kShrink));
  for (int y = 0; y < small.height; ++y) {
    for (int x = 0; x < small.width; ++x) {
      int sum[3] = {0, 0, 0};
      int count = 0;
      for (int dy = 0; dy < kShrink; ++dy) {
        for (int dx = 0; dx < kShrink; ++dx) {
          const int sx = std::min(frame.width - 1, x * kShrink + dx);
          const int sy = std::min(frame.height - 1, y * kShrink + dy);
          const uint8_t* p = frame.Pixel(sx, sy);
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
          ++count;
        }
      }
      uint8_t* q = small.Pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = static_cast<uint8_t>((sum[c] + count / 2) / count);
    }
  }
  return small;
}

void Blit(Image& sheet, const Image& tile, int x0, int y0) {
  for (int y = 0; y < tile.height && y0 + y < sheet.height; ++y) {
    for (int x = 0; x < tile.width && x0 + x < sheet.width; ++x) {
      const uint8_t* p = tile.Pixel(x, y);
      uint8_t* q = sheet.Pixel(x0 + x, y0 + y);
      q[0] = p[0];
      q[1] = p[1];
      q[2] = p[2];
    }
  }
}

}  // namespace

std::vector<int> ContactSheetFrames(int frame_count, int cells) {
  std::vector<int> frames;
  if (frame_count <= 0 || cells <= 0) return frames;
  if (cells == 1) return {frame_count};  // the last: where the run ended
  if (frame_count <= cells) {
    for (int k = 1; k <= frame_count; ++k) frames.push_back(k);
    return frames;
  }
  // evenly spaced from frame 1 to the last, rounded to the nearest frame
  for (int k = 0; k < cells; ++k) {
    const long long span = static_cast<long long>(frame_count - 1) * k;
    frames.push_back(1 + static_cast<int>((2 * span + (cells - 1)) / (2 * (cells - 1))));
  }
  return frames;
}

void WriteContactSheet(const std::string& frames_dir, const std::vector<std::string>& captions,
                       int frames, const std::string& title, const std::string& out_png) {
  if (static_cast<size_t>(std::max(frames, 0)) > captions.size()) {
    throw std::runtime_error("contact sheet: " + std::to_string(frames) + " frames but only " +
                             std::to_string(captions.size()) + " captions");
  }
  const std::vector<int> chosen = ContactSheetFrames(frames);
  if (chosen.empty()) return;
  std::vector<Image> tiles;
  for (int index : chosen) {
    const auto path = std::filesystem::path(frames_dir) / FrameFileName(index);
    tiles.push_back(Shrink(ReadPng(path.string())));
  }
  const int tile_w = tiles.front().width;
  const int tile_h = tiles.front().height;
  TextOverlay title_font(kDefaultFontPath, std::clamp(tile_h / 9, 12, 28));
  TextOverlay caption_font(kDefaultFontPath, std::clamp(tile_h / 12, 10, 20));
  const int columns = std::min<int>(kColumns, static_cast<int>(tiles.size()));
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  const int caption_h = caption_font.LineHeight() + 4;
  const int title_h = title_font.LineHeight() + 2 * kGapPx;
  Image sheet(columns * tile_w + (columns + 1) * kGapPx,
              title_h + rows * (tile_h + caption_h + kGapPx));
  FillRect(sheet, 0, 0, sheet.width, sheet.height, palette::kBackground, 1.0f);
  const Rgb text{0.86f, 0.89f, 0.95f};
  const Rgb dim{0.62f, 0.67f, 0.76f};
  title_font.DrawText(sheet, kGapPx, kGapPx,
                      title + "  \u00b7  " + std::to_string(chosen.size()) + " of " +
                          std::to_string(frames) + " frames",
                      text);
  for (size_t k = 0; k < tiles.size(); ++k) {
    const int column = static_cast<int>(k) % columns;
    const int row = static_cast<int>(k) / columns;
    const int x = kGapPx + column * (tile_w + kGapPx);
    const int y = title_h + row * (tile_h + caption_h + kGapPx);
    caption_font.DrawText(sheet, x, y, captions[static_cast<size_t>(chosen[k] - 1)], dim);
    Blit(sheet, tiles[k], x, y + caption_h);
  }
  WritePng(out_png, sheet);
}

}  // namespace swarm3d::render
