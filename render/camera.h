// Camera maths for the renderer: a look-at camera, its view-projection matrix, and the
// automatic framing of the region (fixed, orbiting or following the swarm's centre).
#pragma once

#include <array>

#include "engine/snapshot.h"
#include "render/render_spec.h"

namespace swarm3d::render {

using engine::Vec3;

/// A column-major 4×4 matrix (OpenGL layout: element (row r, column c) at m[c * 4 + r]).
struct Mat4 {
  std::array<double, 16> m{};
  double operator()(int row, int col) const { return m[static_cast<size_t>(col * 4 + row)]; }
  double& operator()(int row, int col) { return m[static_cast<size_t>(col * 4 + row)]; }
};

Mat4 operator*(const Mat4& a, const Mat4& b);

/// A perspective look-at camera in world coordinates (metres).
struct Camera {
  Vec3 eye_m{0, -10, 0};
  Vec3 target_m{0, 0, 0};
  Vec3 up{0, 0, 1};
  double fov_y_deg = 40.0;  ///< vertical field of view
  double near_m = 0.1;
  double far_m = 1000.0;
};

/// World-to-view matrix of a camera (right-handed, looking down −z in view space).
Mat4 ViewMatrix(const Camera& camera);
/// Perspective projection of a camera for a width/height aspect ratio.
Mat4 ProjectionMatrix(const Camera& camera, double aspect);
/// Projects a world point to pixel coordinates (x right, y down, pixel centres at +0.5);
/// returns false when the point is behind the camera.
bool ProjectToPixel(const Camera& camera, int width, int height, const Vec3& p_m, double& x_px,
                    double& y_px);

/// The camera a RenderSpec asks for at this snapshot: fixed and orbiting cameras frame the whole
/// region; the follow camera centres the live vehicles and frames their spread.
Camera FrameCamera(const RenderSpec& spec, const engine::Snapshot& snapshot);

}  // namespace swarm3d::render
