// A run-level algorithm: makes one Agent per vehicle, says how rounds end, and judges the run
// from the omniscient Snapshot (metrics, success, summary, what to draw). Judging never feeds back
// into the agents, so decentralization holds.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "controllers/agent.h"
#include "controllers/params.h"
#include "controllers/summary.h"
#include "engine/overlay.h"
#include "engine/snapshot.h"
#include "engine/world_config.h"

namespace swarm3d::controllers {

using engine::Overlay;
using engine::OverlayPoint;

/// What an algorithm is told about the run it is part of (the deployment, not the world state).
struct RunContext {
  engine::WorldConfig world;
  uint32_t targets_total = 0;  ///< known target count, for the known-count stop rules
  /// The most grid vertices a grid algorithm may build in the region (scenario limits.grid_vertices).
  uint64_t max_grid_vertices = 1000000;
};

/// The metrics.csv column that shows best how a run went, for the run's plot (--plot).
struct Headline {
  std::string column;        ///< one of MetricColumns(); "" = the first of them
  std::string label;         ///< the y axis, with units
  bool over_time = false;    ///< x is time_s (else round)
  bool log_scale = false;    ///< y on a log scale (errors that shrink by decades)
  std::string summary_key;   ///< the batch plot's per-trial figure ("" = none)
  /// A figure the thesis gives for this setting, marked on the run's plot as a line at
  /// x = thesis_x (NaN = none) labelled thesis_label.
  double thesis_x = std::numeric_limits<double>::quiet_NaN();
  std::string thesis_label;
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual RoundRule Rounds() const = 0;
  /// A fresh agent for vehicle id (the runner calls Reset on it).
  virtual std::unique_ptr<Agent> MakeAgent(VehicleId id) = 0;
  /// Names of the algorithm's metrics.csv columns (after the runner's common ones).
  virtual std::vector<std::string> MetricColumns() const = 0;
  /// Called at the end of every round with the omniscient snapshot; fills one value per column.
  virtual void EndRound(const engine::Snapshot& snapshot, std::span<Agent* const> agents,
                        std::vector<double>& row) = 0;
  /// The algorithm's goal is reached and the run can stop.
  virtual bool Finished() const = 0;
  /// The goal was reached (the summary's success).
  virtual bool Success() const = 0;
  /// The algorithm's summary.json entries.
  virtual Summary Summarize() const = 0;
  /// A figure that grows while the run gets anywhere (more vertices held, more of the region
  /// searched, a smaller error), read at the end of every round; the runner stops a run whose
  /// progress has not grown for stop.no_progress_s. NaN (the default): never judged hopeless.
  virtual double Progress() const { return std::numeric_limits<double>::quiet_NaN(); }
  /// Below this many live vehicles the goal cannot be reached (a meeting needs two): the runner
  /// stops the run with stop_reason too_few_live_vehicles.
  virtual uint32_t MinLiveVehicles() const { return 1; }
  /// What the run's plot shows (default: the first metric column over rounds).
  virtual Headline HeadlineMetric() const { return {}; }
  /// What to draw now (may be empty).
  virtual Overlay Draw(const engine::Snapshot&) const { return {}; }
  /// Optional per-tick hook for continuous algorithms (formation error series); default nothing.
  virtual void EndTick(const engine::Snapshot&, std::span<Agent* const>) {}
  /// Whether the row the last EndRound filled goes into metrics.csv (default: every round), so
  /// algorithms with very frequent rounds (formation, T_s = 0.01 s) can thin their time series.
  virtual bool RowDue() const { return true; }
};

}  // namespace swarm3d::controllers
