// Gain tuning: the mean of a summary metric over N seeded trials as an objective of scenario
// parameters, explored by a grid sweep or by NLopt's derivative-free local optimizers.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scenarios/stats.h"

namespace swarm3d::scenarios {

/// One tuned parameter: a --set key and its bounds.
struct TuneParam {
  std::string key;
  double lo = 0.0;
  double hi = 1.0;
  int steps = 5;         ///< grid points (grid method)
  bool integer = false;  ///< values rounded to integers (set from the algorithm's schema)
};

/// Parses "key.path=lo:hi" or "key.path=lo:hi:steps"; throws UsageError.
TuneParam ParseTuneParam(const std::string& text);

enum class TuneMethod { kGrid, kNelderMead, kSubplex, kCobyla };
/// "grid", "nelder-mead", "sbplx", "cobyla"; throws UsageError.
TuneMethod ParseTuneMethod(const std::string& text);

struct TuneSpec {
  std::string path;
  std::vector<std::string> sets;
  std::vector<TuneParam> params;
  std::string objective;  ///< a numeric summary.json key
  bool maximize = false;
  uint64_t trials = 5;  ///< per candidate, the same trial indices for every candidate
  unsigned jobs = 1;
  unsigned threads = 1;  ///< per trial
  TuneMethod method = TuneMethod::kGrid;
  int budget = 30;  ///< candidate evaluations for the optimizers
  /// Called after each candidate (may be empty).
  std::function<void(size_t evaluated, const std::vector<double>& values, double mean)> progress;
};

struct Candidate {
  std::vector<double> values;  ///< one per TuneParam
  Stats objective;             ///< over the trials that ran
  size_t failures = 0;
};

struct TuneResult {
  std::string name;
  std::vector<Candidate> candidates;  ///< best first
};

/// Evaluates candidates and ranks them (failed trials rank a candidate last). Throws LoadError
/// for a bad scenario or parameter, UsageError when the objective is not a numeric summary key.
TuneResult RunTune(TuneSpec spec);

/// The --set overrides of a candidate.
std::vector<std::string> CandidateSets(const std::vector<TuneParam>& params,
                                       const std::vector<double>& values);
/// candidates.csv: rank, each parameter, objective mean, sd, ci95, n, failures.
std::string CandidatesCsv(const std::vector<TuneParam>& params, const TuneResult& result);
/// The top `limit` candidates as a table.
std::string CandidatesTable(const std::vector<TuneParam>& params, const TuneResult& result,
                            size_t limit);

}  // namespace swarm3d::scenarios
