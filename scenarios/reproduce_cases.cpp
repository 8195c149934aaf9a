#include "scenarios/reproduce_cases.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "controllers/coverage.h"
#include "controllers/lattice.h"
#include "scenarios/reproduce_text.h"

namespace swarm3d::scenarios::reproduce {
namespace {

// coverage, one spreading rule: against the thesis, the order, where the steps go (the end game),
// and the grids' vertex ratios against Table comp1's
std::string CoverageRemark(const std::vector<RowResult>& rows, bool gradient) {
  std::vector<RowResult> grids;  // the four grids of Table comp1 (other rows: variants)
  for (const auto& r : rows) {
    if (!std::isnan(r.row.thesis)) grids.push_back(r);
  }
  std::string text = VersusThesis(grids) + OrderRemark(grids);
  // the end game: steps to 90 % of the vertices held against steps to all of them
  std::string end_game;
  for (const auto& r : grids) {
    const Stats to90 = StatsOf(r.summary, "spreading_steps_to_90pct");
    if (!Known(to90) || !Known(r.rounds) || r.rounds.mean <= 0.0) continue;
    end_game += (end_game.empty() ? "" : "; ") + r.row.label + " " + Fmt(to90.mean) + " of " +
                Fmt(r.rounds.mean) + " (" + Fmt(100.0 * (1.0 - to90.mean / r.rounds.mean), 2) +
                " %)";
  }
  if (!end_game.empty()) {
    text +=
        "Steps until 90 % of the vertices are held, of all steps to full coverage (share "
        "spent on the last tenth): " +
        end_game + ". ";
  }
  if (!grids.empty()) {
    const Stats& first = grids.front().rounds;
    if (Known(first) && first.n >= 2 && first.median < first.mean * 0.85) {
      text += "The " + grids.front().row.label + "'s steps are skewed (median " +
              Fmt(first.median) + ", longest " + Fmt(first.max) +
              "), so a few slow trials move its mean. ";
    }
  }
  // the vertex counts the runs saw, as ratios to TO (Table comp1: 1.72, 1.40, 1.42)
  const Stats to_vertices = grids.empty() ? Stats{} : StatsOf(grids.front().summary, "vertices");
  if (Known(to_vertices) && to_vertices.mean > 0.0) {
    std::string ratios;
    for (size_t i = 1; i < grids.size(); ++i) {
      const Stats v = StatsOf(grids[i].summary, "vertices");
      if (!Known(v)) continue;
      ratios +=
          (ratios.empty() ? "" : ", ") + grids[i].row.label + " " + Fmt(v.mean / to_vertices.mean);
    }
    text += "The runs' grids had " + Fmt(to_vertices.mean) +
            " TO vertices on average; ratios to "
            "TO: " +
            ratios +
            " (Table comp1: cube 1.72, hexagonal prism 1.40, rhombic "
            "dodecahedron 1.42). ";
  }
  if (gradient) {
    const Stats& to = grids.empty() ? Stats{} : grids.front().rounds;
    if (Known(to)) {
      text += std::string("The issue's goal for TO, a mean between 12 and 24 steps, is ") +
              (to.mean >= 12.0 && to.mean <= 24.0 ? "met" : "missed") + ". ";
    }
    for (const auto& r : rows) {
      if (!std::isnan(r.row.thesis)) continue;
      const Stats vertices = StatsOf(r.summary, "vertices");
      text += r.row.label + ": full in " + Successes(r) + " trials, " + MeanCi(r.rounds) +
              " steps" + (Known(vertices) ? ", " + Fmt(vertices.mean) + " vertices on average" : "") +
              ". ";
    }
    text +=
        "This rule steers guests down hop counts to the nearest vacancy; the thesis's "
        "random law (previous table) only finds vacancies by a random walk. ";
  } else {
    text +=
        "The thesis's law picks a neighbour vertex at random: the last vacancies are found "
        "by a random walk, which is what the end-game share measures. ";
  }
  return text;
}

Experiment CoverageExperiment(bool gradient) {
  Experiment x;
  x.id = gradient ? "coverage_gradient" : "coverage";
  x.title = gradient ? "Complete sensing coverage, vacancy-gradient rule (ch. 2 settings, our rule)"
                     : "Complete sensing coverage on four grids (ch. 2, Table comp1)";
  x.claim =
      "100 sensors; vertices / steps to full coverage: truncated octahedron 100 / 17, cube "
      "172 / 28, hexagonal prism 140 / 23, rhombic dodecahedron 142 / 22.";
  if (gradient) {
    x.claim +=
        " (The thesis's law is random; this table runs the same scenarios with "
        "`algorithm.rule: gradient`, and the truncated octahedron under 30 % message "
        "loss.)";
  }
  x.rounds_key = "spreading_steps";
  x.rounds_header = "spreading steps (rounds after consensus to full coverage)";
  x.seconds_key = "seconds_to_full";
  x.extra_key = "occupancy";
  x.extra_header = "final occupancy";
  using controllers::GridKind;
  const auto steps = [](GridKind grid) {
    return static_cast<double>(controllers::ThesisCoverageSteps(grid));
  };
  const std::vector<std::string> rule =
      gradient ? std::vector<std::string>{"algorithm.rule=gradient"} : std::vector<std::string>{};
  x.rows = {{"truncated octahedron", "coverage_truncated_octahedron.yaml", rule,
             steps(GridKind::kTruncatedOctahedron), "", kNaN, ""},
            {"cube", "coverage_cube.yaml", rule, steps(GridKind::kCube), "", kNaN, ""},
            {"hexagonal prism", "coverage_hexagonal_prism.yaml", rule,
             steps(GridKind::kHexagonalPrism), "", kNaN, ""},
            {"rhombic dodecahedron", "coverage_rhombic_dodecahedron.yaml", rule,
             steps(GridKind::kRhombicDodecahedron), "", kNaN, ""}};
  if (gradient) {
    // a region of 5 x 5 x 2 of the BCC lattice's cubic cells (side 4·R_s/√5) holds exactly 100
    // inside vertices wherever the agreed grid's origin falls (`swarm3d grids --offsets`): one
    // vehicle a vertex, no spare ones
    x.rows.push_back({"truncated octahedron, 100 vehicles for 100 vertices",
                      "coverage_truncated_octahedron.yaml",
                      {"algorithm.rule=gradient", "region.size=[89.4427191,89.4427191,35.77708764]",
                       "vehicles.count=100"},
                      kNaN,
                      "—",
                      kNaN,
                      ""});
    x.rows.push_back({"truncated octahedron, 30 % loss",
                      "coverage_truncated_octahedron.yaml",
                      {"algorithm.rule=gradient", "comms.loss=0.3"},
                      kNaN,
                      "—",
                      kNaN,
                      ""});
  }
  x.remark = [gradient](const std::vector<RowResult>& rows) {
    return CoverageRemark(rows, gradient);
  };
  return x;
}

Experiment GridSearchExperiment() {
  Experiment x = SearchExperiment(
      "grid_search", "Grid search: truncated octahedral vs cubic grid (ch. 3)",
      "Search on the truncated octahedral grid takes about 28 % less time than on the cubic grid.");
  x.trials_scale = 2;  // a difference of ~25 % needs about 100 trials to show with a narrow CI
  x.rows = {{"truncated octahedron",
             "search_truncated_octahedron.yaml",
             {},
             kNaN,
             "about 28 % shorter",
             kNaN,
             ""},
            {"cube", "search_cube.yaml", {}, kNaN, "baseline", kNaN, ""}};
  x.remark = [](const std::vector<RowResult>& rows) {
    const RowResult& to = rows[0];
    const RowResult& cube = rows[1];
    const Interval steps = PercentShorter(to.rounds, cube.rounds);
    const Interval seconds = PercentShorter(to.seconds, cube.seconds);
    if (!steps.ok) return std::string("Not enough finished trials to compare. ");
    std::string text = "TO's search after consensus is " + Percent(steps) +
                       " shorter than the cube's in steps (" + std::to_string(to.rounds.n) +
                       " and " + std::to_string(cube.rounds.n) + " trials; thesis: about 28 %). ";
    text += steps.low > 0.0 ? "The interval excludes 0. " : "The interval includes 0. ";
    text += steps.low <= 28.0 && 28.0 <= steps.high
                ? "The thesis's 28 % is inside it. "
                : (steps.high < 28.0 ? "Ours is a smaller advantage than the thesis's 28 %. "
                                     : "Ours is a larger advantage than the thesis's 28 %. ");
    if (seconds.ok) {
      text += "In simulated seconds TO is " + Percent(seconds) + " shorter";
      // seconds to find all run from the start, consensus included: per round to find all
      const Stats to_all = StatsOf(to.summary, "rounds_to_find_all");
      const Stats cube_all = StatsOf(cube.summary, "rounds_to_find_all");
      if (Known(to_all) && Known(cube_all) && to_all.mean > 0 && cube_all.mean > 0) {
        text += ": a TO round takes " + Fmt(to.seconds.mean / to_all.mean) + " s, a cube round " +
                Fmt(cube.seconds.mean / cube_all.mean) + " s";
      }
      text += ". ";
    }
    const Stats tc = StatsOf(to.summary, "consensus_rounds");
    const Stats cc = StatsOf(cube.summary, "consensus_rounds");
    if (Known(tc) && Known(cc)) {
      text += "The grid consensus before the search took " + Fmt(tc.mean) + " rounds on TO and " +
              Fmt(cc.mean) + " on the cube; the thesis counts neither. ";
    }
    return text;
  };
  return x;
}

Experiment SensorsExperiment() {
  Experiment x = SearchExperiment(
      "sensors", "Grid search time against the number of vehicles (ch. 3)",
      "More sensors find the targets faster, with diminishing returns (1, 2, 8, 14 sensors).");
  for (int n : {1, 2, 8, 14}) {
    x.rows.push_back({std::to_string(n) + " vehicles",
                      "search_truncated_octahedron.yaml",
                      {"vehicles.count=" + std::to_string(n)},
                      kNaN,
                      "falls with n",
                      double(n),
                      "grid search"});
  }
  x.remark = [](const std::vector<RowResult>& rows) {
    std::string falls, ties;
    for (size_t i = 1; i < rows.size(); ++i) {
      const Stats& a = rows[i - 1].rounds;
      const Stats& b = rows[i].rounds;
      if (!Known(a) || !Known(b)) continue;
      if (b.mean >= a.mean) falls += (falls.empty() ? "" : ", ") + rows[i].row.label;
      if (Overlap(a, b))
        ties += (ties.empty() ? "" : ", ") + rows[i - 1].row.label + " / " + rows[i].row.label;
    }
    std::string text = falls.empty() ? "Mean search steps fall with every added group of vehicles. "
                                     : "Mean search steps do not fall at: " + falls + ". ";
    if (!ties.empty()) text += "Intervals overlap for " + ties + ". ";
    if (rows.size() == 4 && Known(rows[0].rounds) && Known(rows[1].rounds) &&
        Known(rows[2].rounds) && Known(rows[3].rounds)) {
      text += "The second vehicle saves " + Fmt(rows[0].rounds.mean - rows[1].rounds.mean) +
              " steps; each of the last six saves " +
              Fmt((rows[2].rounds.mean - rows[3].rounds.mean) / 6.0) +
              " (the thesis's diminishing returns). ";
    }
    return text;
  };
  x.plot = "vs_vehicles";
  return x;
}

Experiment FailureExperiment() {
  Experiment x = SearchExperiment(
      "failure", "Grid search with a failing vehicle (ch. 3)",
      "With one of six sensors failing mid-search, the others still find all three targets.",
      "targets_found", "targets found");
  x.rows = {
      {"6 vehicles, 1 fails", "search_failure.yaml", {}, kNaN, "all targets found", kNaN, ""}};
  x.remark = [](const std::vector<RowResult>& rows) {
    const RowResult& r = rows[0];
    return "All three targets were found in " + Successes(r) + " trials, in " + MeanCi(r.rounds) +
           " search steps (range " + Fmt(r.rounds.min) + "–" + Fmt(r.rounds.max) + "). ";
  };
  return x;
}

Experiment CommRangeExperiment() {
  Experiment x =
      SearchExperiment("comm_range", "Grid search against the communication range (ch. 3)",
                       "A larger R_c shortens the search, up to a point (R_c/3, R_c, 3R_c).");
  // the file's own R_c (60 m) and the two variants it documents; 20 m is just above the
  // 17.9 m the TO grid's neighbours need, so the consensus can still converge (10 m cannot)
  x.rows = {
      {"R_c/3 = 20 m", "search_comm_range.yaml", {"comms.range=20"}, kNaN, "slowest", kNaN, ""},
      {"R_c = 60 m", "search_comm_range.yaml", {"comms.range=60"}, kNaN, "", kNaN, ""},
      {"3R_c = 180 m",
       "search_comm_range.yaml",
       {"comms.range=180"},
       kNaN,
       "fastest, gain levels off",
       kNaN,
       ""},
      // the sweep's deployment against the uniform one, where R_c = 60 m still connects it
      {"R_c = 60 m, uniform start",
       "search_comm_range.yaml",
       {"comms.range=60", "vehicles.placement={kind: uniform, min_spacing: 4}"},
       kNaN,
       "",
       kNaN,
       ""}};
  x.remark = [](const std::vector<RowResult>& rows) {
    std::string text;
    constexpr size_t kSweep = 3;  // the R_c rows; the last row is the uniform-start control
    for (size_t i = 1; i < kSweep && i < rows.size(); ++i) {
      const Interval d = Difference(rows[i - 1].rounds, rows[i].rounds);
      if (!d.ok) continue;
      text += "From " + rows[i - 1].row.label + " to " + rows[i].row.label + " the search saves " +
              Fmt(d.mean) + " steps [" + Fmt(d.low) + ", " + Fmt(d.high) + "]" +
              (d.low > 0.0 ? "" : ", not told apart from none") + ". ";
    }
    if (rows.size() <= kSweep) return text;
    const RowResult& r20 = rows[0];
    const RowResult& r180 = rows[kSweep - 1];
    const Stats c20 = StatsOf(r20.summary, "consensus_rounds");
    const Stats c180 = StatsOf(r180.summary, "consensus_rounds");
    if (Known(c20) && Known(c180)) {
      text += "The consensus took " + Fmt(c20.mean) + " rounds at 20 m and " + Fmt(c180.mean) +
              " at 180 m (not in the steps); in simulated seconds, consensus included, 20 m "
              "takes " + Fmt(r20.seconds.mean) + " s and 180 m " + Fmt(r180.seconds.mean) +
              " s. ";
    }
    text += "The three start from one deployment, connected at 20 m (each vehicle drawn within "
            "20 m of an earlier one, `vehicles.placement.connected_within`), because the "
            "consensus needs a connected network: drawn uniformly in the 80 m cube, 6 vehicles "
            "are mostly split at 20 m and the parts agree on different grids. ";
    const Interval start = Difference(rows[1].rounds, rows[kSweep].rounds);
    if (start.ok) {
      text += "At 60 m the uniform start (last row) searches " + Fmt(start.mean) + " steps [" +
              Fmt(start.low) + ", " + Fmt(start.high) + "] fewer than the connected one" +
              (start.low > 0.0 || start.high < 0.0 ? "" : ", not told apart from none") + ". ";
    }
    return text;
  };
  return x;
}

Experiment FormationExperiment() {
  Experiment x;
  x.id = "formation";
  x.title = "3D formation building of nonholonomic vehicles (ch. 6)";
  x.claim =
      "Formations of 6 (edge, random), 4 (regular tetrahedron) and 5 (3D) robots converge, "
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
    const RowResult* slowest = nullptr;
    double worst_error = 0.0;
    for (const auto& r : rows) {
      text += (text.empty() ? "" : "; ") + r.row.label + " " + Successes(r);
      if (Known(r.seconds) && (slowest == nullptr || r.seconds.mean > slowest->seconds.mean)) {
        slowest = &r;
      }
      if (Known(r.extra)) worst_error = std::max(worst_error, r.extra.max);
    }
    text = "Converged trials: " + text + ". ";
    if (slowest != nullptr) {
      text += "The slowest to converge is " + slowest->row.label + " (" + MeanCi(slowest->seconds) +
              " s). ";
    }
    text += "The largest final error in any trial is " + Fmt(worst_error) + " m. ";
    return text;
  };
  return x;
}

}  // namespace

std::vector<Experiment> Experiments() {
  return {CoverageExperiment(false),  CoverageExperiment(true), GridSearchExperiment(),
          SensorsExperiment(),        FailureExperiment(),      CommRangeExperiment(),
          LevyMethodsExperiment(),    LevyReadingsExperiment(), ClusteredExperiment(true),
          ClusteredExperiment(false), MovingExperiment(),       FormationExperiment()};
}

}  // namespace swarm3d::scenarios::reproduce
