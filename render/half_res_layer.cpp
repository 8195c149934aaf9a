#include "render/half_res_layer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "render/shaders.h"

namespace swarm3d::render {

namespace {

// the layer's texel under this frame pixel (premultiplied colour and coverage), unfiltered: a
// bilinear fetch cost half as much again as the whole composite, and the shapes are soft enough
// that their 2×2 blocks do not show. u_scale is the layer's size over the frame's (½, or a hair
// more on an odd side, whose layer has the extra half texel)
constexpr const char* kCompositeFs = R"(#version 330 core
uniform sampler2D u_layer;
uniform vec2 u_scale;
out vec4 o_colour;
void main() { o_colour = texelFetch(u_layer, ivec2(gl_FragCoord.xy * u_scale), 0); }
)";

int Half(int n) { return (n + 1) / 2; }

}  // namespace

HalfResLayer::HalfResLayer(const GlApi& gl, int width, int height)
    : gl_(gl),
      width_(width),
      height_(height),
      layer_width_(Half(width)),
      layer_height_(Half(height)) {
  gl_.GenTextures(1, &texture_);
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, layer_width_, layer_height_, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, nullptr);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  gl_.GenFramebuffers(1, &fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  program_ = LinkProgram(gl_, shaders::kViewportTriangleVs, kCompositeFs, "half-resolution layer");
  gl_.UseProgram(program_);
  gl_.Uniform1i(gl_.GetUniformLocation(program_, "u_layer"), 0);
  gl_.Uniform2f(gl_.GetUniformLocation(program_, "u_scale"),
                static_cast<float>(layer_width_) / static_cast<float>(width_),
                static_cast<float>(layer_height_) / static_cast<float>(height_));
  gl_.GenVertexArrays(1, &vao_);
  const GLenum error = gl_.GetError();
  if (status != GL_FRAMEBUFFER_COMPLETE || error != GL_NO_ERROR) {
    throw std::runtime_error("render: the half-resolution layer cannot be made (framebuffer " +
                             std::to_string(status) + ", GL error " + std::to_string(error) + ")");
  }
}

HalfResLayer::~HalfResLayer() {
  gl_.DeleteVertexArrays(1, &vao_);
  gl_.DeleteProgram(program_);
  gl_.DeleteFramebuffers(1, &fbo_);
  gl_.DeleteTextures(1, &texture_);
}

void HalfResLayer::Begin(const PixelRect& area) {
  area_ = area;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.Viewport(0, 0, layer_width_, layer_height_);
  // the layer's texels under area (and one beyond each side)
  gl_.Enable(GL_SCISSOR_TEST);
  const int x0 = std::max(0, area.x0 / 2 - 1), y0 = std::max(0, area.y0 / 2 - 1);
  const int x1 = std::min(layer_width_, Half(area.x1) + 1);
  const int y1 = std::min(layer_height_, Half(area.y1) + 1);
  gl_.Scissor(x0, y0, x1 - x0, y1 - y0);
  gl_.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  // colour: src·α + dst·(1 − α), as onto the frame; coverage: α + dst·(1 − α)
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void HalfResLayer::End() {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.Viewport(0, 0, width_, height_);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void HalfResLayer::Composite() {
  gl_.Viewport(0, 0, width_, height_);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(area_.x0, area_.y0, area_.x1 - area_.x0, area_.y1 - area_.y0);
  gl_.Disable(GL_DEPTH_TEST);
  // premultiplied over: layer + frame·(1 − coverage)
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.UseProgram(program_);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.BindVertexArray(vao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

}  // namespace swarm3d::render
