// A scenario: plain, validated structs with defaults, in SI units. The loader fills them from
// YAML; the runner turns them into a World, an Algorithm and outputs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "controllers/params.h"
#include "engine/world_config.h"
#include "render/render_spec.h"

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

/// How frames are rendered (render/render_spec.h).
using RenderSpec = render::RenderSpec;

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
