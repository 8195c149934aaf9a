#include "scenarios/reproduce.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "controllers/lattice.h"
#include "scenarios/batch.h"
#include "scenarios/batch_resume.h"
#include "scenarios/cli.h"
#include "scenarios/commands.h"
#include "scenarios/interrupt.h"
#include "scenarios/loader.h"
#include "scenarios/output.h"
#include "scenarios/output_dir.h"
#include "scenarios/plot.h"
#include "scenarios/reproduce_cases.h"
#include "scenarios/reproduce_text.h"
#include "scenarios/runner.h"

namespace swarm3d::scenarios {
namespace {

using reproduce::Experiment;
using reproduce::Fmt;
using reproduce::MeanCi;
using reproduce::Row;
using reproduce::RowResult;
using reproduce::StatsOf;

std::string PlotHeader(const std::filesystem::path& png, const std::string& title) {
  return "set terminal pngcairo size 900,560 enhanced font 'DejaVu Sans,11'\n"
         "set output " + GnuplotQuote(png.filename().string()) + "\nset title " + GnuplotQuote(title) +
         "\nset grid\nset key top right\n";
}

// search time against vehicles or targets, rounds on the left axis and seconds on the right
std::string PlotExperiment(const Experiment& x, const std::vector<RowResult>& rows,
                           const std::filesystem::path& plots) {
  std::map<std::string, std::vector<const RowResult*>> series;
  std::vector<std::string> order;
  for (const auto& r : rows) {
    if (!series.count(r.row.series)) order.push_back(r.row.series);
    series[r.row.series].push_back(&r);
  }
  std::string script = PlotHeader(plots / (x.id + ".png"), x.title);
  script += std::string("set xlabel '") + (x.plot == "vs_vehicles" ? "vehicles" : "targets") +
            "'\nset ylabel 'rounds to stop (mean ± sd)'\nset y2label 'seconds to stop'\nset ytics nomirror\nset y2tics\n";
  std::string plot = "plot ";
  for (size_t i = 0; i < order.size(); ++i) {
    const std::filesystem::path data = plots / (x.id + "_" + std::to_string(i) + ".dat");
    std::string text = "# x rounds_mean rounds_sd seconds_mean seconds_sd\n";
    for (const RowResult* r : series[order[i]]) {
      text += Fmt(r->row.x, 8) + " " + Fmt(r->rounds.mean, 8) + " " + Fmt(r->rounds.sd, 8) + " " +
              Fmt(r->seconds.mean, 8) + " " + Fmt(r->seconds.sd, 8) + "\n";
    }
    WriteFileAtomic(data, text);
    const std::string name = GnuplotQuote(data.filename().string());
    plot += std::string(i ? ", " : "") + name + " using 1:2:3 with yerrorlines lw 2 title " +
            GnuplotQuote(order[i] + " (rounds)") + ", " + name +
            " using 1:4 axes x1y2 with linespoints dt 2 title " + GnuplotQuote(order[i] + " (seconds)");
  }
  script += plot + "\n";
  const std::filesystem::path gp = plots / (x.id + ".gp");
  WriteFileAtomic(gp, script);
  return RunGnuplot(gp);
}

// the largest formation error over time, one seeded run per formation scenario
std::string PlotFormationErrors(const Experiment& x, const std::string& dir,
                                const std::filesystem::path& plots) {
  std::string script = PlotHeader(plots / "formation_errors.png", "Largest formation error over time (trial 0)");
  script += "set xlabel 'time (s)'\nset ylabel 'max |e_{ij}| (m)'\nset logscale y\n";
  std::string plot = "plot ";
  for (size_t i = 0; i < x.rows.size(); ++i) {
    Scenario s = LoadScenarioFile(dir + "/" + x.rows[i].file, x.rows[i].sets, nullptr);
    s.render.enabled = false;
    RunOptions options;
    options.allow_frames = false;
    const RunResult run = RunScenario(s, options);
    const auto time_col = std::find(run.columns.begin(), run.columns.end(), "time_s") - run.columns.begin();
    const auto err_col = std::find(run.columns.begin(), run.columns.end(), "max_error_m") - run.columns.begin();
    if (err_col == static_cast<long>(run.columns.size())) return "no max_error_m column in " + x.rows[i].file;
    std::string text = "# time_s max_error_m\n";
    for (const auto& row : run.rows) text += Fmt(row[time_col], 8) + " " + Fmt(std::max(row[err_col], 1e-3), 8) + "\n";
    const std::filesystem::path data = plots / ("formation_" + std::to_string(i) + ".dat");
    WriteFileAtomic(data, text);
    plot += std::string(i ? ", " : "") + GnuplotQuote(data.filename().string()) +
            " using 1:2 with lines lw 2 title " + GnuplotQuote(x.rows[i].label);
  }
  script += plot + "\n";
  const std::filesystem::path gp = plots / "formation_errors.gp";
  WriteFileAtomic(gp, script);
  return RunGnuplot(gp);
}

std::string GridTable(const std::string& dir) {
  const Scenario s = LoadScenarioFile(dir + "/coverage_truncated_octahedron.yaml", {}, nullptr);
  controllers::VertexSet set = controllers::VertexSet::kInside;
  if (s.algorithm.params.Has("set") && s.algorithm.params.Choice("set") == "covering") {
    set = controllers::VertexSet::kCovering;
  }
  // the runs' grids land anywhere within a cell, so the counts are means over random origins
  constexpr uint32_t kOffsets = 300;
  const auto rows = controllers::CompareGrids(s.world.region, s.world.sensing.range_m, set, kOffsets);
  const std::map<controllers::GridKind, int> thesis = {
      {controllers::GridKind::kTruncatedOctahedron, 100}, {controllers::GridKind::kCube, 172},
      {controllers::GridKind::kHexagonalPrism, 140}, {controllers::GridKind::kRhombicDodecahedron, 142}};
  const engine::Vec3 size = s.world.region.Size();
  std::string md = "Vertices of each grid in the coverage scenarios' region (" + Fmt(size.x) + " × " +
                   Fmt(size.y) + " × " + Fmt(size.z) + " m, R_s = " + Fmt(s.world.sensing.range_m) +
                   " m, set `" + (set == controllers::VertexSet::kInside ? "inside" : "covering") +
                   "`), mean ± sd over " + std::to_string(kOffsets) +
                   " random grid origins, as the runs see the grid (`swarm3d grids --offsets " +
                   std::to_string(kOffsets) + "`):\n\n| grid | vertices (thesis) | vertices (ours) | "
                   "ratio to TO (thesis) | ratio to TO (ours) | volumetric quotient |\n|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    md += "| " + std::string(controllers::GridName(r.kind)) + " | " + std::to_string(thesis.at(r.kind)) +
          " | " + Fmt(r.vertices_mean) + " ± " + Fmt(r.vertices_sd, 2) + " | " + Fmt(thesis.at(r.kind) / 100.0) +
          " | " + Fmt(r.ratio_mean) + " | " + Fmt(r.volumetric_quotient, 4) + " |\n";
  }
  return md + "\n";
}

// the experiments that run more trials than the others, e.g. ", grid_search 100"
std::string ScaledTrials(uint64_t trials) {
  std::string text;
  for (const Experiment& x : reproduce::Experiments()) {
    if (x.trials_scale > 1) text += ", " + x.id + " " + std::to_string(trials * x.trials_scale);
  }
  return text;
}

// a case's folder name: its index and its label in lower case, e.g. "01-cube"
std::string CaseFolder(size_t index, const std::string& label) {
  char prefix[24];  // room for any size_t, so the name is never cut
  std::snprintf(prefix, sizeof prefix, "%02zu-", index);
  std::string name = prefix;
  for (const char c : label) {
    const bool word = std::isalnum(static_cast<unsigned char>(c)) != 0;
    if (word) {
      name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (name.back() != '-') {
      name += '-';
    }
  }
  while (name.back() == '-') name.pop_back();
  return name;
}

// Runs one case in its batch folder under `batches`: with resume, first from what that folder
// holds, else from the finished report's copy of it
BatchResult RunCase(const ReproduceSpec& spec, BatchSpec batch, const std::filesystem::path& batches,
                    const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path dir = batches / folder;
  fs::create_directories(dir.parent_path());
  const fs::path finished = fs::path(spec.out_dir) / "batches" / folder;
  bool resume = false;
  if (spec.resume) {
    if (!fs::exists(dir / "batch.json") && fs::exists(finished / "batch.json")) {
      fs::copy(finished, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
    resume = fs::exists(dir / "batch.json");
  }
  batch.interrupt = spec.interrupt;
  const uint64_t trials = batch.trials;
  return RunBatchInFolder(std::move(batch), dir, resume, false, [&](size_t kept) {
    if (spec.progress) {
      spec.progress("reproduce:   " + folder + ": kept " + std::to_string(kept) + " of " +
                    std::to_string(trials) + " trials");
    }
  });
}

}  // namespace

std::filesystem::path BatchesDir(const std::filesystem::path& out_dir) {
  std::filesystem::path dir = out_dir;
  if (dir.filename().empty()) dir = dir.parent_path();
  return dir.string() + ".batches";
}

std::vector<std::pair<std::string, std::string>> ReproduceExperiments() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& x : reproduce::Experiments()) out.emplace_back(x.id, x.title);
  return out;
}

std::string RunReproduce(const ReproduceSpec& spec) {
  // the report's folder is written as a unit, like a run's: staged beside it, swapped in whole
  StagedOutputDir staged(spec.out_dir);
  const std::filesystem::path& out = staged.staging();
  const std::filesystem::path plots = out / "plots";
  EnsureWritableDir(plots);
  const bool gnuplot = HaveGnuplot();
  // every case's trials, kept beside the report while it runs (what resume reads after a kill)
  const std::filesystem::path batches = BatchesDir(spec.out_dir);
  if (!spec.resume && std::filesystem::exists(batches)) {
    // hours of trials are never thrown away unasked
    throw std::runtime_error(DisplayDir(batches) +
                             " holds the trials of a reproduce that did not finish: continue it "
                             "with --resume, or remove the folder to start again");
  }
  std::filesystem::create_directories(batches);

  std::string md = "# swarm3d: the thesis's experiments, reproduced\n\n";
  md += "Generated by `swarm3d reproduce --trials " + std::to_string(spec.trials) + "` (swarm3d " +
        SWARM3D_VERSION + "). Each case ran " + std::to_string(spec.trials) +
        " seeded trials" + ScaledTrials(spec.trials) +
        " (trial t uses the scenario's seed with trial index t), so the same command gives the "
        "same numbers. The *steps* columns count what the thesis's steps count: rounds in which "
        "every vehicle moves once and then exchanges messages, after the common grid is agreed "
        "(coverage: `spreading_steps`, from the end of consensus to full coverage; search: "
        "`search_steps`, from the end of consensus to the round the last target was first seen "
        "by any vehicle). *Seconds* are simulated seconds, as our vehicles fly each move under "
        "their speed and turn-rate limits, physical and avoiding each other. Every figure is the "
        "mean with its 95 % confidence interval (Student t) in brackets, over the trials that "
        "reached the event (a trial that never did is counted in the success column, not in the "
        "mean); differences use Welch's interval, percentages the delta method's.\n\n";
  if (!gnuplot) md += "_gnuplot is not installed, so this report has no plots (apt-get install gnuplot-nox)._\n\n";

  JsonWriter json;
  json.BeginObject();
  json.Key("version");
  json.Value(SWARM3D_VERSION);
  json.Key("trials");
  json.Value(static_cast<int64_t>(spec.trials));
  json.Key("experiments");
  json.BeginObject();
  for (const Experiment& x : reproduce::Experiments()) {
    if (!spec.only.empty() && std::find(spec.only.begin(), spec.only.end(), x.id) == spec.only.end()) continue;
    if (spec.progress) spec.progress("reproduce: " + x.title);
    std::vector<RowResult> results;
    for (size_t k = 0; k < x.rows.size(); ++k) {
      const Row& row = x.rows[k];
      BatchSpec batch;
      batch.path = spec.scenario_dir + "/" + row.file;
      batch.sets = row.sets;
      batch.variants = {Variant{}};
      batch.trials = spec.trials * x.trials_scale;
      batch.jobs = spec.jobs;
      const BatchResult br = RunCase(spec, batch, batches, x.id + "/" + CaseFolder(k, row.label));
      if (!br.Complete()) {
        throw ReproduceInterrupted("interrupted in " + x.id + ", " + row.label + "; " +
                                   DisplayDir(batches) +
                                   " holds the trials done: continue with the same command and "
                                   "--resume");
      }
      RowResult r;
      r.row = row;
      r.summary = SummarizeBatch(br).front();
      r.rounds = StatsOf(r.summary, x.rounds_key);
      r.seconds = StatsOf(r.summary, x.seconds_key);
      r.extra = StatsOf(r.summary, x.extra_key);
      for (const TrialRecord& t : br.trials) {
        if (!t.ok) throw std::runtime_error(row.file + " trial " + std::to_string(t.trial) + " failed: " + t.error);
        const double contacts = MetricOf(t, "collisions");
        const double gap_m = MetricOf(t, "min_separation_m");
        if (!std::isnan(contacts)) r.contacts += contacts;
        if (!std::isnan(gap_m) && !(gap_m >= r.closest_gap_m)) r.closest_gap_m = gap_m;
        r.timeout_trials += MetricOf(t, "round_timeouts") > 0 ? 1 : 0;
        const double agreed = MetricOf(t, "grids_agreed");
        if (!std::isnan(agreed)) {
          ++r.grid_trials;
          r.grids_agreed += agreed > 0 ? 1 : 0;
        }
      }
      results.push_back(r);
    }

    md += "## " + x.title + "\n\n**Thesis:** " + x.claim + "\n\n";
    if (x.id == "coverage") md += GridTable(spec.scenario_dir);
    md += "| case | scenario | thesis | " + x.rounds_header + " | seconds | " + x.extra_header +
          " | success | trials |\n";
    md += "|---|---|---|---|---|---|---|---|\n";
    json.Key(x.id);
    json.BeginArray();
    for (const RowResult& r : results) {
      std::string file = r.row.file;
      for (const auto& s : r.row.sets) file += " `--set " + s + "`";
      const std::string thesis = !std::isnan(r.row.thesis) ? Fmt(r.row.thesis) + " steps" : r.row.thesis_text;
      md += "| " + r.row.label + " | " + file + " | " + thesis + " | " +
            (x.rounds_key.empty() ? std::string("—") : MeanCi(r.rounds)) + " | " + MeanCi(r.seconds) +
            " | " + MeanCi(r.extra) + " | " + std::to_string(r.summary.successes) + "/" +
            std::to_string(r.summary.trials) + " | " + std::to_string(r.summary.trials) + " |\n";
      json.BeginObject();
      json.Key("case");
      json.Value(r.row.label);
      json.Key("thesis");
      json.Value(r.row.thesis);
      const std::pair<const char*, const Stats*> stats[] = {{"rounds", &r.rounds}, {"seconds", &r.seconds}, {"extra", &r.extra}};
      for (const auto& [name, st] : stats) {
        json.Key(name);
        json.BeginObject();
        json.Key("n");
        json.Value(static_cast<int64_t>(st->n));
        json.Key("mean");
        json.Value(st->mean);
        json.Key("sd");
        json.Value(st->sd);
        json.Key("ci95_low");
        json.Value(st->ci95_low);
        json.Key("ci95_high");
        json.Value(st->ci95_high);
        json.Key("median");
        json.Value(st->median);
        json.EndObject();
      }
      json.Key("successes");
      json.Value(static_cast<int64_t>(r.summary.successes));
      json.Key("trials");
      json.Value(static_cast<int64_t>(r.summary.trials));
      json.EndObject();
    }
    json.EndArray();
    std::string remark = x.remark(results);
    while (!remark.empty() && remark.back() == ' ') remark.pop_back();
    md += "\n" + remark + " " + KeptRemark(results) + "\n\n";
    if (gnuplot && !x.plot.empty()) {
      const std::string err = PlotExperiment(x, results, plots);
      md += err.empty() ? "![" + x.title + "](plots/" + x.id + ".png)\n\n" : "_Plot: " + err + "_\n\n";
    }
    if (gnuplot && x.id == "formation") {
      const std::string err = PlotFormationErrors(x, spec.scenario_dir, plots);
      md += err.empty() ? "![formation errors](plots/formation_errors.png)\n\n" : "_Plot: " + err + "_\n\n";
    }
  }
  json.EndObject();
  json.EndObject();
  WriteFileAtomic(out / "REPORT.md", md);
  WriteFileAtomic(out / "results.json", json.str());
  std::filesystem::rename(batches, out / "batches");
  staged.Commit();
  return md;
}

int CmdReproduce(int argc, char** argv) {
  static const char* kUsage =
      "usage: swarm3d reproduce [--trials N] [--jobs J] [--out DIR] [--only ID[,ID...]]\n"
      "                         [--scenarios DIR] [--format table|json] [--quiet] [--resume]\n"
      "Runs the thesis's experiments (N seeded trials per case, default 50; some, named in the\n"
      "report, run a multiple of N) and writes\n"
      "DIR/REPORT.md (default out/reproduce/) with each thesis table beside ours, results.json,\n"
      "batches/ (every case's trials.csv) and plots/*.png when gnuplot is installed. The cases'\n"
      "trials are kept in DIR.batches/ while it runs; after a kill, or SIGINT/SIGTERM (exit\n"
      "status 130), the same command with --resume runs only the missing trials (it also keeps\n"
      "DIR/batches/ cases whose file, --set and trials are unchanged). Experiment ids:\n";
  ReproduceSpec spec;
  spec.scenario_dir = SWARM3D_SCENARIO_DIR;
  spec.jobs = DefaultJobs();
  Format format = Format::kTable;
  bool quiet = false;
  try {
    ArgReader args(argc, argv);
    std::string value;
    while (!args.Done()) {
      if (args.Flag("--help") || args.Flag("-h")) {
        std::cout << kUsage;
        for (const auto& [id, title] : ReproduceExperiments()) std::cout << "  " << id << ": " << title << "\n";
        return 0;
      } else if (args.Value("--trials", value)) {
        spec.trials = ParseTrials(value);
      } else if (args.Value("--jobs", value)) {
        spec.jobs = ParseJobs(value);
      } else if (args.Value("--out", value)) {
        spec.out_dir = value;
      } else if (args.Value("--scenarios", value)) {
        spec.scenario_dir = value;
      } else if (args.Value("--only", value)) {
        std::stringstream ss(value);
        for (std::string id; std::getline(ss, id, ',');) {
          bool known = false;
          for (const auto& [eid, title] : ReproduceExperiments()) known = known || eid == id;
          if (!known) throw UsageError("--only: unknown experiment '" + id + "' (see --help)");
          spec.only.push_back(id);
        }
      } else if (args.Value("--format", value)) {
        format = ParseFormat(value);
      } else if (args.Flag("--quiet")) {
        quiet = true;
      } else if (args.Flag("--resume")) {
        spec.resume = true;
      } else {
        throw UsageError("unexpected argument '" + std::string(args.Peek()) + "'");
      }
    }
  } catch (const UsageError& e) {
    std::cerr << "swarm3d: " << e.what() << "\n" << kUsage;
    return 2;
  }
  if (!std::filesystem::is_directory(spec.scenario_dir)) {
    std::cerr << "swarm3d: scenario folder " << spec.scenario_dir
              << " not found (pass --scenarios DIR)\n";
    return 2;
  }
  if (!quiet) spec.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  try {
    const InterruptGuard interrupts;
    spec.interrupt = &interrupts.flag();
    const std::string report = RunReproduce(spec);
    if (format == Format::kJson) {
      std::ifstream in(std::filesystem::path(spec.out_dir) / "results.json");
      std::cout << in.rdbuf();
    } else if (!quiet) {
      std::cerr << "swarm3d: wrote " << spec.out_dir << "/REPORT.md\n";
    }
    return 0;
  } catch (const ReproduceInterrupted& e) {
    std::cerr << "swarm3d reproduce: " << e.what() << "\n";
    return 130;
  } catch (const std::exception& e) {
    return ReportFailure(e);
  }
}

}  // namespace swarm3d::scenarios
