// Draws one frame of a run from a const snapshot: region box, vehicles (meshes oriented by
// heading, or impostor spheres when there are thousands), sensing spheres, grid vertices and
// slots, targets, fading trails and communication links. Reads only; never changes the run.
#pragma once

#include <array>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/overlay.h"
#include "engine/snapshot.h"
#include "render/camera.h"
#include "render/half_res_layer.h"
#include "render/link_selection.h"
#include "render/osmesa_context.h"
#include "render/overlay.h"
#include "render/render_spec.h"
#include "render/trail_history.h"

namespace swarm3d::render {

/// The colours of the scene, on a dark background.
namespace palette {
inline constexpr Rgb kBackground{0.055f, 0.067f, 0.094f};
inline constexpr Rgb kBoxEdge{0.56f, 0.64f, 0.78f};
inline constexpr Rgb kFloorGrid{0.30f, 0.36f, 0.46f};
inline constexpr Rgb kVehicle{1.00f, 0.60f, 0.18f};
inline constexpr Rgb kFailed{0.42f, 0.43f, 0.46f};
inline constexpr Rgb kSensing{0.35f, 0.70f, 1.00f};
inline constexpr Rgb kLink{0.62f, 0.78f, 1.00f};
inline constexpr Rgb kTargetHidden{0.95f, 0.22f, 0.25f};
inline constexpr Rgb kTargetFound{0.30f, 0.90f, 0.42f};
inline constexpr Rgb kVacant{0.66f, 0.70f, 0.80f};
inline constexpr Rgb kOccupied{0.20f, 0.88f, 0.82f};
inline constexpr Rgb kSlot{0.86f, 0.42f, 1.00f};
inline constexpr Rgb kGoal{1.00f, 0.93f, 0.45f};
inline constexpr Rgb kFictitious{0.92f, 0.94f, 1.00f};
}  // namespace palette

/// Renders scenes into an OSMesa context. Spheres have shader-smoothed edges; on request, mesh
/// scenes are also 4× multisampled (about 3× the cost on llvmpipe, so frame recording skips it).
class SceneRenderer {
 public:
  /// Vehicles above this count are drawn as impostor spheres rather than meshes.
  static constexpr size_t kMaxMeshVehicles = 500;
  /// Sensing spheres and trails are drawn only up to this many vehicles (beyond, they fog the
  /// frame and cost more than the vehicles).
  static constexpr size_t kMaxDetailVehicles = 1000;
  /// Communication links are drawn only up to this many: beyond, each line fades below 3 %
  /// opacity and the layer costs several times the swarm itself.
  static constexpr size_t kMaxLinks = 20000;
  /// A denser graph draws each vehicle's kNearestLinks shortest links, and of those at most this
  /// many, the shortest (render/link_selection.h).
  static constexpr size_t kShortestLinks = 2000;
  static constexpr size_t kNearestLinks = 6;
  /// A vehicle drawn shorter than this (pixels) is drawn with its coarse mesh (mesh.h
  /// Simplified): at the coverage demo's 20–30 pixels the detail cannot be seen, and the full
  /// meshes cost a quarter of the frame.
  static constexpr double kCoarseBelowPx = 40.0;

  /// Compiles the shaders and loads the UAV and AUV meshes from the assets folder; throws
  /// std::runtime_error naming a missing asset or a GL failure.
  explicit SceneRenderer(OsmesaContext& context, bool multisample = false);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws the scene into the context's framebuffer (read it with OsmesaContext::ReadRgb).
  void Draw(const engine::Snapshot& snapshot, const engine::Overlay& overlay, const Camera& camera,
            const RenderSpec& spec, const TrailHistory* trails);
  /// Samples per pixel of mesh scenes (1 when multisampling is unavailable).
  int Samples() const { return samples_; }

 private:
  struct Programs;
  struct Buffers;
  /// Draws the sensing spheres into shell_layer_; false when none is in view.
  bool DrawShellLayer(const engine::Snapshot& snapshot, const Mat4& view_proj,
                      const Mat4& projection);
  /// The frame pixels the shells cover (all of it when one is behind the camera).
  PixelRect ShellArea(const std::vector<float>& shells, const Mat4& view_proj,
                      const Mat4& projection) const;
  void DrawLines(const std::vector<float>& vertices, float width_px);
  void DrawSpheres(const std::vector<float>& instances, int mode);
  /// Draws instances of mesh slot: 0 UAV, 1 coarse UAV, 2 AUV, 3 coarse AUV.
  void DrawMeshes(const std::vector<float>& instances, size_t slot);
  void DrawMarks(const engine::Overlay& overlay, double marker_m);

  OsmesaContext& context_;
  const GlApi& gl_;
  int samples_ = 1;
  unsigned msaa_fbo_ = 0;
  unsigned msaa_colour_ = 0;
  unsigned msaa_depth_ = 0;
  std::array<int, 4> mesh_vertices_{};  // by DrawMeshes slot
  std::unique_ptr<Programs> programs_;
  std::unique_ptr<Buffers> buffers_;
  std::unique_ptr<HalfResLayer> shell_layer_;  // the sensing spheres are drawn at half size
  // per-frame vertex and instance streams, kept so frames reuse their capacity
  std::vector<float> lines_, discs_, rings_, solids_, mesh_instances_, coarse_instances_, faded_,
      shells_;
  LinkSelection link_selection_;
};

/// World size of a vehicle marker (half its drawn length) for this snapshot, in metres: the
/// view's (Camera::marker_m) or else 1.8 % of the region's diagonal, kept below the sensing
/// radius and smaller for large swarms.
double MarkerSize(const engine::Snapshot& snapshot, double view_marker_m = 0.0);

/// The colour a mark of this style is drawn in.
Rgb StyleColour(engine::OverlayPoint::Style style);

/// The legend entries for what this frame shows: the vehicles by profile (RenderSpec::
/// vehicle_label), failed ones, targets found and not, and each mark style drawn, named as the
/// algorithm's overlay labels it.
std::vector<LegendEntry> Legend(const engine::Snapshot& snapshot, const engine::Overlay& overlay,
                                const RenderSpec& spec);

}  // namespace swarm3d::render
