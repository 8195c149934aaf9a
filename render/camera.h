// Camera maths for the renderer: a look-at camera, its view-projection matrix, clip planes that
// never cut the region, and the framing of a run's frames (fixed, orbiting, or following the
// swarm smoothly from behind its direction of travel).
#pragma once

#include <array>
#include <span>

#include "engine/overlay.h"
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
  /// Half-length a vehicle marker is drawn at for this view, m (the renderer sizes every mark by
  /// it); 0 = a share of the region's diagonal (MarkerSize).
  double marker_m = 0.0;
};

/// World-to-view matrix of a camera (right-handed, looking down −z in view space).
Mat4 ViewMatrix(const Camera& camera);
/// Perspective projection of a camera for a width/height aspect ratio.
Mat4 ProjectionMatrix(const Camera& camera, double aspect);
/// Projects a world point to pixel coordinates (x right, y down, pixel centres at +0.5);
/// returns false when the point is behind the camera.
bool ProjectToPixel(const Camera& camera, int width, int height, const Vec3& p_m, double& x_px,
                    double& y_px);

/// Sets the near and far planes so that neither cuts the region box nor any point (a sphere of
/// pad_m): far just beyond the farthest, near at half the nearest depth, or at far/10⁴ when the
/// camera is inside (24-bit depth keeps ~0.2 m at 3 km from there).
void FitClipPlanes(Camera& camera, const engine::Box& region, std::span<const Vec3> points,
                   double pad_m);

/// The cameras of one run's frame sequence. Fixed and orbiting cameras frame the whole region.
/// The follow camera frames the live vehicles so that they fill about 75 % of the frame (never
/// beyond 92 %, never a view narrower than 12 m), widened for the overlay's slots, fictitious
/// targets and goals up to 1.15× (so these may lie beyond the frame while the vehicles turn
/// toward them); it looks from behind and to the side of the swarm's direction of travel, from
/// 38° up, or up to 65° for a swarm spread flat (so it still fills the frame's height), aimed at
/// the middle of the vehicles' extent across and up the view, and its
/// centre, zoom and heading move smoothly between frames (first-order lags over simulated time,
/// the centre led by the swarm's mean velocity). Deterministic: the same snapshots give the same
/// cameras.
class CameraRig {
 public:
  explicit CameraRig(const RenderSpec& spec) : spec_(spec) {}
  /// The camera for the next frame.
  Camera Next(const engine::Snapshot& snapshot, const engine::Overlay& overlay);

 private:
  Camera Follow(const engine::Snapshot& snapshot, const engine::Overlay& overlay);

  RenderSpec spec_;
  bool started_ = false;
  double time_s_ = 0.0;
  Vec3 centre_m_;
  double distance_m_ = 0.0;
  double azimuth_deg_ = 0.0;
  double elevation_deg_ = 0.0;
};

/// The camera of a single frame: the first camera of a fresh CameraRig.
Camera FrameCamera(const RenderSpec& spec, const engine::Snapshot& snapshot,
                   const engine::Overlay& overlay = {});

}  // namespace swarm3d::render
