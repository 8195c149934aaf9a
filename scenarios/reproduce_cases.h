// The thesis's experiments that `swarm3d reproduce` runs (scenarios/reproduce.cpp writes them): for
// each table or figure the scenario files, what the thesis reports, and the remark that compares
// ours with it from what was measured (means with 95 % confidence intervals, differences with
// Welch's interval).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "scenarios/batch.h"
#include "scenarios/stats.h"

namespace swarm3d::scenarios::reproduce {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One line of a thesis table: a scenario file with overrides, and what the thesis reports.
struct Row {
  std::string label;
  std::string file;
  std::vector<std::string> sets;
  double thesis = kNaN;     ///< the thesis's figure for this case (steps), NaN when it has none
  std::string thesis_text;  ///< how the thesis states it, when not a number
  double x = kNaN;          ///< plot abscissa (vehicles, targets)
  std::string series;       ///< plot series (e.g. "3 vehicles")
};

struct RowResult {
  Row row;
  VariantSummary summary;
  Stats rounds, seconds, extra;
  // what the case's trials kept, counted trial by trial
  double contacts = 0;            ///< vehicle-vehicle contact onsets, summed
  double closest_gap_m = kNaN;    ///< the smallest min_separation_m
  size_t timeout_trials = 0;      ///< trials with a round that ended by its timeout
  size_t grid_trials = 0;         ///< trials that report grids_agreed (searches)
  size_t grids_agreed = 0;        ///< of those, the trials that ended on one agreed grid
};

struct Experiment {
  std::string id;
  std::string title;
  std::string claim;  ///< what the thesis says, one paragraph
  std::string rounds_key, seconds_key;
  std::string rounds_header = "rounds";  ///< what the rounds column counts (thesis-step columns)
  std::string extra_key, extra_header;   ///< one more metric column (may be empty)
  uint64_t trials_scale = 1;             ///< runs this many times the report's trials per case
  std::vector<Row> rows;
  /// the sentences under the table, from the measured rows
  std::function<std::string(const std::vector<RowResult>&)> remark;
  std::string plot;  ///< "" | "vs_vehicles" | "vs_targets"
};

/// The experiments, in report order.
std::vector<Experiment> Experiments();

/// Numbers for tables: whole numbers from 100 up, `digits` significant digits below.
std::string Fmt(double x, int digits = 3);
/// "65.4 [58.1, 72.7]": the mean and its 95 % confidence interval ("n/a" without data).
std::string MeanCi(const Stats& s);
/// The statistics of one summary key over a case's trials (n = 0 when absent).
Stats StatsOf(const VariantSummary& v, const std::string& key);

/// A difference of two means with its 95 % interval.
struct Interval {
  double mean = kNaN, low = kNaN, high = kNaN;
  bool ok = false;  ///< both sides had at least two trials
};
/// a − b, with Welch's t interval (unequal variances).
Interval Difference(const Stats& a, const Stats& b);
/// 100·(1 − a/b): how much shorter a is than b, in percent, with the delta method's interval.
Interval PercentShorter(const Stats& a, const Stats& b);

}  // namespace swarm3d::scenarios::reproduce
