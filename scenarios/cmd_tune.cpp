// `swarm3d tune FILE --param key=lo:hi[:steps]... --objective METRIC [--minimize|--maximize]
// --trials N [--method grid|nelder-mead|sbplx|cobyla] [--budget E] [--jobs J] [--set k=v]...`
#include <filesystem>
#include <iostream>

#include "scenarios/cli.h"
#include "scenarios/commands.h"
#include "scenarios/loader.h"
#include "scenarios/output.h"
#include "scenarios/output_dir.h"
#include "scenarios/tune.h"

namespace swarm3d::scenarios {
namespace {

constexpr const char* kTuneUsage =
    "usage: swarm3d tune FILE --param key.path=lo:hi[:steps]... --objective METRIC\n"
    "                    [--minimize|--maximize] [--trials N] [--method grid|nelder-mead|sbplx|cobyla]\n"
    "                    [--budget E] [--jobs J] [--set key.path=value]... [--out DIR]\n"
    "                    [--format table|json] [--quiet] [--threads T]\n"
    "Scores each candidate by the mean of summary.json's METRIC over N seeded trials (the same\n"
    "trials for every candidate). grid sweeps steps points per parameter (default 5); the others\n"
    "are NLopt's derivative-free optimizers, started mid-range, stopped after E evaluations.\n"
    "J trials at a time (default: the cores), each on T threads (default 1), same results.\n"
    "Writes DIR/candidates.csv (ranked) and DIR/best.yaml (default DIR out/<name>/tune/).\n";

std::string CandidatesJson(const std::vector<TuneParam>& params, const TuneResult& result,
                           const std::string& objective) {
  JsonWriter json;
  json.BeginObject();
  json.Key("scenario");
  json.Value(result.name);
  json.Key("objective");
  json.Value(objective);
  json.Key("candidates");
  json.BeginArray();
  for (const Candidate& c : result.candidates) {
    json.BeginObject();
    for (size_t i = 0; i < params.size(); ++i) {
      json.Key(params[i].key);
      json.Value(c.values[i]);
    }
    json.Key("mean");
    json.Value(c.objective.mean);
    json.Key("sd");
    json.Value(c.objective.sd);
    json.Key("n");
    json.Value(static_cast<int64_t>(c.objective.n));
    json.Key("failures");
    json.Value(static_cast<int64_t>(c.failures));
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  return json.str();
}

}  // namespace

int CmdTune(int argc, char** argv) {
  TuneSpec spec;
  std::string out_dir;
  Format format = Format::kTable;
  bool quiet = false;
  spec.jobs = DefaultJobs();
  try {
    ArgReader args(argc, argv);
    std::string value;
    while (!args.Done()) {
      if (args.Flag("--help") || args.Flag("-h")) {
        std::cout << kTuneUsage;
        return 0;
      } else if (args.Value("--param", value)) {
        spec.params.push_back(ParseTuneParam(value));
      } else if (args.Value("--objective", value)) {
        spec.objective = value;
      } else if (args.Flag("--minimize")) {
        spec.maximize = false;
      } else if (args.Flag("--maximize")) {
        spec.maximize = true;
      } else if (args.Value("--trials", value)) {
        spec.trials = ParseTrials(value);
      } else if (args.Value("--method", value)) {
        spec.method = ParseTuneMethod(value);
      } else if (args.Value("--budget", value)) {
        const uint64_t budget = ParseUint(value, "--budget");
        if (budget < 2 || budget > 100000) throw UsageError("--budget: must be in 2..100000");
        spec.budget = static_cast<int>(budget);
      } else if (args.Value("--jobs", value)) {
        spec.jobs = ParseJobs(value);
      } else if (args.Value("--threads", value)) {
        spec.threads = ParseThreads(value);
      } else if (args.Value("--set", value)) {
        ParseSet(value);
        spec.sets.push_back(value);
      } else if (args.Value("--out", value)) {
        if (value.empty()) throw UsageError("--out needs a folder");
        out_dir = value;
      } else if (args.Value("--format", value)) {
        format = ParseFormat(value);
      } else if (args.Flag("--quiet")) {
        quiet = true;
      } else if (spec.path.empty()) {
        spec.path = args.Positional();
      } else {
        throw UsageError("unexpected argument '" + std::string(args.Peek()) + "'");
      }
    }
    if (spec.path.empty()) throw UsageError("tune: no scenario FILE given");
    if (spec.params.empty()) throw UsageError("tune: at least one --param key=lo:hi is required");
    if (spec.objective.empty()) throw UsageError("tune: --objective METRIC is required");
  } catch (const UsageError& e) {
    std::cerr << "swarm3d: " << e.what() << "\n" << kTuneUsage;
    return 2;
  }
  if (!quiet) {
    spec.progress = [](size_t n, const std::vector<double>& values, double mean) {
      std::cerr << "tune: candidate " << n << " (";
      for (size_t i = 0; i < values.size(); ++i) std::cerr << (i ? ", " : "") << FormatNumber(values[i]);
      std::cerr << ") -> " << FormatNumber(mean) << "\n";
    };
  }
  try {
    const Scenario probe = LoadScenarioFile(spec.path, spec.sets);
    const std::filesystem::path dir =
        out_dir.empty() ? std::filesystem::path("out") / probe.name / "tune" : std::filesystem::path(out_dir);
    StagedOutputDir staged(dir);  // written as a unit, like run's and batch's
    const TuneResult result = RunTune(spec);
    WriteFileAtomic(staged.staging() / "candidates.csv", CandidatesCsv(spec.params, result));
    std::vector<std::string> best_sets = spec.sets;
    const auto candidate_sets = CandidateSets(spec.params, result.candidates.front().values);
    best_sets.insert(best_sets.end(), candidate_sets.begin(), candidate_sets.end());
    WriteFileAtomic(staged.staging() / "best.yaml", ScenarioYamlWithSets(spec.path, best_sets));
    staged.Commit();
    if (format == Format::kJson) {
      std::cout << CandidatesJson(spec.params, result, spec.objective);
    } else {
      std::cout << CandidatesTable(spec.params, result, 10);
    }
    if (!quiet) std::cerr << "swarm3d: wrote " << (dir / "candidates.csv").string() << " and best.yaml\n";
    return 0;
  } catch (const std::exception& e) {
    return ReportFailure(e);
  }
}

}  // namespace swarm3d::scenarios
