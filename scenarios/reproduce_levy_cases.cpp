// The experiments of thesis ch. 4 (Lévy flight search: the sparse table, the clustered figures,
// the readings the chapter leaves open) and ch. 5 (moving targets) for `swarm3d reproduce`.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/reproduce_text.h"

namespace swarm3d::scenarios::reproduce {

Experiment LevyMethodsExperiment() {
  Experiment x = SearchExperiment(
      "levy_methods", "Search methods on sparse static targets (ch. 4 table)",
      "Mean search time, sparse targets: Lévy 1300, grid Lévy 87, grid normal 125, neighbouring "
      "300 steps.",
      "path_length_to_stop_m", "path to stop (m)");
  x.rows = {{"Lévy", "levy_compare_levy.yaml", {}, 1300, "", kNaN, ""},
            {"grid Lévy", "levy_compare_grid_levy.yaml", {}, 87, "", kNaN, ""},
            {"grid normal", "levy_compare_grid_normal.yaml", {}, 125, "", kNaN, ""},
            {"neighbouring", "levy_compare_neighbouring.yaml", {}, 300, "", kNaN, ""}};
  x.remark = [](const std::vector<RowResult>& rows) {
    std::string text = VersusThesis(rows) + OrderRemark(rows);
    std::string per_step;
    for (const auto& r : rows) {
      if (!Known(r.extra) || !Known(r.rounds) || r.rounds.mean <= 0.0) continue;
      per_step += (per_step.empty() ? "" : ", ") + r.row.label + " " +
                  Fmt(r.extra.mean / (r.rounds.mean + StatsOf(r.summary, "consensus_rounds").mean));
    }
    if (!per_step.empty()) {
      text += "Metres flown per round, consensus included (path to stop over rounds): " + per_step +
              ". A continuous Lévy step is one flight of a drawn length, so its steps and "
              "the grid methods' neighbour moves are different units; the next table measures the "
              "shorter l_min that the thesis's 1300 suggests. ";
    }
    return text;
  };
  return x;
}

namespace {

// the readings table's rows: the scenarios' reading first in each family, then the others
constexpr size_t kGridLevyBase = 0;  // at vertices, prefers unvisited, α 2; rows 1–5 vary one each
constexpr size_t kGridNormalBase = 6;
constexpr size_t kLevyBase = 8;  // continuous Lévy, l_min 5 m

// "label +52.2 steps [-107, 212], not told apart": a row's mean search steps minus its family's
// base row's, with Welch's interval
std::string AgainstBase(const RowResult& r, const RowResult& base) {
  const Interval d = Difference(r.rounds, base.rounds);
  if (!d.ok) return r.row.label + ": not enough finished trials";
  const bool apart = d.low > 0.0 || d.high < 0.0;
  return r.row.label + " " + (d.mean >= 0.0 ? "+" : "") + Fmt(d.mean) + " steps [" + Fmt(d.low) +
         ", " + Fmt(d.high) + "]" + (apart ? "" : ", not told apart");
}

// which continuous Lévy reading comes nearest the thesis's 1300 steps
std::string NearestLevyReading(const std::vector<RowResult>& rows) {
  const RowResult* nearest = nullptr;
  for (size_t i = kLevyBase; i < rows.size(); ++i) {
    if (!Known(rows[i].rounds)) continue;
    if (nearest == nullptr ||
        std::abs(rows[i].rounds.mean - 1300.0) < std::abs(nearest->rounds.mean - 1300.0)) {
      nearest = &rows[i];
    }
  }
  if (nearest == nullptr) return "";
  return "Of the continuous Lévy readings, " + nearest->row.label +
         " comes nearest the thesis's 1300 steps, at " + Fmt(nearest->rounds.mean) + " (" +
         Successes(*nearest) + " trials finished). ";
}

}  // namespace

Experiment LevyReadingsExperiment() {
  Experiment x = SearchExperiment(
      "levy_readings", "Readings chapter 4 leaves open, on the sparse targets (ch. 4)",
      "A target is detected when ||P_T − p_i(K)|| ≤ R_s, at the sensors' positions of step K; "
      "law1 \"implies that the mobile sensors randomly move to visit unvisited vertices\"; "
      "p(l) ∝ l^−α with 1 < α ≤ 3. The chapter gives neither l_min nor the α of its table.",
      "path_length_to_stop_m", "path to stop (m)");
  const std::string grid_levy = "levy_compare_grid_levy.yaml";
  const std::string grid_normal = "levy_compare_grid_normal.yaml";
  const std::string levy = "levy_compare_levy.yaml";
  const std::string along = "sensing.detect=along_path";
  const std::string any_vertex = "algorithm.prefer_unvisited=false";
  // a row with the thesis's step count and no text, abscissa or series
  const auto row = [](std::string label, std::string file, std::vector<std::string> sets,
                      double thesis) {
    Row r;
    r.label = std::move(label);
    r.file = std::move(file);
    r.sets = std::move(sets);
    r.thesis = thesis;
    return r;
  };
  x.rows = {row("grid Lévy: at vertices, prefers unvisited, α 2 (the scenarios')", grid_levy, {},
                87),
            row("grid Lévy: at vertices, any vertex", grid_levy, {any_vertex}, 87),
            row("grid Lévy: along path, prefers unvisited", grid_levy, {along}, 87),
            row("grid Lévy: along path, any vertex", grid_levy, {along, any_vertex}, 87),
            row("grid Lévy: α 1.2", grid_levy, {"algorithm.alpha=1.2"}, 87),
            row("grid Lévy: α 1.5", grid_levy, {"algorithm.alpha=1.5"}, 87),
            row("grid normal: prefers unvisited (the scenarios')", grid_normal, {}, 125),
            row("grid normal: any vertex", grid_normal, {any_vertex}, 125),
            row("Lévy: l_min 5 m (the scenarios')", levy, {}, 1300),
            row("Lévy: l_min 1 m", levy, {"algorithm.l_min_m=1"}, 1300),
            row("Lévy: l_min 10 m", levy, {"algorithm.l_min_m=10"}, 1300)};
  x.remark = [](const std::vector<RowResult>& rows) {
    std::string text =
        "The scenarios take the reading closest to the text: detection at the positions where "
        "steps end (the chapter's definition uses p_i(K)), and steps redrawn off vertices known "
        "visited (the proof's reading of law1). Each other reading's mean search steps minus "
        "those of the first row of its method: ";
    std::string parts;
    const auto add = [&](size_t i, size_t base) {
      parts += (parts.empty() ? "" : "; ") + AgainstBase(rows[i], rows[base]);
    };
    for (size_t i = kGridLevyBase + 1; i < kGridNormalBase; ++i) add(i, kGridLevyBase);
    for (size_t i = kGridNormalBase + 1; i < kLevyBase; ++i) add(i, kGridNormalBase);
    for (size_t i = kLevyBase + 1; i < rows.size(); ++i) add(i, kLevyBase);
    return text + parts + ". " + NearestLevyReading(rows);
  };
  return x;
}

namespace {

// per vehicle count (or target count), the fastest of the four methods and its margin
std::string ClusteredRemark(const std::vector<RowResult>& rows) {
  std::map<double, std::vector<const RowResult*>> by_x;
  for (const auto& r : rows) by_x[r.row.x].push_back(&r);
  int wins = 0, clear = 0;
  std::string text;
  for (const auto& [x, group] : by_x) {
    std::vector<const RowResult*> ranked;
    for (const RowResult* r : group) {
      if (Known(r->rounds)) ranked.push_back(r);
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const RowResult* a, const RowResult* b) {
      return a->rounds.mean < b->rounds.mean;
    });
    if (ranked.empty()) continue;
    const RowResult* best = ranked[0];
    const bool apart = ranked.size() < 2 || !Overlap(ranked[0]->rounds, ranked[1]->rounds);
    if (best->row.series == "grid Lévy") {
      ++wins;
      clear += apart;
    }
    text += Fmt(x) + ": " + best->row.series + " " + Fmt(best->rounds.mean) +
            (ranked.size() > 1 ? " against " + ranked[1]->row.series + " " +
                                     Fmt(ranked[1]->rounds.mean) + (apart ? "" : " (overlapping)")
                               : "") +
            "; ";
  }
  return "Fastest method by mean search steps at each point — " + text +
         "grid Lévy is fastest at " + std::to_string(wins) + " of " + std::to_string(by_x.size()) +
         " points, " + std::to_string(clear) +
         " of them with intervals apart from the runner-up's (the thesis: "
         "grid Lévy fastest at every point, 10 trials each). ";
}

}  // namespace

Experiment ClusteredExperiment(bool by_vehicles) {
  const std::pair<const char*, const char*> kMethods[] = {{"grid_levy", "grid Lévy"},
                                                          {"levy", "Lévy"},
                                                          {"grid_normal", "grid normal"},
                                                          {"neighbouring", "neighbouring"}};
  Experiment x =
      by_vehicles
          ? SearchExperiment("clustered_vehicles",
                             "Four methods on 4 clustered targets with 3, 5 and 7 vehicles (ch. 4, "
                             "Fig. comp10)",
                             "Grid-based Lévy flight finds four clustered targets faster than the "
                             "other three methods with 3, 5 and 7 sensors (10 trials each; figures "
                             "only, no table).")
          : SearchExperiment("clustered_targets",
                             "Four methods on 4, 6 and 8 clustered targets with 3 vehicles (ch. 4, "
                             "Fig. comp11)",
                             "With three sensors, grid-based Lévy flight finds 4, 6 and 8 "
                             "clustered targets in the least time of the four methods.");
  for (const auto& [method, label] : kMethods) {
    for (int k : by_vehicles ? std::vector<int>{3, 5, 7} : std::vector<int>{4, 6, 8}) {
      const int vehicles = by_vehicles ? k : 3;
      const int targets = by_vehicles ? 4 : k;
      x.rows.push_back(
          {std::string(label) + ", " + std::to_string(k) + (by_vehicles ? " vehicles" : " targets"),
           "levy_clustered.yaml",
           {"algorithm.method=" + std::string(method), "vehicles.count=" + std::to_string(vehicles),
            "targets.static.count=" + std::to_string(targets)},
           kNaN,
           std::string(method) == "grid_levy" ? "fastest" : "",
           double(k),
           label});
    }
  }
  x.remark = ClusteredRemark;
  x.plot = by_vehicles ? "vs_vehicles" : "vs_targets";
  return x;
}

Experiment MovingExperiment() {
  Experiment x = SearchExperiment(
      "moving", "Moving targets: grid Lévy vs Lévy (ch. 5)",
      "Two sensors find two moving targets (27 steps in the run shown); grid Lévy beats Lévy.");
  x.rows = {
      {"grid Lévy", "moving_targets.yaml", {"algorithm.method=grid_levy"}, 27, "", kNaN, ""},
      {"Lévy", "moving_targets.yaml", {"algorithm.method=levy"}, kNaN, "slower", kNaN, ""},
      {"grid Lévy, 2 of 4 fail", "moving_failure.yaml", {}, kNaN, "still finds both", kNaN, ""}};
  x.remark = [](const std::vector<RowResult>& rows) {
    std::string text;
    const Interval d = Difference(rows[1].rounds, rows[0].rounds);
    if (d.ok) {
      text += "Grid Lévy takes " + Fmt(d.mean) + " steps [" + Fmt(d.low) + ", " + Fmt(d.high) +
              "] fewer than Lévy" +
              (d.low > 0.0 ? " (the interval excludes 0: grid Lévy is faster). "
                           : (d.high < 0.0 ? " (negative: Lévy is faster). "
                                           : " (the interval includes 0: not told apart). "));
    }
    const Interval ds = Difference(rows[1].seconds, rows[0].seconds);
    if (ds.ok) {
      text += "In simulated seconds it saves " + Fmt(ds.mean) + " s [" + Fmt(ds.low) + ", " +
              Fmt(ds.high) + "]. ";
    }
    if (Known(rows[0].rounds)) {
      text += "The thesis's one shown run took 27 steps; ours spread over " +
              Fmt(rows[0].rounds.min) + "–" + Fmt(rows[0].rounds.max) + " (median " +
              Fmt(rows[0].rounds.median) + "). ";
    }
    text += "With 2 of 4 vehicles failing both targets were found in " + Successes(rows[2]) +
            " trials. ";
    return text;
  };
  return x;
}

}  // namespace swarm3d::scenarios::reproduce
