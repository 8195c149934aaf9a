// `swarm3d run` (one scenario to its stop rule, outputs written atomically) and
// `swarm3d algorithms` (every algorithm with its parameters, defaults and docs).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "controllers/registry.h"
#include "scenarios/cli.h"
#include "scenarios/commands.h"
#include "scenarios/interrupt.h"
#include "scenarios/loader.h"
#include "scenarios/output.h"
#include "scenarios/output_dir.h"
#include "scenarios/run_folder.h"
#include "scenarios/runner.h"

namespace swarm3d::scenarios {
namespace {

constexpr char kRunHelp[] =
    "usage: swarm3d run FILE [options]\n"
    "Runs a scenario to its stop rule; writes DIR/metrics.csv (a row per round) and\n"
    "DIR/summary.json, each atomically.\n"
    "  --out DIR          output folder (default: the scenario's output.dir, else out/<name>/)\n"
    "  --seed N           the scenario's seed\n"
    "  --set KEY=VALUE    change any scenario key before validation, e.g. --set comms.range=30\n"
    "                     (repeatable; VALUE is YAML: 3, fixed_wing, [100, 100, 50])\n"
    "  --threads N        threads a tick's per-vehicle stages run on (default: the\n"
    "                     machine's cores, one fewer with frames: the renderer needs\n"
    "                     one); the results are the same for any N\n"
    "  --quiet            no progress on stderr\n"
    "  --frames           also render PNG frames into DIR/frames/\n"
    "  --frames-every N   a frame every N rounds (implies --frames)\n"
    "  --size WxH         frame size in pixels (default 1280x720)\n"
    "  --video            also encode DIR/run.mp4 with ffmpeg when installed (implies --frames)\n"
    "  --contact-sheet    also write DIR/frames.png: 12 evenly spaced frames with their rounds\n"
    "                     (implies --frames; the same as render.contact_sheet: true)\n"
    "  --plot             also plot the headline metric over the run into DIR/metrics.png\n"
    "                     (gnuplot; the same as render.plot: true)\n"
    "exit status: 0 done, 1 runtime error, 2 bad usage or scenario (then nothing is written),\n"
    "130 interrupted by SIGINT or SIGTERM (DIR then holds the run so far, stop_reason\n"
    "interrupted). DIR is written as a unit: a staging folder beside it is swapped in when\n"
    "complete, so DIR always holds one whole run; it must be new, empty or a swarm3d output.\n";

constexpr char kAlgorithmsHelp[] =
    "usage: swarm3d algorithms [--format table|json]\n"
    "Lists every algorithm a scenario's algorithm.name can be, with its parameters.\n";

/// Progress on stderr: one line rewritten in place on a terminal, else a line each time.
class ProgressLine {
 public:
  ProgressLine() : tty_(::isatty(STDERR_FILENO) == 1) {}
  void Show(const RunProgress& p) {
    char text[128];
    const double speed = p.wall_time_s > 0 ? p.sim_time_s / p.wall_time_s : 0.0;
    std::snprintf(text, sizeof(text), "round %llu  t = %.1f s  %.1fx real time",
                  static_cast<unsigned long long>(p.rounds), p.sim_time_s, speed);
    if (tty_) {
      std::fprintf(stderr, "\r%-60s", text);
      shown_ = true;
    } else {
      std::fprintf(stderr, "%s\n", text);
    }
    std::fflush(stderr);
  }
  void End() {
    if (shown_) std::fprintf(stderr, "\r%-60s\r", "");
  }

 private:
  bool tty_;
  bool shown_ = false;
};

// text for `swarm3d algorithms`

std::string KindName(const controllers::ParamSpec& spec) {
  switch (spec.kind) {
    case controllers::ParamKind::kBool:
      return "bool";
    case controllers::ParamKind::kInt:
      return "int";
    case controllers::ParamKind::kNumber:
      return "number";
    case controllers::ParamKind::kChoice:
      return "choice";
    case controllers::ParamKind::kNumberList:
      return "list";
  }
  return "?";
}

std::string ParamText(const controllers::ParamValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return FormatNumber(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<double>& v) const {
      std::string out = "[";
      for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + FormatNumber(v[i]);
      return out + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

std::string RangeText(const controllers::ParamSpec& spec) {
  if (spec.kind == controllers::ParamKind::kChoice) {
    std::string out;
    for (size_t i = 0; i < spec.choices.size(); ++i) out += (i ? "|" : "") + spec.choices[i];
    return out;
  }
  if (spec.kind == controllers::ParamKind::kBool) return "";
  const bool has_min = std::isfinite(spec.min);
  const bool has_max = std::isfinite(spec.max);
  if (has_min && has_max) {
    return std::string(spec.min_exclusive ? "(" : "[") + FormatNumber(spec.min) + ", " +
           FormatNumber(spec.max) + (spec.max_exclusive ? ")" : "]");
  }
  if (has_min) return (spec.min_exclusive ? "> " : ">= ") + FormatNumber(spec.min);
  if (has_max) return (spec.max_exclusive ? "< " : "<= ") + FormatNumber(spec.max);
  return "";
}

void PrintAlgorithmsTable(std::ostream& out) {
  // one line per parameter: "key (kind range, default value): doc"
  for (const auto& info : controllers::Algorithms()) {
    out << info.name << ": " << info.doc << '\n';
    for (const auto& spec : info.params) {
      const std::string range = RangeText(spec);
      out << "  " << spec.key << " (" << KindName(spec) << (range.empty() ? "" : " " + range)
          << ", default " << ParamText(spec.default_value) << "): " << spec.doc << '\n';
    }
  }
}

void PrintAlgorithmsJson(std::ostream& out) {
  JsonWriter json;
  json.BeginArray();
  for (const auto& info : controllers::Algorithms()) {
    json.BeginObject();
    json.Key("name");
    json.Value(info.name);
    json.Key("doc");
    json.Value(info.doc);
    json.Key("params");
    json.BeginArray();
    for (const auto& spec : info.params) {
      json.BeginObject();
      json.Key("key");
      json.Value(spec.key);
      json.Key("kind");
      json.Value(KindName(spec));
      json.Key("default");
      json.Variant(spec.default_value);
      json.Key("doc");
      json.Value(spec.doc);
      if (spec.kind == controllers::ParamKind::kChoice) {
        json.Key("choices");
        json.BeginArray();
        for (const auto& c : spec.choices) json.Value(c);
        json.EndArray();
      } else if (spec.kind != controllers::ParamKind::kBool) {
        // unbounded sides are null
        json.Key("min");
        json.Value(spec.min);
        json.Key("min_exclusive");
        json.Value(spec.min_exclusive);
        json.Key("max");
        json.Value(spec.max);
        json.Key("max_exclusive");
        json.Value(spec.max_exclusive);
      }
      json.EndObject();
    }
    json.EndArray();
    json.EndObject();
  }
  json.EndArray();
  out << json.str();
}

}  // namespace

int CmdRun(int argc, char** argv) {
  // arguments: options become --set overrides, so one validation path names every mistake
  std::string file;
  std::string out_dir;
  std::vector<std::string> sets;
  bool quiet = false;
  unsigned threads = 0;  // 0: DefaultRunThreads, once the scenario says whether frames are drawn
  try {
    ArgReader args(argc, argv);
    while (!args.Done()) {
      std::string value;
      if (args.Flag("--help") || args.Flag("-h")) {
        std::cout << kRunHelp;
        return 0;
      } else if (args.Value("--out", value)) {
        if (value.empty()) throw UsageError("--out needs a folder");
        out_dir = value;
      } else if (args.Value("--seed", value)) {
        sets.push_back("seed=" + std::to_string(ParseUint(value, "--seed")));
      } else if (args.Value("--set", value)) {
        ParseSet(value);
        sets.push_back(value);
      } else if (args.Flag("--quiet")) {
        quiet = true;
      } else if (args.Value("--threads", value)) {
        threads = ParseThreads(value);
      } else if (args.Flag("--frames")) {
        sets.push_back("render.enabled=true");
      } else if (args.Value("--frames-every", value)) {
        const uint64_t n = ParseUint(value, "--frames-every");
        if (n == 0) throw UsageError("--frames-every: must be >= 1 (got 0)");
        sets.push_back("render.enabled=true");
        sets.push_back("render.every_rounds=" + std::to_string(n));
        sets.push_back("render.every_seconds=0");
      } else if (args.Value("--size", value)) {
        int width = 0, height = 0;
        ParseSize(value, width, height);
        sets.push_back("render.size=[" + std::to_string(width) + ", " + std::to_string(height) +
                       "]");
      } else if (args.Flag("--video")) {
        sets.push_back("render.enabled=true");
        sets.push_back("render.video=true");
      } else if (args.Flag("--plot")) {
        sets.push_back("render.plot=true");
      } else if (args.Flag("--contact-sheet")) {
        sets.push_back("render.contact_sheet=true");
      } else {
        const std::string positional = args.Positional();
        if (!file.empty()) throw UsageError("unexpected argument " + positional);
        file = positional;
      }
    }
    if (file.empty()) throw UsageError("run needs a scenario FILE (see swarm3d run --help)");
  } catch (const UsageError& e) {
    std::cerr << "swarm3d run: " << e.what() << '\n';
    return 2;
  }

  // load and validate: a bad scenario writes nothing
  Scenario scenario;
  try {
    scenario = LoadScenarioFile(file, sets);
  } catch (const LoadError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
#ifndef SWARM3D_HAVE_RENDER
  if (scenario.render.enabled) {
    std::cerr << "swarm3d run: this swarm3d was built without the renderer; no frames\n";
    return 2;
  }
#endif

  // the run writes into a fresh staging folder beside the output folder, swapped into place
  // once complete: the folder holds one whole run, the previous or this one, whatever happens
  const std::filesystem::path dir = RunFolderPath(scenario, out_dir);
  const InterruptGuard interrupts;
  std::unique_ptr<RunFolder> folder;
  try {
    folder = std::make_unique<RunFolder>(dir);
  } catch (const std::exception& e) {
    std::cerr << "swarm3d run: " << e.what() << '\n';
    return 1;
  }

  // run
  RunOptions options;
  options.threads = threads > 0 ? threads : DefaultRunThreads(scenario.render.enabled);
  options.interrupt = &interrupts.flag();
  ProgressLine progress;
  if (!quiet) options.progress = [&progress](const RunProgress& p) { progress.Show(p); };
  RunResult result;
  try {
    result = RunScenario(scenario, folder->Options(options));
  } catch (const std::exception& e) {
    progress.End();
    std::cerr << "swarm3d run: " << scenario.name << " failed: " << e.what() << '\n';
    return 1;
  }
  progress.End();
  if (!result.video_message.empty() && !quiet) std::cerr << result.video_message << '\n';
  if (!result.sheet_message.empty()) std::cerr << "swarm3d run: " << result.sheet_message << '\n';

  // outputs, then the folder swapped into place
  try {
    const std::string why = folder->Commit(scenario, result);
    if (!why.empty()) std::cerr << "swarm3d run: " << why << '\n';
  } catch (const std::exception& e) {
    std::cerr << "swarm3d run: " << e.what() << '\n';
    return 1;
  }
  std::ostringstream line;
  line << "swarm3d: wrote " << DisplayDir(dir) << " (success "
       << (result.success ? "true" : "false") << ", " << result.rounds << " rounds, "
       << FormatNumber(std::round(result.sim_time_s * 100) / 100)
       << " s simulated, stop: " << result.stop_reason;
  if (result.frames_written > 0) line << ", " << result.frames_written << " frames";
  line << ")\n";
  std::cout << line.str();
  return result.stop_reason == "interrupted" ? 130 : 0;
}

int CmdAlgorithms(int argc, char** argv) {
  Format format = Format::kTable;
  try {
    ArgReader args(argc, argv);
    while (!args.Done()) {
      std::string value;
      if (args.Flag("--help") || args.Flag("-h")) {
        std::cout << kAlgorithmsHelp;
        return 0;
      } else if (args.Value("--format", value)) {
        format = ParseFormat(value);
      } else {
        throw UsageError("unexpected argument " + std::string(args.Peek()));
      }
    }
  } catch (const UsageError& e) {
    std::cerr << "swarm3d algorithms: " << e.what() << '\n';
    return 2;
  }
  if (format == Format::kJson) {
    PrintAlgorithmsJson(std::cout);
  } else {
    PrintAlgorithmsTable(std::cout);
  }
  return 0;
}

int ReportFailure(const std::exception& e) {
  if (dynamic_cast<const LoadError*>(&e) != nullptr) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  std::cerr << "swarm3d: " << e.what() << '\n';
  return dynamic_cast<const UsageError*>(&e) != nullptr ? 2 : 1;
}

}  // namespace swarm3d::scenarios
