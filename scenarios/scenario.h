// A scenario: plain, validated structs with defaults, in SI units. The loader fills them from
// YAML; the runner turns them into a World, an Algorithm and outputs.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "controllers/params.h"
#include "controllers/summary.h"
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
  /// Stop a run whose progress (Algorithm::Progress) has not grown for this many simulated
  /// seconds, with stop_reason no_progress; 0 = never.
  double no_progress_s = 1800.0;
};

/// Ceilings on the work a scenario may ask for, so that a typo cannot start a run of years or a
/// grid that fills memory; a scenario that means it raises them (`limits:`).
struct LimitsSpec {
  /// vehicles × ticks (stop.max_seconds / dt); 0 = no limit. 1e10 is hours on one core.
  double vehicle_ticks = 1e10;
  /// vertices of a grid algorithm's grid over the region (controllers::RunContext).
  uint64_t grid_vertices = 1000000;
};

/// One expectation of an `expect:` block on a summary key (scenarios/expect.h checks it).
struct Expectation {
  enum class Kind {
    kEquals,       ///< every trial's value equals `equals` (bools, integers, strings, numbers)
    kEachBound,    ///< every trial's value lies in [min, max]
    kStatistic,    ///< a statistic of the values over the trials lies in [min, max]
    kSuccessRate,  ///< the share of trials with success lies in [min, max]
  };
  enum class Statistic { kMean, kMedian, kSd, kQuantile };

  std::string key;  ///< a summary.json key, or "success_rate"
  Kind kind = Kind::kEquals;
  controllers::SummaryValue equals;  ///< kEquals: of the summary value's type
  Statistic statistic = Statistic::kMean;
  double quantile = 0.5;  ///< kQuantile: in [0, 1]
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  int line = 0;  ///< where the expectation is written (0: from --set)
};

/// A scenario's `expect:` block: what its runs must show for the scenario to pass `swarm3d check`.
struct ExpectSpec {
  uint64_t seeds = 0;  ///< trials world.trial + 0 … seeds − 1; 0 = no expect: block
  std::vector<Expectation> items;
  bool present() const { return seeds > 0; }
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
  LimitsSpec limits;
  OutputSpec output;
  RenderSpec render;
  ExpectSpec expect;
  /// The entries a run's summary.json will have, with values of their types (not of a run).
  controllers::Summary summary_prototype;
};

}  // namespace swarm3d::scenarios
