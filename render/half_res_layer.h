// A translucent layer drawn at half the frame's resolution and blended over the frame: for large,
// soft, overlapping shapes (the sensing spheres) whose fragments, not their detail, are the cost
// of a frame on llvmpipe. Quarter the fragments, the same blend: the layer holds premultiplied
// colour accumulated with the "over" operator, and "over" is associative, so compositing the layer
// equals blending each shape onto the frame in turn, up to the resampling (a texel is 2×2 frame
// pixels) and 8-bit rounding.
#pragma once

#include "render/osmesa_context.h"

namespace swarm3d::render {

/// A pixel rectangle of the frame, x0 ≤ x < x1, y0 ≤ y < y1, rows bottom-up as GL counts them.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Empty() const { return x1 <= x0 || y1 <= y0; }
};

class HalfResLayer {
 public:
  /// Creates the half-size colour target and the compositing program for a width×height frame
  /// in the current context; throws std::runtime_error on a GL failure.
  HalfResLayer(const GlApi& gl, int width, int height);
  ~HalfResLayer();
  HalfResLayer(const HalfResLayer&) = delete;
  HalfResLayer& operator=(const HalfResLayer&) = delete;

  /// Binds the layer and clears the part of it under area (frame pixels) to transparent; draws
  /// until End go to the layer, blended as premultiplied "over" and without depth.
  void Begin(const PixelRect& area);
  /// Unbinds the layer: framebuffer 0, the full frame's viewport, no scissor, depth test on and
  /// straight-alpha blending. Draw the layer before the frame's own drawing starts: switching
  /// framebuffers flushes what is drawn so far, and a frame flushed half-drawn stores and loads
  /// every tile twice.
  void End();
  /// Blends the layer's area over the bound framebuffer (frame-sized), leaving the state as End.
  void Composite();

 private:
  const GlApi& gl_;
  int width_, height_;  // the frame's
  int layer_width_, layer_height_;
  unsigned texture_ = 0, fbo_ = 0, program_ = 0, vao_ = 0;
  PixelRect area_;
};

}  // namespace swarm3d::render
