// The text overlay of a frame: FreeType glyphs (DejaVu Sans by default) and translucent panels
// composited on the CPU into the rendered RGB image.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "render/png_writer.h"

namespace swarm3d::render {

/// An sRGB colour with components in 0..1.
struct Rgb {
  float r = 1.0f, g = 1.0f, b = 1.0f;
};

/// The system font used unless another is given (Debian package fonts-dejavu-core).
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Draws UTF-8 text into images with one font at one pixel size.
class TextOverlay {
 public:
  /// Loads the font; throws std::runtime_error naming the file when it cannot be read.
  TextOverlay(const std::string& font_path, int pixel_size);
  ~TextOverlay();
  TextOverlay(const TextOverlay&) = delete;
  TextOverlay& operator=(const TextOverlay&) = delete;

  /// Line height in pixels (baseline to baseline).
  int LineHeight() const { return line_height_px_; }
  /// Width in pixels of text drawn with this font.
  int TextWidth(const std::string& text);
  /// Draws text with its top-left corner at (x, y) pixels; clipped to the image.
  void DrawText(Image& image, int x, int y, const std::string& text, Rgb colour);

 private:
  struct Glyph {
    int width = 0, height = 0;  // bitmap size in pixels
    int left = 0, top = 0;      // bitmap offset from the pen at the baseline
    int advance = 0;            // pen advance in pixels
    std::vector<uint8_t> coverage;
  };
  const Glyph& GlyphFor(char32_t code);

  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  int ascender_px_ = 0;
  int line_height_px_ = 0;
  std::map<char32_t, Glyph> glyphs_;
};

/// One line of the legend: a colour swatch and its label.
struct LegendEntry {
  Rgb colour;
  std::string label;
};

/// Draws the heads-up display: a translucent panel at the top left holding the title (in
/// title_font) and the info lines (in font), and the legend at the bottom left.
void DrawHud(Image& image, TextOverlay& title_font, TextOverlay& font, const std::string& title,
             const std::vector<std::string>& lines, const std::vector<LegendEntry>& legend);

/// Blends a colour over a rectangle of the image with the given opacity (0..1), clipped.
void FillRect(Image& image, int x, int y, int width, int height, Rgb colour, float opacity);

/// Decodes UTF-8 into code points (invalid bytes become U+FFFD).
std::vector<char32_t> DecodeUtf8(const std::string& text);

}  // namespace swarm3d::render
