// Many seeded trials of one scenario: variants from --vary, a pool of worker threads whose
// results never depend on the number of workers, per-trial records and per-variant statistics.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "controllers/algorithm.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scenarios/stats.h"

namespace swarm3d::scenarios {

/// One combination of --vary values, as --set overrides.
struct Variant {
  std::string label;              ///< "comms.range=10 algorithm.grid=cube", "" for the base
  std::vector<std::string> sets;  ///< key=value overrides
};

/// The cartesian product of "key=v1,v2,..." specs, in the order given (the first varies slowest).
/// No spec gives one variant with an empty label. Throws UsageError on a malformed spec.
std::vector<Variant> ExpandVariants(const std::vector<std::string>& vary);

/// One trial's outcome. A failed trial keeps its error message; it is never dropped.
struct TrialRecord {
  bool done = false;  ///< run (or read back by --resume); false: not run, the batch was stopped
  size_t variant = 0;
  uint64_t trial = 0;
  uint64_t seed = 0;
  bool ok = false;
  std::string error;
  controllers::Summary summary;
};

struct BatchSpec {
  std::string path;               ///< scenario file
  std::vector<std::string> sets;  ///< --set overrides for every variant
  std::vector<Variant> variants;  ///< at least one
  uint64_t trials = 10;
  unsigned jobs = 1;
  unsigned threads = 1;  ///< per trial (RunOptions::threads); results are the same for any count
  /// Called from the calling thread about twice a second with trials done / total (may be empty).
  std::function<void(size_t done, size_t total, double elapsed_s)> progress;
  /// Runs one trial; RunScenario without frames unless replaced (tests inject failures here).
  std::function<RunResult(const Scenario&)> run;
  /// When set and it becomes true, no more trials start and the running ones stop at their next
  /// tick; those are not done (the result then holds only the finished trials).
  const std::atomic<bool>* interrupt = nullptr;
  /// Trials already done (read back by --resume): kept as they are and not run again.
  std::vector<TrialRecord> prior;
  /// Called from the calling thread with the trials done so far, every checkpoint_every_s of
  /// wall time while trials run (may be empty): what lets --resume continue after a kill.
  std::function<void(const struct BatchResult& partial)> checkpoint;
  double checkpoint_every_s = 30.0;
};

struct BatchResult {
  std::string name;  ///< the scenario's name
  std::vector<Variant> variants;
  std::vector<TrialRecord> trials;  ///< variant-major, trial-minor, whatever the job count
  controllers::Headline headline;   ///< what the algorithm's runs plot
  /// In an MPI job stopped early: the trials that were running, each "trial T (seed S) on rank
  /// R" (empty otherwise).
  std::vector<std::string> unfinished;
  /// Every trial done (false after an interrupt).
  bool Complete() const;
  size_t DoneCount() const;
};

/// Loads every variant first (a LoadError stops the batch before any trial runs; warnings are
/// the caller's to print), then runs trials × variants on `jobs` threads. Trial t of a scenario
/// runs with world.trial = base + t. spec.prior trials are kept, not run; a prior record that
/// is not a trial of this batch (variant, trial index or seed) throws std::runtime_error.
BatchResult RunBatch(const BatchSpec& spec);

/// The scenario of every variant (spec.sets, then the variant's), frames off: what RunBatch runs.
std::vector<Scenario> LoadBatchVariants(const std::string& path,
                                        const std::vector<std::string>& sets,
                                        const std::vector<Variant>& variants);
/// Runs job `job` of a batch (variant job / trials, trial index job % trials past the variant's
/// world.trial) with `run` (RunScenario when empty). A run cut short by options.interrupt gives a
/// record that is not done; a run that throws, a done record with the error.
TrialRecord RunBatchTrial(const std::vector<Scenario>& variants, uint64_t trials, size_t job,
                          const RunOptions& options,
                          const std::function<RunResult(const Scenario&)>& run);
/// How a batch runs its trials: no frames, stopped by `interrupt` (may be null), on `threads`.
RunOptions BatchRunOptions(const std::atomic<bool>* interrupt, unsigned threads = 1);

struct MetricStats {
  std::string metric;
  Stats stats;
};

struct VariantSummary {
  std::string label;
  size_t trials = 0;
  size_t failures = 0;   ///< trials that threw
  size_t successes = 0;  ///< trials whose summary says success
  std::vector<MetricStats> metrics;
};

/// Statistics of every numeric summary entry (bools as 0/1), per variant. wall_time_s and the
/// identifying keys (seed, trial) are left out so results are identical run to run.
std::vector<VariantSummary> SummarizeBatch(const BatchResult& result);

/// trials.csv: variant, trial, seed, ok, error, then every numeric summary entry.
std::string TrialsCsv(const BatchResult& result);
/// summary.json of a batch: per variant, per metric n, mean, sd, median, min, max, ci95.
std::string BatchSummaryJson(const BatchResult& result, const std::vector<VariantSummary>& s);
/// A fixed-width table of the same, for the terminal.
std::string BatchTable(const std::vector<VariantSummary>& summaries);

/// The summary entry named key, or nullptr.
const controllers::SummaryValue* FindEntry(const controllers::Summary& summary,
                                           const std::string& key);
/// The numeric value of a summary entry (bool as 0/1), or false for strings and lists.
bool NumericValue(const controllers::SummaryValue& value, double& out);
/// True for the "never happened" value (−1) of a time-to-event key (rounds_to_*, seconds_to_*,
/// time_to_*), which statistics skip.
bool IsNeverSentinel(const std::string& key, double value);
/// The numeric summary entry `key` of a record, or NaN when missing, non-numeric, failed or a
/// never-happened sentinel.
double MetricOf(const TrialRecord& record, const std::string& key);

}  // namespace swarm3d::scenarios
