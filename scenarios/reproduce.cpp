#include "scenarios/reproduce.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "controllers/coverage.h"
#include "controllers/lattice.h"
#include "scenarios/batch.h"
#include "scenarios/cli.h"
#include "scenarios/commands.h"
#include "scenarios/loader.h"
#include "scenarios/output.h"
#include "scenarios/output_dir.h"
#include "scenarios/plot.h"
#include "scenarios/runner.h"

namespace swarm3d::scenarios {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// one line of a thesis table: a scenario file with overrides, and what the thesis reports for it
struct Row {
  std::string label;
  std::string file;
  std::vector<std::string> sets;
  double thesis = kNaN;     ///< the thesis's figure for this case (steps), NaN when it has none
  std::string thesis_text;  ///< how the thesis states it, when not a number
  double x = kNaN;          ///< plot abscissa (vehicles, targets)
  std::string series;       ///< plot series (e.g. "3 vehicles")
};

struct RowResult {
  Row row;
  VariantSummary summary;
  Stats rounds, seconds, extra;
};

struct Experiment {
  std::string id;
  std::string title;
  std::string claim;  ///< what the thesis says, one paragraph
  std::string rounds_key, seconds_key;
  std::string rounds_header = "rounds";  ///< what the rounds column counts (thesis-step columns)
  std::string extra_key, extra_header;  ///< one more metric column (may be empty)
  std::vector<Row> rows;
  std::function<std::string(const std::vector<RowResult>&)> remark;
  std::string plot;  ///< "" | "vs_vehicles" | "vs_targets"
};

// numbers for tables: whole numbers from 100 up, three significant digits below
std::string Fmt(double x, int digits = 3) {
  if (std::isnan(x)) return "n/a";
  char buf[64];
  if (std::fabs(x) >= 100.0 && digits <= 3) {
    std::snprintf(buf, sizeof buf, "%.0f", x);
  } else {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  }
  return buf;
}

std::string MeanSd(const Stats& s) {
  if (s.n == 0) return "n/a";
  return Fmt(s.mean) + " ± " + Fmt(s.sd, 2);
}

Stats StatsOf(const VariantSummary& v, const std::string& key) {
  for (const MetricStats& m : v.metrics) {
    if (m.metric == key) return m.stats;
  }
  return {};
}

// labels ordered by mean of the chosen statistic (cases without data last)
std::string Ranking(const std::vector<RowResult>& rows, Stats RowResult::*which) {
  std::vector<const RowResult*> order;
  for (const auto& r : rows) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [which](const RowResult* a, const RowResult* b) {
    const Stats& sa = a->*which;
    const Stats& sb = b->*which;
    if ((sa.n == 0) != (sb.n == 0)) return sa.n != 0;
    return sa.mean < sb.mean;
  });
  std::string text;
  for (const RowResult* r : order) text += (text.empty() ? "" : " < ") + r->row.label;
  return text;
}

std::string ThesisRanking(const std::vector<RowResult>& rows) {
  std::vector<const RowResult*> order;
  for (const auto& r : rows) {
    if (!std::isnan(r.row.thesis)) order.push_back(&r);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const RowResult* a, const RowResult* b) { return a->row.thesis < b->row.thesis; });
  std::string text;
  for (const RowResult* r : order) text += (text.empty() ? "" : " < ") + r->row.label;
  return text;
}

// the sentence every ranked table ends with: thesis order, ours by rounds, ours by seconds
std::string RankingRemark(const std::vector<RowResult>& rows) {
  const std::string thesis = ThesisRanking(rows);
  const std::string by_rounds = Ranking(rows, &RowResult::rounds);
  const std::string by_seconds = Ranking(rows, &RowResult::seconds);
  std::string text;
  if (!thesis.empty()) text += "Thesis order (fewest steps first): " + thesis + ". ";
  text += "Ours by steps: " + by_rounds + "; by simulated seconds: " + by_seconds + ". ";
  if (!thesis.empty()) {
    text += by_rounds == thesis ? "The order by steps matches the thesis. "
                                : "The order by steps differs from the thesis. ";
  }
  if (by_rounds != by_seconds) {
    text += "Ranking by seconds differs from ranking by steps: a step is one move of every "
            "vehicle, and moves differ in length (a long jump is one round but many seconds). ";
  }
  return text;
}

std::string RatioRemark(const std::vector<RowResult>& rows) {
  std::string text;
  for (const auto& r : rows) {
    if (std::isnan(r.row.thesis) || r.rounds.n == 0) continue;
    text += r.row.label + " " + Fmt(r.rounds.mean / r.row.thesis, 2) + "×; ";
  }
  if (text.empty()) return "";
  return "Our mean steps relative to the thesis's: " + text +
         "both count moves of every sensor after the common grid is built (our consensus rounds "
         "and, for coverage, the one round a first claim waits for its answer are not moves the "
         "thesis counts: a claim is flown in the round after it is made, and the next claim is "
         "made in that same round). A ratio far from 1 is then a difference in behaviour: it "
         "comes from choices the thesis leaves open (the spreading rule, the neighbourhood, "
         "detection along the path, step-length parameters, region size; DESIGN.md), and the "
         "thesis gives its figures without a spread. ";
}

// a search experiment: rounds and seconds to the agents' stop, one more column (default: was
// every stop correct)
Experiment SearchExperiment(std::string id, std::string title, std::string claim,
                            std::string extra_key = "stop_correct",
                            std::string extra_header = "stop correct") {
  Experiment x;
  x.id = std::move(id);
  x.title = std::move(title);
  x.claim = std::move(claim);
  // the thesis stops a search when every target has been seen by some sensor (the union), and
  // counts the steps of the search itself, after the common grid
  x.rounds_key = "search_steps";
  x.rounds_header = "search steps (rounds after consensus to the last first sighting)";
  x.seconds_key = "seconds_to_find_all";
  x.extra_key = std::move(extra_key);
  x.extra_header = std::move(extra_header);
  return x;
}

std::vector<Experiment> Experiments() {
  std::vector<Experiment> e;
  {
    Experiment x;
    x.id = "coverage";
    x.title = "Complete sensing coverage on four grids (ch. 2, Table comp1)";
    x.claim = "100 sensors; vertices / steps to full coverage: truncated octahedron 100 / 17, cube "
              "172 / 28, hexagonal prism 140 / 23, rhombic dodecahedron 142 / 22.";
    x.rounds_key = "spreading_steps";
    x.rounds_header = "spreading steps (rounds after consensus to full coverage)";
    x.seconds_key = "seconds_to_full";
    x.extra_key = "occupancy";
    x.extra_header = "final occupancy";
    // the thesis's steps, as the coverage plots mark them
    const auto steps = [](controllers::GridKind grid) {
      return static_cast<double>(controllers::ThesisCoverageSteps(grid));
    };
    using controllers::GridKind;
    x.rows = {{"truncated octahedron", "coverage_truncated_octahedron.yaml", {},
               steps(GridKind::kTruncatedOctahedron), "", kNaN, ""},
              {"cube", "coverage_cube.yaml", {}, steps(GridKind::kCube), "", kNaN, ""},
              {"hexagonal prism", "coverage_hexagonal_prism.yaml", {},
               steps(GridKind::kHexagonalPrism), "", kNaN, ""},
              {"rhombic dodecahedron", "coverage_rhombic_dodecahedron.yaml", {},
               steps(GridKind::kRhombicDodecahedron), "", kNaN, ""}};
    x.remark = [](const std::vector<RowResult>& rows) { return RatioRemark(rows) + RankingRemark(rows); };
    e.push_back(x);
  }
  {
    Experiment x = SearchExperiment("grid_search", "Grid search: truncated octahedral vs cubic grid (ch. 3)",
                                    "Search on the truncated octahedral grid takes about 28 % less time than on the cubic grid.");
    x.rows = {{"truncated octahedron", "search_truncated_octahedron.yaml", {}, kNaN, "about 28 % shorter", kNaN, ""},
              {"cube", "search_cube.yaml", {}, kNaN, "baseline", kNaN, ""}};
    x.remark = [](const std::vector<RowResult>& rows) {
      const RowResult& to = rows[0];
      const RowResult& cube = rows[1];
      if (to.rounds.n == 0 || cube.rounds.n == 0) return std::string("Not enough finished trials to compare. ");
      return "Truncated octahedral search is " + Fmt(100.0 * (1.0 - to.rounds.mean / cube.rounds.mean), 3) +
             " % shorter than cubic in search steps and " + Fmt(100.0 * (1.0 - to.seconds.mean / cube.seconds.mean), 3) +
             " % in seconds (negative: longer; thesis: about 28 % shorter). A TO step is longer than a "
             "cube step, so seconds favour TO less than steps do. The advantage depends on the "
             "neighbourhood rule (DESIGN.md: between about 20 % and 40 %) and the spread over trials "
             "is large; the scenarios name the rule they use. ";
    };
    e.push_back(x);
  }
  {
    Experiment x = SearchExperiment("sensors", "Grid search time against the number of vehicles (ch. 3)",
                                    "More sensors find the targets faster, with diminishing returns (1, 2, 8, 14 sensors).");
    for (int n : {1, 2, 8, 14}) {
      x.rows.push_back({std::to_string(n) + " vehicles", "search_truncated_octahedron.yaml",
                        {"vehicles.count=" + std::to_string(n)}, kNaN, "falls with n", double(n), "grid search"});
    }
    x.remark = [](const std::vector<RowResult>& rows) {
      bool falling = true;
      for (size_t i = 1; i < rows.size(); ++i) {
        if (rows[i].rounds.n == 0 || rows[i - 1].rounds.n == 0 || rows[i].rounds.mean >= rows[i - 1].rounds.mean) falling = false;
      }
      return std::string(falling ? "Search time falls with every added group of vehicles. "
                                 : "Search time does not fall monotonically over these cases. ") +
             "Steps saved per vehicle group added: 1→2 saves " + Fmt(rows[0].rounds.mean - rows[1].rounds.mean) +
             ", 8→14 saves " + Fmt(rows[2].rounds.mean - rows[3].rounds.mean) + " steps. ";
    };
    x.plot = "vs_vehicles";
    e.push_back(x);
  }
  {
    Experiment x = SearchExperiment("failure", "Grid search with a failing vehicle (ch. 3)",
                                    "With one of six sensors failing mid-search, the others still find all three targets.",
                                    "targets_found", "targets found");
    x.rows = {{"6 vehicles, 1 fails", "search_failure.yaml", {}, kNaN, "all targets found", kNaN, ""}};
    x.remark = [](const std::vector<RowResult>& rows) {
      return "All targets found in " + std::to_string(rows[0].summary.successes) + " of " +
             std::to_string(rows[0].summary.trials) + " trials. ";
    };
    e.push_back(x);
  }
  {
    Experiment x = SearchExperiment("comm_range", "Grid search against the communication range (ch. 3)",
                                    "A larger R_c shortens the search, up to a point (R_c/3, R_c, 3R_c).");
    // the file's own R_c (60 m) and the two variants it documents; 20 m is just above the
    // 17.9 m the TO grid's neighbours need, so the consensus can still converge (10 m cannot)
    x.rows = {{"R_c/3 = 20 m", "search_comm_range.yaml", {"comms.range=20"}, kNaN, "slowest", kNaN, ""},
              {"R_c = 60 m", "search_comm_range.yaml", {"comms.range=60"}, kNaN, "", kNaN, ""},
              {"3R_c = 180 m", "search_comm_range.yaml", {"comms.range=180"}, kNaN, "fastest, gain levels off", kNaN, ""}};
    x.remark = [](const std::vector<RowResult>& rows) { return RankingRemark(rows); };
    e.push_back(x);
  }
  {
    Experiment x = SearchExperiment("levy_methods", "Search methods on sparse static targets (ch. 4 table)",
                                    "Mean search time, sparse targets: Lévy 1300, grid Lévy 87, grid normal 125, neighbouring 300 steps.",
                                    "path_length_to_stop_m", "path to stop (m)");
    x.rows = {{"Lévy", "levy_compare_levy.yaml", {}, 1300, "", kNaN, ""},
              {"grid Lévy", "levy_compare_grid_levy.yaml", {}, 87, "", kNaN, ""},
              {"grid normal", "levy_compare_grid_normal.yaml", {}, 125, "", kNaN, ""},
              {"neighbouring", "levy_compare_neighbouring.yaml", {}, 300, "", kNaN, ""}};
    x.remark = [](const std::vector<RowResult>& rows) { return RatioRemark(rows) + RankingRemark(rows); };
    e.push_back(x);
  }
  const std::pair<const char*, const char*> kMethods[] = {
      {"grid_levy", "grid Lévy"}, {"levy", "Lévy"}, {"grid_normal", "grid normal"},
      {"neighbouring", "neighbouring"}};
  // per vehicle count (or target count), is grid Lévy the fastest of the four methods?
  auto clustered_remark = [](const std::vector<RowResult>& rows) {
    std::map<double, std::vector<const RowResult*>> by_x;
    for (const auto& r : rows) by_x[r.row.x].push_back(&r);
    int wins = 0;
    std::string text;
    for (const auto& [x, group] : by_x) {
      const RowResult* best = nullptr;
      for (const RowResult* r : group) {
        if (r->rounds.n > 0 && (best == nullptr || r->rounds.mean < best->rounds.mean)) best = r;
      }
      if (best == nullptr) continue;
      if (best->row.series == "grid Lévy") ++wins;
      text += Fmt(x) + ": " + best->row.series + "; ";
    }
    return "Fastest method by steps at each point — " + text + "grid Lévy fastest at " +
           std::to_string(wins) + " of " + std::to_string(by_x.size()) +
           " points (the thesis: grid Lévy fastest at every point). ";
  };
  {
    Experiment x = SearchExperiment("clustered_vehicles", "Four methods on 4 clustered targets with 3, 5 and 7 vehicles (ch. 4, Fig. comp10)",
                                    "Grid-based Lévy flight finds four clustered targets faster than the other three "
                                    "methods with 3, 5 and 7 sensors (10 trials each; figures only, no table).");
    for (const auto& [method, label] : kMethods) {
      for (int n : {3, 5, 7}) {
        x.rows.push_back({std::string(label) + ", " + std::to_string(n) + " vehicles", "levy_clustered.yaml",
                          {"algorithm.method=" + std::string(method), "vehicles.count=" + std::to_string(n),
                           "targets.static.count=4"},
                          kNaN, std::string(method) == "grid_levy" ? "fastest" : "", double(n), label});
      }
    }
    x.remark = clustered_remark;
    x.plot = "vs_vehicles";
    e.push_back(x);
  }
  {
    Experiment x = SearchExperiment("clustered_targets", "Four methods on 4, 6 and 8 clustered targets with 3 vehicles (ch. 4, Fig. comp11)",
                                    "With three sensors, grid-based Lévy flight finds 4, 6 and 8 clustered targets in the "
                                    "least time of the four methods.");
    for (const auto& [method, label] : kMethods) {
      for (int t : {4, 6, 8}) {
        x.rows.push_back({std::string(label) + ", " + std::to_string(t) + " targets", "levy_clustered.yaml",
                          {"algorithm.method=" + std::string(method), "vehicles.count=3",
                           "targets.static.count=" + std::to_string(t)},
                          kNaN, std::string(method) == "grid_levy" ? "fastest" : "", double(t), label});
      }
    }
    x.remark = clustered_remark;
    x.plot = "vs_targets";
    e.push_back(x);
  }
  {
    Experiment x = SearchExperiment("moving", "Moving targets: grid Lévy vs Lévy (ch. 5)",
                                    "Two sensors find two moving targets (27 steps in the run shown); grid Lévy beats Lévy.");
    x.rows = {{"grid Lévy", "moving_targets.yaml", {"algorithm.method=grid_levy"}, 27, "", kNaN, ""},
              {"Lévy", "moving_targets.yaml", {"algorithm.method=levy"}, kNaN, "slower", kNaN, ""},
              {"grid Lévy, 2 of 4 fail", "moving_failure.yaml", {}, kNaN, "still finds both", kNaN, ""}};
    x.remark = [](const std::vector<RowResult>& rows) {
      const bool grid_wins = rows[0].rounds.n > 0 && rows[1].rounds.n > 0 && rows[0].rounds.mean < rows[1].rounds.mean;
      const bool grid_wins_s = rows[0].seconds.n > 0 && rows[1].seconds.n > 0 && rows[0].seconds.mean < rows[1].seconds.mean;
      return std::string("Grid Lévy ") + (grid_wins ? "beats" : "does not beat") + " Lévy by steps and " +
             (grid_wins_s ? "beats" : "does not beat") + " it by seconds. " + RatioRemark({rows[0]});
    };
    e.push_back(x);
  }
  {
    Experiment x;
    x.id = "formation";
    x.title = "3D formation building of nonholonomic vehicles (ch. 6)";
    x.claim = "Formations of 6 (edge, random), 4 (regular tetrahedron) and 5 (3D) robots converge, "
              "named and anonymous; the errors go to 0 and the headings agree.";
    x.rounds_key = "";
    x.seconds_key = "time_to_converge_s";
    x.extra_key = "max_error_m";
    x.extra_header = "final max error (m)";
    x.rows = {{"edge, 6", "formation_edge_6.yaml", {}, kNaN, "converges", kNaN, ""},
              {"random, 6", "formation_random_6.yaml", {}, kNaN, "converges", kNaN, ""},
              {"tetrahedron, 4", "formation_tetrahedron_4.yaml", {}, kNaN, "converges", kNaN, ""},
              {"3D, 5", "formation_3d_5.yaml", {}, kNaN, "converges", kNaN, ""},
              {"anonymous, 6", "formation_anonymous_6.yaml", {}, kNaN, "converges", kNaN, ""},
              {"anonymous, 5", "formation_anonymous_5.yaml", {}, kNaN, "converges", kNaN, ""}};
    x.remark = [](const std::vector<RowResult>& rows) {
      std::string text;
      for (const auto& r : rows) {
        text += r.row.label + ": converged in " + std::to_string(r.summary.successes) + "/" +
                std::to_string(r.summary.trials) + "; ";
      }
      return "Converged trials — " + text;
    };
    e.push_back(x);
  }
  return e;
}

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
  const auto rows = controllers::CompareGrids(s.world.region, s.world.sensing.range_m, set);
  const std::map<controllers::GridKind, int> thesis = {
      {controllers::GridKind::kTruncatedOctahedron, 100}, {controllers::GridKind::kCube, 172},
      {controllers::GridKind::kHexagonalPrism, 140}, {controllers::GridKind::kRhombicDodecahedron, 142}};
  const engine::Vec3 size = s.world.region.Size();
  std::string md = "Vertices of each grid in the coverage scenarios' region (" + Fmt(size.x) + " × " +
                   Fmt(size.y) + " × " + Fmt(size.z) + " m, R_s = " + Fmt(s.world.sensing.range_m) +
                   " m, set `" + (set == controllers::VertexSet::kInside ? "inside" : "covering") +
                   "`), from `swarm3d grids`:\n\n| grid | vertices (thesis) | vertices (ours) | "
                   "ratio to TO (thesis) | ratio to TO (ours) | volumetric quotient |\n|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    md += "| " + std::string(controllers::GridName(r.kind)) + " | " + std::to_string(thesis.at(r.kind)) +
          " | " + std::to_string(r.vertices) + " | " + Fmt(thesis.at(r.kind) / 100.0) + " | " +
          Fmt(r.ratio_to_truncated_octahedron) + " | " + Fmt(r.volumetric_quotient, 4) + " |\n";
  }
  return md + "\n";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> ReproduceExperiments() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& x : Experiments()) out.emplace_back(x.id, x.title);
  return out;
}

std::string RunReproduce(const ReproduceSpec& spec) {
  // the report's folder is written as a unit, like a run's: staged beside it, swapped in whole
  StagedOutputDir staged(spec.out_dir);
  const std::filesystem::path& out = staged.staging();
  const std::filesystem::path plots = out / "plots";
  EnsureWritableDir(plots);
  const bool gnuplot = HaveGnuplot();

  std::string md = "# swarm3d: the thesis's experiments, reproduced\n\n";
  md += "Generated by `swarm3d reproduce --trials " + std::to_string(spec.trials) + "` (swarm3d " +
        SWARM3D_VERSION + "). Each case ran " + std::to_string(spec.trials) +
        " seeded trials (trial t uses the scenario's seed with trial index t), so the same command "
        "gives the same numbers. *Rounds* are the thesis's *steps* (one move of every vehicle, "
        "then one exchange of messages); *seconds* are simulated seconds, as our vehicles fly "
        "each move under their speed and turn-rate limits. Means are ± one standard deviation, "
        "over the trials that reached the event (a trial that never did is counted in the "
        "success column, not in the mean).\n\n";
  if (!gnuplot) md += "_gnuplot is not installed, so this report has no plots (apt-get install gnuplot-nox)._\n\n";

  JsonWriter json;
  json.BeginObject();
  json.Key("version");
  json.Value(SWARM3D_VERSION);
  json.Key("trials");
  json.Value(static_cast<int64_t>(spec.trials));
  json.Key("experiments");
  json.BeginObject();
  for (const Experiment& x : Experiments()) {
    if (!spec.only.empty() && std::find(spec.only.begin(), spec.only.end(), x.id) == spec.only.end()) continue;
    if (spec.progress) spec.progress("reproduce: " + x.title);
    std::vector<RowResult> results;
    for (const Row& row : x.rows) {
      BatchSpec batch;
      batch.path = spec.scenario_dir + "/" + row.file;
      batch.sets = row.sets;
      batch.variants = {Variant{}};
      batch.trials = spec.trials;
      batch.jobs = spec.jobs;
      const BatchResult br = RunBatch(batch);
      RowResult r;
      r.row = row;
      r.summary = SummarizeBatch(br).front();
      r.rounds = StatsOf(r.summary, x.rounds_key);
      r.seconds = StatsOf(r.summary, x.seconds_key);
      r.extra = StatsOf(r.summary, x.extra_key);
      for (const TrialRecord& t : br.trials) {
        if (!t.ok) throw std::runtime_error(row.file + " trial " + std::to_string(t.trial) + " failed: " + t.error);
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
            (x.rounds_key.empty() ? std::string("—") : MeanSd(r.rounds)) + " | " + MeanSd(r.seconds) +
            " | " + MeanSd(r.extra) + " | " + std::to_string(r.summary.successes) + "/" +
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
        json.EndObject();
      }
      json.Key("successes");
      json.Value(static_cast<int64_t>(r.summary.successes));
      json.Key("trials");
      json.Value(static_cast<int64_t>(r.summary.trials));
      json.EndObject();
    }
    json.EndArray();
    md += "\n" + x.remark(results) + "\n\n";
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
  staged.Commit();
  return md;
}

int CmdReproduce(int argc, char** argv) {
  static const char* kUsage =
      "usage: swarm3d reproduce [--trials N] [--jobs J] [--out DIR] [--only ID[,ID...]]\n"
      "                         [--scenarios DIR] [--format table|json] [--quiet]\n"
      "Runs the thesis's experiments (N seeded trials per case, default 20) and writes\n"
      "DIR/REPORT.md (default out/reproduce/) with each thesis table beside ours, results.json,\n"
      "and plots/*.png when gnuplot is installed. Experiment ids:\n";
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
    const std::string report = RunReproduce(spec);
    if (format == Format::kJson) {
      std::ifstream in(std::filesystem::path(spec.out_dir) / "results.json");
      std::cout << in.rdbuf();
    } else if (!quiet) {
      std::cerr << "swarm3d: wrote " << spec.out_dir << "/REPORT.md\n";
    }
    return 0;
  } catch (const std::exception& e) {
    return ReportFailure(e);
  }
}

}  // namespace swarm3d::scenarios
