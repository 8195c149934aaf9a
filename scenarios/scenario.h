// A scenario: plain, validated structs with defaults, in SI units. The loader fills them from
// YAML; the runner turns them into a World, an Algorithm and outputs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "controllers/params.h"
#include "engine/world_config.h"

namespace swarm3d::scenarios {

struct AlgorithmSpec {
  std::string name = "rendezvous";
  controllers::ParamSet params;  ///< validated against the algorithm's schema, defaults filled
};

struct StopSpec {
  uint64_t max_rounds = 1000;
  double max_seconds = 600.0;  ///< simulated seconds
};

struct OutputSpec {
  std::string dir;        ///< empty = out/<name>/
  bool metrics = true;    ///< write metrics.csv
};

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
  /// which mesh draws the vehicles (UAV for air, AUV for water); the runner copies
  /// world.profile.medium here
  engine::Medium medium = engine::Medium::kAir;
};

struct Scenario {
  std::string name = "scenario";
  std::string source_path;  ///< the YAML file it came from ("" for built-in)
  engine::WorldConfig world;
  AlgorithmSpec algorithm;
  StopSpec stop;
  OutputSpec output;
  RenderSpec render;
};

}  // namespace swarm3d::scenarios
