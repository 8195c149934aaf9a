#include "render/overlay.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace swarm3d::render {

namespace {

uint8_t Blend(uint8_t dst, float src, float alpha) {
  const float v = static_cast<float>(dst) * (1.0f - alpha) + src * 255.0f * alpha;
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

std::vector<char32_t> DecodeUtf8(const std::string& text) {
  std::vector<char32_t> out;
  size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || (extra > 0 && i + static_cast<size_t>(extra) >= text.size())) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t code = extra == 0 ? c : (c & (0x3F >> extra));
    bool valid = true;
    for (int k = 1; k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(text[i + static_cast<size_t>(k)]);
      if ((next & 0xC0) != 0x80) valid = false;
      code = (code << 6) | (next & 0x3F);
    }
    if (!valid) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(code);
    i += static_cast<size_t>(extra) + 1;
  }
  return out;
}

TextOverlay::TextOverlay(const std::string& font_path, int pixel_size) {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("render: FreeType failed to start");
  FT_Face face = nullptr;
  if (FT_New_Face(library, font_path.c_str(), 0, &face) != 0) {
    FT_Done_FreeType(library);
    throw std::runtime_error("render: cannot load font file " + font_path +
                             " (install fonts-dejavu-core or pass another .ttf)");
  }
  library_ = library;
  face_ = face;
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::max(6, pixel_size)));
  ascender_px_ = static_cast<int>(face->size->metrics.ascender >> 6);
  line_height_px_ = static_cast<int>(face->size->metrics.height >> 6);
}

TextOverlay::~TextOverlay() {
  FT_Done_Face(static_cast<FT_Face>(face_));
  FT_Done_FreeType(static_cast<FT_Library>(library_));
}

const TextOverlay::Glyph& TextOverlay::GlyphFor(char32_t code) {
  auto it = glyphs_.find(code);
  if (it != glyphs_.end()) return it->second;
  Glyph glyph;
  auto face = static_cast<FT_Face>(face_);
  // a glyph the font lacks renders as the font's missing-glyph box
  if (FT_Load_Char(face, code, FT_LOAD_RENDER) == 0) {
    const FT_GlyphSlot slot = face->glyph;
    glyph.width = static_cast<int>(slot->bitmap.width);
    glyph.height = static_cast<int>(slot->bitmap.rows);
    glyph.left = slot->bitmap_left;
    glyph.top = slot->bitmap_top;
    glyph.advance = static_cast<int>(slot->advance.x >> 6);
    glyph.coverage.resize(static_cast<size_t>(glyph.width) * glyph.height);
    for (int y = 0; y < glyph.height; ++y) {
      const unsigned char* row = slot->bitmap.buffer + y * slot->bitmap.pitch;
      std::copy(row, row + glyph.width, glyph.coverage.begin() + y * glyph.width);
    }
  }
  return glyphs_.emplace(code, std::move(glyph)).first->second;
}

int TextOverlay::TextWidth(const std::string& text) {
  int width = 0;
  for (char32_t code : DecodeUtf8(text)) width += GlyphFor(code).advance;
  return width;
}

void TextOverlay::DrawText(Image& image, int x, int y, const std::string& text, Rgb colour) {
  int pen_x = x;
  const int baseline = y + ascender_px_;
  for (char32_t code : DecodeUtf8(text)) {
    const Glyph& g = GlyphFor(code);
    for (int gy = 0; gy < g.height; ++gy) {
      const int py = baseline - g.top + gy;
      if (py < 0 || py >= image.height) continue;
      for (int gx = 0; gx < g.width; ++gx) {
        const int px = pen_x + g.left + gx;
        if (px < 0 || px >= image.width) continue;
        const float alpha = g.coverage[static_cast<size_t>(gy * g.width + gx)] / 255.0f;
        if (alpha <= 0.0f) continue;
        uint8_t* p = image.Pixel(px, py);
        p[0] = Blend(p[0], colour.r, alpha);
        p[1] = Blend(p[1], colour.g, alpha);
        p[2] = Blend(p[2], colour.b, alpha);
      }
    }
    pen_x += g.advance;
  }
}

void FillRect(Image& image, int x, int y, int width, int height, Rgb colour, float opacity) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(image.width, x + width), y1 = std::min(image.height, y + height);
  if (x1 <= x0 || y1 <= y0) return;
  // one opacity over the whole rectangle: each channel's 256 results, looked up (the panels are
  // tens of thousands of pixels a frame)
  std::array<std::array<uint8_t, 256>, 3> blended{};
  const float channel[3] = {colour.r, colour.g, colour.b};
  for (size_t k = 0; k < 3; ++k) {
    for (int v = 0; v < 256; ++v) {
      blended[k][static_cast<size_t>(v)] = Blend(static_cast<uint8_t>(v), channel[k], opacity);
    }
  }
  for (int py = y0; py < y1; ++py) {
    uint8_t* p = image.Pixel(x0, py);
    for (int px = x0; px < x1; ++px, p += 3) {
      p[0] = blended[0][p[0]];
      p[1] = blended[1][p[1]];
      p[2] = blended[2][p[2]];
    }
  }
}

void DrawHud(Image& image, TextOverlay& title_font, TextOverlay& font, const std::string& title,
             const std::vector<std::string>& lines, const std::vector<LegendEntry>& legend) {
  const Rgb kPanel{0.0f, 0.0f, 0.0f};
  const Rgb kTitle{0.93f, 0.95f, 0.98f};
  const Rgb kBody{0.70f, 0.76f, 0.86f};
  const int pad = std::max(4, font.LineHeight() / 2);

  // top-left panel: title, then one line each
  int panel_w = title_font.TextWidth(title);
  for (const auto& line : lines) panel_w = std::max(panel_w, font.TextWidth(line));
  const int panel_h = title_font.LineHeight() + static_cast<int>(lines.size()) * font.LineHeight();
  FillRect(image, pad, pad, panel_w + 2 * pad, panel_h + pad, kPanel, 0.45f);
  int y = pad + pad / 2;
  title_font.DrawText(image, 2 * pad, y, title, kTitle);
  y += title_font.LineHeight();
  for (const auto& line : lines) {
    font.DrawText(image, 2 * pad, y, line, kBody);
    y += font.LineHeight();
  }

  // bottom-left legend: a swatch and a label per entry
  if (legend.empty()) return;
  const int swatch = std::max(4, font.LineHeight() * 6 / 10);
  int legend_w = 0;
  for (const auto& entry : legend) legend_w = std::max(legend_w, font.TextWidth(entry.label));
  legend_w += swatch + pad;
  const int legend_h = static_cast<int>(legend.size()) * font.LineHeight();
  const int top = image.height - pad - legend_h - pad;
  FillRect(image, pad, top, legend_w + 2 * pad, legend_h + pad, kPanel, 0.45f);
  y = top + pad / 2;
  for (const auto& entry : legend) {
    FillRect(image, 2 * pad, y + (font.LineHeight() - swatch) / 2, swatch, swatch, entry.colour,
             1.0f);
    font.DrawText(image, 2 * pad + swatch + pad / 2 + 2, y, entry.label, kBody);
    y += font.LineHeight();
  }
}

}  // namespace swarm3d::render
