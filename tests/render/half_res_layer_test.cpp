// The half-resolution layer composites to what blending each shape onto the frame gives: the
// premultiplied "over" algebra, the area it was given and nothing outside it.
#include "render/half_res_layer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/osmesa_context.h"
#include "render/png_writer.h"
#include "render/shaders.h"

namespace swarm3d::render {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

constexpr const char* kFillFs = R"(#version 330 core
uniform vec4 u_colour;
out vec4 o_colour;
void main() { o_colour = u_colour; }
)";

struct Colour {
  float r, g, b, a;
};

class HalfResLayerTest : public ::testing::Test {
 protected:
  HalfResLayerTest() : context_(kWidth, kHeight), gl_(context_.Gl()) {
    program_ = LinkProgram(gl_, shaders::kViewportTriangleVs, kFillFs, "fill");
    gl_.GenVertexArrays(1, &vao_);
  }
  ~HalfResLayerTest() override {
    gl_.DeleteVertexArrays(1, &vao_);
    gl_.DeleteProgram(program_);
  }

  // the viewport filled with one colour, blended as the state says
  void Fill(const Colour& c) {
    gl_.UseProgram(program_);
    const int location = gl_.GetUniformLocation(program_, "u_colour");
    ASSERT_GE(location, 0);
    gl_.Uniform4f(location, c.r, c.g, c.b, c.a);
    gl_.BindVertexArray(vao_);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  }

  void ClearFrame(const Colour& c) {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.Viewport(0, 0, kWidth, kHeight);
    gl_.ClearColor(c.r, c.g, c.b, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  Image Read() {
    Image image(kWidth, kHeight);
    context_.ReadRgb(image.rgb);
    return image;
  }

  OsmesaContext context_;
  const GlApi& gl_;
  unsigned program_ = 0;
  unsigned vao_ = 0;
};

TEST_F(HalfResLayerTest, CompositeEqualsBlendingEachShapeOntoTheFrame) {
  const Colour background{0.10f, 0.20f, 0.30f, 1.0f};
  const Colour first{0.90f, 0.40f, 0.10f, 0.35f};
  const Colour second{0.20f, 0.60f, 1.00f, 0.50f};
  // the reference: both blended straight onto the frame
  ClearFrame(background);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  Fill(first);
  Fill(second);
  const Image direct = Read();

  // the same through the layer, composited over the area's rectangle only
  HalfResLayer layer(gl_, kWidth, kHeight);
  const PixelRect area{8, 6, 40, 30};
  layer.Begin(area);
  Fill(first);
  Fill(second);
  layer.End();
  ClearFrame(background);
  layer.Composite();
  ASSERT_EQ(gl_.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  const Image composited = Read();

  // image rows run top-down, GL rows bottom-up
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int gl_y = kHeight - 1 - y;
      const bool inside = x >= area.x0 && x < area.x1 && gl_y >= area.y0 && gl_y < area.y1;
      for (int k = 0; k < 3; ++k) {
        const int got = composited.Pixel(x, y)[k];
        if (inside) {
          // two 8-bit roundings in the layer and one in the composite
          EXPECT_NEAR(got, direct.Pixel(x, y)[k], 3) << x << "," << y;
        } else {
          const float bg = k == 0 ? background.r : k == 1 ? background.g : background.b;
          EXPECT_NEAR(got, std::lround(bg * 255.0f), 1) << x << "," << y;
        }
      }
    }
  }
}

TEST(HalfResLayerOddTest, AnOddFrameReadsTheTexelUnderEachPixel) {
  // 63 pixels wide: the layer is 32 texels, each 63/32 pixels. Texels 0..23 filled end where the
  // frame's x = 24·63/32 = 47.25: pixel 46 (centre 46.5) is in, pixel 47 (47.5) out; reading
  // texel x/2 would put pixel 47 in
  constexpr int kOddWidth = 63, kOddHeight = 35;
  OsmesaContext context(kOddWidth, kOddHeight);
  const GlApi& gl = context.Gl();
  const unsigned program = LinkProgram(gl, shaders::kViewportTriangleVs, kFillFs, "fill");
  unsigned vao = 0;
  gl.GenVertexArrays(1, &vao);
  HalfResLayer layer(gl, kOddWidth, kOddHeight);
  layer.Begin({0, 0, kOddWidth, kOddHeight});
  gl.Viewport(0, 0, 24, 18);  // the layer's first 24 texel columns
  gl.UseProgram(program);
  gl.Uniform4f(gl.GetUniformLocation(program, "u_colour"), 1.0f, 1.0f, 1.0f, 1.0f);
  gl.BindVertexArray(vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  layer.End();
  gl.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  layer.Composite();
  Image image(kOddWidth, kOddHeight);
  context.ReadRgb(image.rgb);
  const int row = kOddHeight - 1 - 4;  // GL row 4, inside the filled texel rows
  EXPECT_EQ(image.Pixel(46, row)[0], 255);
  EXPECT_EQ(image.Pixel(47, row)[0], 0);
  gl.DeleteVertexArrays(1, &vao);
  gl.DeleteProgram(program);
}

TEST_F(HalfResLayerTest, BeginClearsWhatTheLastFrameLeft) {
  const Colour background{0.0f, 0.0f, 0.0f, 1.0f};
  HalfResLayer layer(gl_, kWidth, kHeight);
  const PixelRect area{0, 0, kWidth, kHeight};
  layer.Begin(area);
  Fill({1.0f, 1.0f, 1.0f, 1.0f});
  layer.End();
  layer.Begin(area);  // a frame with nothing in the layer
  layer.End();
  ClearFrame(background);
  layer.Composite();
  const Image image = Read();
  for (size_t i = 0; i < image.rgb.size(); ++i) ASSERT_EQ(image.rgb[i], 0) << i;
}

}  // namespace
}  // namespace swarm3d::render
