// The headless GL context: a core profile, every entry point, and pixels read back top-down.
#include "render/osmesa_context.h"

#include <gtest/gtest.h>

namespace swarm3d::render {
namespace {

TEST(OsmesaContextTest, CreatesACoreProfileContext) {
  OsmesaContext context(64, 32);
  const std::string version = context.Version();
  EXPECT_TRUE(version.rfind("4.", 0) == 0 || version.rfind("3.3", 0) == 0) << version;
  EXPECT_EQ(context.Width(), 64);
  EXPECT_EQ(context.Height(), 32);
}

TEST(OsmesaContextTest, ReadsTopRowsFirst) {
  OsmesaContext context(8, 4);
  const GlApi& gl = context.Gl();
  gl.Enable(GL_SCISSOR_TEST);
  gl.ClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  // GL's y runs up: scissor the bottom row and clear it blue
  gl.Scissor(0, 0, 8, 1);
  gl.ClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Disable(GL_SCISSOR_TEST);
  std::vector<uint8_t> rgb;
  context.ReadRgb(rgb);
  ASSERT_EQ(rgb.size(), 8u * 4u * 3u);
  EXPECT_EQ(rgb[0], 255);  // top-left red
  EXPECT_EQ(rgb[2], 0);
  const size_t last_row = 3 * 8 * 3;
  EXPECT_EQ(rgb[last_row + 0], 0);  // bottom-left blue
  EXPECT_EQ(rgb[last_row + 2], 255);
}

TEST(OsmesaContextTest, RejectsImpossibleSizes) {
  EXPECT_THROW(OsmesaContext(0, 10), std::runtime_error);
  EXPECT_THROW(OsmesaContext(10, 100000), std::runtime_error);
}

}  // namespace
}  // namespace swarm3d::render
