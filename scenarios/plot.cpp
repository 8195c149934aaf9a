#include "scenarios/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "scenarios/output.h"

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

std::string Header(const fs::path& png, const std::string& title, const std::string& xlabel,
                   const std::string& ylabel) {
  return "set terminal pngcairo size 960,540 noenhanced font 'DejaVu Sans,11'\n"
         "set output " +
         GnuplotQuote(png.filename().string()) + "\nset title " + GnuplotQuote(title) +
         "\nset xlabel " + GnuplotQuote(xlabel) + "\nset ylabel " + GnuplotQuote(ylabel) +
         "\nset grid\n";
}

// writes the data and the script beside png, runs gnuplot, removes both
std::string Draw(const fs::path& png, const std::string& data, const std::string& script) {
  const std::string stem = png.stem().string();
  const fs::path dat = png.parent_path() / (std::string(".") + stem + ".dat");
  const fs::path gp = png.parent_path() / (std::string(".") + stem + ".gp");
  if (!HaveGnuplot())
    return "gnuplot is not installed (apt-get install gnuplot-nox); no " + png.filename().string();
  std::string error;
  try {
    WriteFileAtomic(dat, data);
    std::string text = script;
    const std::string marker = "DATA";
    for (size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, at)) {
      const std::string quoted = GnuplotQuote(dat.filename().string());
      text.replace(at, marker.size(), quoted);
      at += quoted.size();
    }
    WriteFileAtomic(gp, text);
    error = RunGnuplot(gp);
  } catch (const std::exception& e) {
    error = e.what();
  }
  std::error_code ec;
  fs::remove(dat, ec);
  fs::remove(gp, ec);
  if (!error.empty()) {
    fs::remove(png, ec);
    // the log names what gnuplot disliked; keep its first line, drop the file
    const fs::path log = gp.string() + ".log";
    std::ifstream in(log);
    std::string first;
    std::getline(in, first);
    fs::remove(log, ec);
    return error.substr(0, error.find(", see")) + (first.empty() ? "" : ": " + first);
  }
  return "";
}

}  // namespace

bool HaveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string RunGnuplot(const fs::path& script) {
  const fs::path log = script.string() + ".log";
  // paths as POSIX shell words: a quote in a user's folder name must not end the word
  const auto shell_word = [](const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
  };
  // in the script's folder, so the files it names are beside it and it can be rerun there
  const std::string command =
      "cd " + shell_word(script.parent_path().empty() ? "." : script.parent_path().string()) +
      " && gnuplot " + shell_word(script.filename().string()) + " >" +
      shell_word(log.filename().string()) + " 2>&1 </dev/null";
  if (std::system(command.c_str()) == 0) {
    std::error_code ec;
    fs::remove(log, ec);
    return "";
  }
  return "gnuplot failed, see " + log.string();
}

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    if (c == '\n') c = ' ';
    out += c;
  }
  return out + "'";
}

std::string PlotRun(const RunResult& run, const std::string& scenario_name, const fs::path& png) {
  const controllers::Headline& h = run.headline;
  const size_t first_algorithm = CommonColumns().size();
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(run.columns.begin(), run.columns.end(), name) -
                               run.columns.begin());
  };
  const size_t y = h.column.empty() ? first_algorithm : column(h.column);
  const size_t x = column(h.over_time ? "time_s" : "round");
  if (y >= run.columns.size() || x >= run.columns.size()) {
    return "no metric column to plot";
  }
  if (run.rows.empty()) return "no round was recorded; nothing to plot";

  // counts read best as steps
  bool counts = true;
  std::string data = "# " + run.columns[x] + " " + run.columns[y] + "\n";
  for (const auto& row : run.rows) {
    const double v = h.log_scale ? std::max(row[y], 1e-3) : row[y];
    counts = counts && v == std::floor(v);
    data += FormatNumber(row[x]) + " " + FormatNumber(v) + "\n";
  }
  const auto number = [&](const std::string& key) -> std::string {
    const controllers::SummaryValue* v = FindEntry(run.summary, key);
    if (v == nullptr) return "?";
    if (const auto* i = std::get_if<int64_t>(v)) return std::to_string(*i);
    return "?";
  };
  const std::string title = scenario_name + "  (seed " + number("seed") + ", trial " +
                            number("trial") + "): success " + (run.success ? "true" : "false") +
                            ", " + std::to_string(run.rounds) + " rounds, stop " + run.stop_reason;
  std::string script = Header(png, title, h.over_time ? "simulated time (s)" : "round",
                              h.label.empty() ? run.columns[y] : h.label);
  script += "set key off\n";
  if (h.log_scale) script += "set logscale y\n";
  if (std::isfinite(h.thesis_x)) {
    // the thesis's figure: a dashed red line with its label beside it
    const std::string at = FormatNumber(h.thesis_x);
    script += "set arrow from " + at + ", graph 0 to " + at +
              ", graph 1 nohead dashtype 2 lw 2 lc rgb '#c0392b'\n";
    // wide enough for the mark when the run was quicker than the thesis; the label on the
    // side of the line with more room
    const double x_max = std::max(run.rows.back()[x], 1.08 * h.thesis_x);
    const bool left_half = h.thesis_x < 0.55 * x_max;
    script += "set label " + GnuplotQuote(h.thesis_label) + " at " + at + ", graph 0.06 " +
              (left_half ? "left offset 0.6, 0" : "right offset -0.6, 0") + " tc rgb '#c0392b'\n";
    script += "set xrange [0:" + FormatNumber(x_max) + "]\n";
  }
  script += std::string("plot DATA using 1:2 with ") + (counts ? "steps" : "lines") +
            " lw 2 lc rgb '#1f6fb4'\n";
  return Draw(png, data, script);
}

std::string PlotTrials(const BatchResult& batch, const fs::path& png) {
  const std::string& key = batch.headline.summary_key;
  if (key.empty()) return "the algorithm names no per-trial figure to plot";
  // one block of (value, share) per variant, blank lines between (gnuplot's index)
  std::string data;
  std::string plot = "plot ";
  size_t plotted = 0;
  for (size_t v = 0; v < batch.variants.size(); ++v) {
    std::vector<double> xs;
    size_t never = 0, trials = 0;
    for (const TrialRecord& t : batch.trials) {
      if (t.variant != v) continue;
      ++trials;
      double x = 0.0;
      const controllers::SummaryValue* value = FindEntry(t.summary, key);
      if (!t.ok || value == nullptr || !NumericValue(*value, x) || IsNeverSentinel(key, x)) {
        ++never;
        continue;
      }
      xs.push_back(x);
    }
    std::sort(xs.begin(), xs.end());
    if (xs.empty()) continue;
    data += std::string("# variant ") + std::to_string(v) + "\n";
    for (size_t i = 0; i < xs.size(); ++i) {
      data += FormatNumber(xs[i]) + " " + FormatNumber(static_cast<double>(i + 1) / trials) + "\n";
    }
    data += "\n\n";
    std::string label = batch.variants[v].label.empty() ? "all trials" : batch.variants[v].label;
    label += std::string(" (") + std::to_string(xs.size()) + " of " + std::to_string(trials);
    if (never > 0) label += std::string(", ") + std::to_string(never) + " never";
    label += ")";
    plot += std::string(plotted > 0 ? ", " : "") + "DATA index " + std::to_string(plotted) +
            " using 1:2 with steps lw 2 title " + GnuplotQuote(label);
    ++plotted;
  }
  if (plotted == 0) return "no trial reported " + key + "; nothing to plot";
  std::string script =
      Header(png, batch.name + ": " + key + " across trials", key, "share of trials at most x");
  script += "set key bottom right\nset yrange [0:1.05]\n" + plot + "\n";
  return Draw(png, data, script);
}

}  // namespace swarm3d::scenarios
