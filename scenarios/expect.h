// Checks seeded runs of a scenario against its `expect:` block: each expectation passes or fails
// with the figure that failed beside its bound and the trial to rerun.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scenarios/batch.h"
#include "scenarios/scenario.h"

namespace swarm3d::scenarios {

/// The verdict on one expectation.
struct ExpectationResult {
  const Expectation* expectation = nullptr;
  bool passed = false;
  /// What was measured, e.g. "rounds_to_full mean = 45.2" or "collisions = 2".
  std::string figure;
  /// The bound it was held to, e.g. "max 40" or "expected 0".
  std::string bound;
  /// Where, e.g. " over 10 trials" or " in trial 4, 2 of 10 trials fail" ("" for one trial).
  std::string where;
  /// The trial that shows the failure best (first failing, or the worst value), if any.
  std::optional<uint64_t> rerun_trial;

  /// "figure (bound) where".
  std::string Text() const { return figure + " (" + bound + ")" + where; }
};

/// The verdict on a scenario's trials.
struct ExpectOutcome {
  bool passed = false;
  std::vector<ExpectationResult> results;  ///< one per expectation, in the block's order
  /// Trials that threw: "trial 3 (seed 1): <error>". Any makes the outcome fail.
  std::vector<std::string> errors;
  std::optional<uint64_t> first_error_trial;
};

/// Holds `trials` (the scenario's seeds, in trial order) to every expectation of `spec`.
ExpectOutcome CheckExpectations(const ExpectSpec& spec, std::span<const TrialRecord> trials);

/// A summary value as one number: bools as 0/1, a time-to-event "never" (−1) as +∞; NaN for
/// text, lists and missing keys.
double ExpectedNumber(const controllers::Summary& summary, const std::string& key);

/// The p-quantile of xs (linear between order statistics; +∞ values sort last). xs non-empty.
double Quantile(std::vector<double> xs, double p);

}  // namespace swarm3d::scenarios
