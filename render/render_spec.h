// What a run's frames look like and when they are taken: size, cadence, camera and what to show.
// The scenario loader fills it; the renderer reads it.
#pragma once

#include <cstdint>
#include <string>

#include "engine/vehicle_profile.h"

namespace swarm3d::render {

struct RenderSpec {
  enum class Camera { kFixed, kOrbit, kFollow };
  bool enabled = false;  ///< --frames or render.enabled
  int width = 1280;
  int height = 720;
  uint64_t every_rounds = 1;  ///< a frame every N rounds (0 = use every_seconds)
  double every_seconds = 0;   ///< a frame every T simulated seconds (0 = use every_rounds)
  Camera camera = Camera::kOrbit;
  double orbit_deg_per_s = 2.0;  ///< orbit camera speed, per simulated second
  bool show_sensing = true;
  bool show_links = true;
  bool show_grid = true;
  bool show_trails = true;
  int trail_length = 60;  ///< points kept per trail
  bool video = false;     ///< also write run.mp4 when ffmpeg is present
  bool plot = false;      ///< also write metrics.png (gnuplot, by scenarios/plot; not GL)
  bool contact_sheet = false;  ///< also write frames.png, 12 frames at a glance (needs frames)
  /// which mesh draws the vehicles (UAV for air, AUV for water); the runner copies
  /// world.profile.medium here
  engine::Medium medium = engine::Medium::kAir;
  /// what the legend calls the vehicles before "UAV"/"AUV" (the runner copies the profile's name
  /// here, e.g. "fixed_wing"); "" = the medium's word alone
  std::string vehicle_label;
};

}  // namespace swarm3d::render
