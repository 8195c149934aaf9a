// `swarm3d batch FILE --trials N [--jobs J] [--set k=v]... [--vary k=v1,v2,...]... [--out DIR]
// [--format table|json] [--quiet] [--plot] [--resume]`: seeded trials in a worker pool,
// trials.csv + summary.json + batch.json, continued after an interrupt or a kill by --resume.
#include <filesystem>
#include <iostream>

#include "scenarios/batch.h"
#include "scenarios/batch_resume.h"
#include "scenarios/cli.h"
#include "scenarios/interrupt.h"
#include "scenarios/commands.h"
#include "scenarios/loader.h"
#include "scenarios/output.h"
#include "scenarios/output_dir.h"
#include "scenarios/plot.h"

namespace swarm3d::scenarios {
namespace {

constexpr const char* kBatchUsage =
    "usage: swarm3d batch FILE --trials N [--jobs J] [--set key.path=value]...\n"
    "                     [--vary key.path=v1,v2,...]... [--out DIR] [--format table|json] [--quiet]\n"
    "                     [--plot] [--resume] [--checkpoint SECONDS] [--threads T]\n"
    "Runs N seeded trials (trial t uses the scenario's seed with trial index t) of every variant,\n"
    "J at a time (default: the number of cores), each on T threads (default 1); results are\n"
    "identical whatever J and T.\n"
    "Writes DIR/trials.csv and DIR/summary.json (default DIR out/<name>/batch/); --plot also\n"
    "DIR/trials.png, the distribution of the headline figure across trials (gnuplot).\n"
    "DIR/batch.json says what was asked and how far it got: every 30 s (--checkpoint) of a batch,\n"
    "and on SIGINT\n"
    "or SIGTERM (exit status 130), DIR is rewritten whole with the trials done so far; --resume\n"
    "runs only the missing ones (same FILE, --trials, --set and --vary), and the folder ends\n"
    "byte-identical to an uninterrupted batch's.\n";

}  // namespace

int CmdBatch(int argc, char** argv) {
  BatchSpec spec;
  std::vector<std::string> vary;
  std::string out_dir;
  Format format = Format::kTable;
  bool quiet = false;
  bool plot = false;
  bool resume = false;
  bool have_trials = false;
  spec.jobs = DefaultJobs();
  try {
    ArgReader args(argc, argv);
    std::string value;
    while (!args.Done()) {
      if (args.Flag("--help") || args.Flag("-h")) {
        std::cout << kBatchUsage;
        return 0;
      } else if (args.Value("--trials", value)) {
        spec.trials = ParseTrials(value);
        have_trials = true;
      } else if (args.Value("--jobs", value)) {
        spec.jobs = ParseJobs(value);
      } else if (args.Value("--threads", value)) {
        spec.threads = ParseThreads(value);
      } else if (args.Value("--set", value)) {
        ParseSet(value);
        spec.sets.push_back(value);
      } else if (args.Value("--vary", value)) {
        vary.push_back(value);
      } else if (args.Value("--out", value)) {
        if (value.empty()) throw UsageError("--out needs a folder");
        out_dir = value;
      } else if (args.Value("--format", value)) {
        format = ParseFormat(value);
      } else if (args.Flag("--quiet")) {
        quiet = true;
      } else if (args.Flag("--plot")) {
        plot = true;
      } else if (args.Flag("--resume")) {
        resume = true;
      } else if (args.Value("--checkpoint", value)) {
        spec.checkpoint_every_s = ParseNumber(value, "--checkpoint");
        if (!(spec.checkpoint_every_s > 0)) throw UsageError("--checkpoint must be > 0 seconds");
      } else if (spec.path.empty()) {
        spec.path = args.Positional();
      } else {
        throw UsageError("unexpected argument '" + std::string(args.Peek()) + "'");
      }
    }
    if (spec.path.empty()) throw UsageError("batch: no scenario FILE given");
    if (!have_trials) throw UsageError("batch: --trials N is required");
    spec.variants = ExpandVariants(vary);
    if (spec.trials > kMaxTrials / spec.variants.size()) {
      throw UsageError("batch: " + std::to_string(spec.variants.size()) + " variants x " +
                       std::to_string(spec.trials) + " trials is more than " +
                       std::to_string(kMaxTrials) + " runs");
    }
  } catch (const UsageError& e) {
    std::cerr << "swarm3d: " << e.what() << "\n" << kBatchUsage;
    return 2;
  }
  if (!quiet) {
    spec.progress = [](size_t done, size_t total, double elapsed_s) {
      PrintPoolProgress("batch", "trials", done, total, elapsed_s);
    };
  }

  BatchResult result;
  try {
    // the output folder must be writable before hours of trials run; it is written as a unit
    // (a staging folder swapped in when complete), so it never mixes two batches
    const Scenario probe = LoadScenarioFile(spec.path, spec.sets);
    const std::filesystem::path dir =
        out_dir.empty() ? std::filesystem::path("out") / probe.name / "batch" : std::filesystem::path(out_dir);
    { const StagedOutputDir writable(dir); }
    const InterruptGuard interrupts;
    spec.interrupt = &interrupts.flag();
    result = RunBatchInFolder(spec, dir, resume, plot, [&](size_t kept) {
      if (quiet) return;
      std::cerr << "swarm3d batch: resuming " << DisplayDir(dir) << ": " << kept
                << " trials done, " << spec.variants.size() * spec.trials - kept << " to run\n";
    });
    if (!result.Complete()) {
      // under MPI, the trials that were still running (on a rank that died, or being stopped)
      for (const std::string& t : result.unfinished) {
        std::cerr << "swarm3d batch: " << t << " did not finish\n";
      }
      std::cerr << "swarm3d batch: interrupted after " << result.DoneCount() << " of "
                << result.trials.size() << " trials; " << DisplayDir(dir)
                << " holds them; continue with the same command and --resume\n";
      return 130;
    }
    const std::vector<VariantSummary> summaries = SummarizeBatch(result);
    std::cout << (format == Format::kJson ? BatchSummaryJson(result, summaries)
                                          : BatchTable(summaries));
    size_t failures = 0;
    for (const TrialRecord& t : result.trials) {
      if (t.ok) continue;
      ++failures;
      std::cerr << "swarm3d: trial " << t.trial << " (seed " << t.seed << ", variant '"
                << result.variants[t.variant].label << "') failed: " << t.error << "\n";
    }
    if (!quiet) std::cerr << "swarm3d: wrote " << (dir / "trials.csv").string() << " and summary.json\n";
    return failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    return ReportFailure(e);
  }
}

}  // namespace swarm3d::scenarios
