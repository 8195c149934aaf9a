// `swarm3d check`: scenario files with an `expect:` block as tests. Finds them under files and
// folders, runs every case's seeds on a pool of threads, holds the runs to the expectations, and
// reports one line per case, a JUnit XML file or JSON.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scenarios/batch.h"
#include "scenarios/expect.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"

namespace swarm3d::scenarios {

/// The scenario files under `paths`: each file as given, then every *.yaml and *.yml below each
/// folder (recursively, in sorted order, hidden entries skipped). Throws UsageError for a path
/// that does not exist.
std::vector<std::string> FindScenarioFiles(const std::vector<std::string>& paths);

/// One scenario with an `expect:` block, as loaded.
struct CheckCase {
  std::string path;
  std::vector<std::string> sets;  ///< the --set overrides it was loaded with
  Scenario scenario;
};

/// One case's runs and verdict.
struct CaseResult {
  const CheckCase* check = nullptr;
  std::vector<TrialRecord> trials;  ///< in trial order
  ExpectOutcome outcome;
  double wall_time_s = 0.0;  ///< summed over its trials
};

struct CheckSpec {
  std::vector<CheckCase> cases;
  unsigned jobs = 1;
  /// Called from the calling thread with runs done / total (may be empty).
  std::function<void(size_t done, size_t total, double elapsed_s)> progress;
  /// Runs one trial; RunScenario without frames unless replaced (tests inject failures here).
  std::function<RunResult(const Scenario&)> run;
};

/// Runs every case's trials (world.trial + 0 … seeds − 1), `jobs` at a time over all cases, and
/// checks each case. The verdicts never depend on `jobs`.
std::vector<CaseResult> RunCheck(const CheckSpec& spec);

/// The trials a case ran, as "trial 0" or "trials 0-9".
std::string TrialsText(const CaseResult& c);
/// The command that reruns a case's trial, e.g. "swarm3d run scenarios/a.yaml --set trial=3".
std::string RerunCommand(const CaseResult& c, uint64_t trial);
/// "PASS  path  …" or "FAIL  path  figure (bound); …  rerun: …", one line.
std::string CaseLine(const CaseResult& c);
/// A JUnit XML report: one testcase per case, failing figures in the failure message.
std::string JUnitXml(const std::vector<CaseResult>& results, double wall_time_s);
/// The same as JSON: per case its verdict, every expectation's figure and bound, errors.
std::string CheckJson(const std::vector<CaseResult>& results);

}  // namespace swarm3d::scenarios
