// `swarm3d check PATH... [--jobs J] [--set k=v]... [--junit FILE] [--format table|json]
// [--quiet]`: every scenario with an `expect:` block as a test; one line per case, exit 0/1/2.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <set>

#include "scenarios/check.h"
#include "scenarios/cli.h"
#include "scenarios/commands.h"
#include "scenarios/loader.h"
#include "scenarios/output.h"

namespace swarm3d::scenarios {
namespace {

constexpr const char* kCheckUsage =
    "usage: swarm3d check PATH... [--jobs J] [--set key.path=value]... [--junit FILE]\n"
    "                     [--format table|json] [--quiet]\n"
    "Runs every scenario with an expect: block among the files and folders given (a folder:\n"
    "every *.yaml and *.yml below it), each over its expect.seeds trials, J runs at a time\n"
    "(default: the number of cores), and holds the runs to the expectations. Prints one line\n"
    "per case: PASS, or FAIL with the figures beside their bounds and the command that reruns\n"
    "the failing trial. --junit FILE also writes a JUnit XML report for CI.\n"
    "exit status: 0 every case passes, 1 an expectation fails or a run fails, 2 bad usage or a\n"
    "scenario that does not load (then nothing runs).\n";

}  // namespace

int CmdCheck(int argc, char** argv) {
  std::vector<std::string> paths;
  std::vector<std::string> sets;
  std::string junit_path;
  Format format = Format::kTable;
  bool quiet = false;
  unsigned jobs = DefaultJobs();
  try {
    ArgReader args(argc, argv);
    std::string value;
    while (!args.Done()) {
      if (args.Flag("--help") || args.Flag("-h")) {
        std::cout << kCheckUsage;
        return 0;
      } else if (args.Value("--jobs", value)) {
        jobs = ParseJobs(value);
      } else if (args.Value("--set", value)) {
        ParseSet(value);
        sets.push_back(value);
      } else if (args.Value("--junit", value)) {
        if (value.empty()) throw UsageError("--junit needs a file");
        junit_path = value;
      } else if (args.Value("--format", value)) {
        format = ParseFormat(value);
      } else if (args.Flag("--quiet")) {
        quiet = true;
      } else {
        paths.push_back(args.Positional());
      }
    }
    if (paths.empty()) throw UsageError("check: no scenario file or folder given");
  } catch (const UsageError& e) {
    std::cerr << "swarm3d: " << e.what() << "\n" << kCheckUsage;
    return 2;
  }

  try {
    // load every file first: a scenario that does not load stops the check before any run
    const std::vector<std::string> files = FindScenarioFiles(paths);
    const std::set<std::string> named(paths.begin(), paths.end());
    CheckSpec spec;
    spec.jobs = jobs;
    bool bad = false;
    size_t without = 0;
    for (const std::string& file : files) {
      try {
        Warnings warnings;
        Scenario scenario = LoadScenarioFile(file, sets, &warnings);
        for (const std::string& w : warnings) std::cerr << w << '\n';
        if (!scenario.expect.present()) {
          if (named.count(file) != 0) {
            std::cerr << file << ": no expect: block, nothing to check\n";
            bad = true;
          }
          ++without;
          continue;
        }
        spec.cases.push_back({file, sets, std::move(scenario)});
      } catch (const LoadError& e) {
        std::cerr << e.what() << '\n';
        bad = true;
      }
    }
    if (bad) return 2;
    if (spec.cases.empty()) {
      std::cerr << "swarm3d: check: no scenario with an expect: block among " << files.size()
                << " file(s)\n";
      return 2;
    }
    // the report's folder must take a file before the runs start
    if (!junit_path.empty()) {
      const std::filesystem::path parent = std::filesystem::path(junit_path).parent_path();
      EnsureWritableDir(parent.empty() ? std::filesystem::path(".") : parent);
      if (std::filesystem::is_directory(junit_path)) {
        throw UsageError("--junit " + junit_path + ": is a folder, not a file");
      }
    }
    if (!quiet) {
      spec.progress = [](size_t done, size_t total, double elapsed_s) {
        PrintPoolProgress("check", "runs", done, total, elapsed_s);
      };
    }

    const auto start = std::chrono::steady_clock::now();
    const std::vector<CaseResult> results = RunCheck(spec);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    size_t failed = 0;
    for (const CaseResult& c : results) failed += c.outcome.passed ? 0 : 1;
    if (format == Format::kJson) {
      std::cout << CheckJson(results);
    } else {
      for (const CaseResult& c : results) std::cout << CaseLine(c) << '\n';
      std::cout << "check: " << results.size() - failed << " passed, " << failed << " failed";
      if (without > 0) std::cout << " (" << without << " file(s) without expect: skipped)";
      std::cout << '\n';
    }
    if (!junit_path.empty()) WriteFileAtomic(junit_path, JUnitXml(results, wall_s));
    return failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    return ReportFailure(e);
  }
}

}  // namespace swarm3d::scenarios
