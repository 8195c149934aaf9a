#include "controllers/coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "controllers/grid_checks.h"

namespace swarm3d::controllers {
namespace {

// a vehicle within this fraction of R_s of a vertex is on it (vertex spacing is ≥ 1.15 R_s)
constexpr double kOnVertexFraction = 0.3;
// points of the fixed covered-volume sample
constexpr int kCoveredSamples = 2000;

const char* RuleName(SpreadRule r) {
  return r == SpreadRule::kExclusive ? "exclusive"
                                     : (r == SpreadRule::kLiteral ? "literal" : "gradient");
}
const char* SetName(VertexSet s) { return s == VertexSet::kInside ? "inside" : "covering"; }
const char* NeighbourhoodName(Neighbourhood n) {
  return n == Neighbourhood::kFace ? "face"
                                   : (n == Neighbourhood::kNearest ? "nearest" : "index27");
}

}  // namespace

CoverageAlgorithm::CoverageAlgorithm(const SpreadParams& params, TargetVertices targets,
                                     const RunContext& run)
    : params_(params), targets_fn_(std::move(targets)), run_(run) {
  // a fixed sample of the region for the covered-volume share
  engine::Rng rng(run.world.seed, run.world.trial, engine::StreamKind::kEvaluator, 0);
  samples_m_.reserve(kCoveredSamples);
  for (int i = 0; i < kCoveredSamples; ++i) samples_m_.push_back(rng.InBox(run.world.region));
  // every intruder is undetected (−1) until a round has seen it
  intruder_detect_s_.assign(run.world.targets.intruder_count, -1.0);
  intruder_entry_s_.assign(run.world.targets.intruder_count, -1.0);
}

RoundRule CoverageAlgorithm::Rounds() const {
  RoundRule rule;
  rule.kind = RoundRule::Kind::kArrival;
  rule.timeout_s = params_.round_timeout_s;
  return rule;
}

std::unique_ptr<Agent> CoverageAlgorithm::MakeAgent(VehicleId) {
  return std::make_unique<SpreadAgent>(params_, targets_fn_);
}

std::vector<std::string> CoverageAlgorithm::MetricColumns() const {
  return {"occupied",           "occupancy_pct", "covered_share",
          "agreement_spread_m", "spreading",     "shared"};
}

SpreadMeasures CoverageAlgorithm::Measure(const engine::Snapshot& snapshot,
                                          std::span<Agent* const> agents) {
  SpreadMeasures m;
  // the reference grid: the lowest-id live spreading agent's, else the lowest-id live agent's
  const SpreadAgent* reference = nullptr;
  std::vector<Vec3> seeds;
  const size_t n = std::min(snapshot.vehicles.size(), agents.size());
  for (size_t i = 0; i < n; ++i) {
    const auto* a = dynamic_cast<const SpreadAgent*>(agents[i]);
    if (a == nullptr || !snapshot.vehicles[i].alive || !a->has_seed()) continue;
    ++m.live;
    seeds.push_back(a->seed_m());
    if (a->stage() == SpreadStage::kSpread) ++m.spreading;
    const bool better = reference == nullptr || (a->stage() == SpreadStage::kSpread &&
                                                 reference->stage() != SpreadStage::kSpread);
    if (better) reference = a;
  }
  overlay_.clear();
  if (reference == nullptr) return m;
  // agreement spread of the consensus seeds
  Vec3 mean;
  for (const Vec3& s : seeds) mean += s;
  mean = mean / static_cast<double>(seeds.size());
  for (const Vec3& s : seeds)
    m.agreement_spread_m = std::max(m.agreement_spread_m, Distance(s, mean));

  // occupancy of the reference grid's target set, from where the vehicles really are
  const Lattice lattice = reference->CurrentLattice();
  const std::vector<VertexIndex> targets = targets_fn_(lattice, snapshot.region);
  std::map<uint64_t, int> holders;
  for (const VertexIndex& v : targets) holders[VertexKey(v)] = 0;
  // a vehicle holds the target vertex whose flying goal (the vertex, or the point off the wall
  // nearest it when it lies beyond a wall) is nearest, if within the on-vertex tolerance or on
  // one of the stations where several vehicles share it (up to the cube's corners, √3 spacings
  // out, as long as that stays nearer this vertex than any other)
  const Guidance guidance(run_.world.profile, params_.guidance, run_.world.avoidance,
                          run_.world.dt_s);
  const double on_vertex_m = std::max(
      kOnVertexFraction * snapshot.sensing_range_m,
      std::min(std::sqrt(3.0) * guidance.StationSpacing() + params_.guidance.arrival_tolerance_m,
               0.5 * lattice.VertexSpacing()));
  const double clearance_m = run_.world.profile.radius_m + kCoverageWallClearance_m;
  // each live vehicle's target vertices within reach, nearest first: every target's flying
  // point is tried, since a covering vertex up to R_s beyond a wall is flown to at the wall,
  // nearer the vehicle than vertices the lattice ranks nearer
  std::vector<std::pair<Vec3, uint64_t>> points;
  points.reserve(targets.size());
  for (const VertexIndex& v : targets) {
    points.emplace_back(snapshot.region.Clamp(lattice.Position(v), clearance_m), VertexKey(v));
  }
  std::vector<std::vector<std::pair<double, uint64_t>>> reach(n);
  std::vector<uint64_t> at(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (!snapshot.vehicles[i].alive) continue;
    const Vec3& p = snapshot.vehicles[i].pose.position_m;
    for (const auto& [point_m, key] : points) {
      const double d = Distance(point_m, p);
      if (d <= on_vertex_m) reach[i].emplace_back(d, key);
    }
    std::sort(reach[i].begin(), reach[i].end());
    if (reach[i].empty()) {
      ++m.off_target;
    } else {
      at[i] = reach[i].front().second;
      ++holders[at[i]];
    }
  }
  // vertices beyond the walls (the covering set) are flown to at the nearest point inside, and
  // near a corner two of those points can lie within a station spacing: a vehicle counted twice
  // over there holds the vacant one beside it (vehicles in id order, vertices in index order)
  for (const VertexIndex& v : targets) {
    const uint64_t key = VertexKey(v);
    if (holders[key] > 0) continue;
    for (size_t i = 0; i < n; ++i) {
      if (reach[i].empty() || holders[at[i]] < 2) continue;
      const bool near = std::any_of(reach[i].begin(), reach[i].end(),
                                    [&](const auto& r) { return r.second == key; });
      if (!near) continue;
      --holders[at[i]];
      at[i] = key;
      ++holders[key];
      break;
    }
  }
  m.vertices = targets.size();
  for (const VertexIndex& v : targets) {
    const int h = holders[VertexKey(v)];
    m.occupied += h > 0;
    if (h > 1) m.shared += static_cast<uint64_t>(h);
    overlay_.push_back({snapshot.region.Clamp(lattice.Position(v), clearance_m),
                        h > 0 ? OverlayPoint::Style::kOccupied : OverlayPoint::Style::kVacant});
  }
  return m;
}

bool CoverageAlgorithm::Full(const SpreadMeasures& m) const {
  return m.vertices > 0 && m.spreading == m.live && m.occupied == m.vertices;
}

void CoverageAlgorithm::EndRound(const engine::Snapshot& snapshot, std::span<Agent* const> agents,
                                 std::vector<double>& row) {
  last_ = Measure(snapshot, agents);
  // covered volume: share of the fixed sample within R_s of a live vehicle
  const double rs2 = snapshot.sensing_range_m * snapshot.sensing_range_m;
  uint64_t covered = 0;
  for (const Vec3& s : samples_m_) {
    for (const engine::VehicleState& v : snapshot.vehicles) {
      if (v.alive && SquaredNorm(v.pose.position_m - s) <= rs2) {
        ++covered;
        break;
      }
    }
  }
  const double occupancy =
      last_.vertices == 0 ? 0.0 : static_cast<double>(last_.occupied) / last_.vertices;
  row.push_back(static_cast<double>(last_.occupied));
  row.push_back(100.0 * occupancy);
  row.push_back(samples_m_.empty() ? 0.0 : static_cast<double>(covered) / samples_m_.size());
  row.push_back(last_.agreement_spread_m);
  row.push_back(last_.spreading);
  row.push_back(static_cast<double>(last_.shared));

  if (consensus_rounds_ < 0 && last_.live > 0 && last_.spreading == last_.live) {
    consensus_rounds_ = static_cast<int64_t>(snapshot.round);
  }
  // the run's first nine tenths: the end game is what comes after
  if (consensus_rounds_ >= 0 && rounds_to_90pct_ < 0 && last_.vertices > 0 &&
      10 * last_.occupied >= 9 * last_.vertices) {
    rounds_to_90pct_ = static_cast<int64_t>(snapshot.round);
  }
  if (!full_ && Full(last_)) {
    full_ = true;
    rounds_to_full_ = snapshot.round;
    seconds_to_full_ = snapshot.time_s;
  }
  // intruders: when each was first detected
  intruder_detect_s_.clear();
  intruder_entry_s_.clear();
  intruders_pending_ = false;
  for (const engine::TargetState& t : snapshot.targets) {
    if (t.kind != engine::TargetKind::kIntruder) continue;
    intruder_detect_s_.push_back(t.found ? t.first_detect_time_s : -1.0);
    intruder_entry_s_.push_back(t.entry_time_s);
    intruders_pending_ = intruders_pending_ || !t.found;
  }
}

bool CoverageAlgorithm::Finished() const { return full_ && !intruders_pending_; }

Summary CoverageAlgorithm::Summarize() const {
  const double occupancy =
      last_.vertices == 0 ? 0.0 : static_cast<double>(last_.occupied) / last_.vertices;
  Summary s = {{"vertices", static_cast<int64_t>(last_.vertices)},
               {"occupancy", occupancy},
               {"rounds_to_full", full_ ? static_cast<int64_t>(rounds_to_full_) : int64_t{-1}},
               {"seconds_to_full", seconds_to_full_},
               {"consensus_rounds", consensus_rounds_},
               // the thesis's steps: rounds of spreading after every agent has left consensus
               {"spreading_steps", full_ && consensus_rounds_ >= 0
                                       ? static_cast<int64_t>(rounds_to_full_) - consensus_rounds_
                                       : int64_t{-1}},
               {"spreading_steps_to_90pct",
                rounds_to_90pct_ >= 0 ? rounds_to_90pct_ - consensus_rounds_ : int64_t{-1}},
               {"shared_vehicles", static_cast<int64_t>(last_.shared)},
               {"grid", std::string(GridName(params_.grid))},
               {"set", std::string(SetName(params_.set))},
               {"neighbourhood", std::string(NeighbourhoodName(params_.neighbourhood))},
               {"rule", std::string(RuleName(params_.rule))}};
  if (!intruder_detect_s_.empty()) {
    // from entering the region to the first sighting (0: seen from inside before it crossed
    // the wall), −1 while it has not entered or not been seen
    std::vector<double> delay_s;
    for (size_t k = 0; k < intruder_detect_s_.size(); ++k) {
      const double entry = k < intruder_entry_s_.size() ? intruder_entry_s_[k] : -1.0;
      const double seen = intruder_detect_s_[k];
      delay_s.push_back(entry >= 0.0 && seen >= 0.0 ? std::max(0.0, seen - entry) : -1.0);
    }
    s.push_back({"intruder_first_detect_s", intruder_detect_s_});
    s.push_back({"intruder_entry_s", intruder_entry_s_});
    s.push_back({"intruder_detect_delay_s", delay_s});
  }
  return s;
}

Overlay CoverageAlgorithm::Draw(const engine::Snapshot&) const {
  Overlay overlay;
  overlay.points = overlay_;
  overlay.Label(OverlayPoint::Style::kVacant, "vertex vacant");
  overlay.Label(OverlayPoint::Style::kOccupied, "vertex occupied");
  const double occupancy =
      last_.vertices == 0 ? 0.0 : static_cast<double>(last_.occupied) / last_.vertices;
  char headline[64];
  std::snprintf(headline, sizeof headline, "occupancy %.1f %%", 100.0 * occupancy);
  overlay.headline = headline;
  return overlay;
}

Headline CoverageAlgorithm::HeadlineMetric() const {
  Headline headline{.column = "occupancy_pct",
                    .label = "occupied vertices of the target set (%)",
                    .summary_key = "rounds_to_full"};
  if (consensus_rounds_ >= 0) {
    const int steps = ThesisCoverageSteps(params_.grid);
    headline.thesis_x = static_cast<double>(consensus_rounds_ + steps);
    headline.thesis_label =
        "thesis: full " + std::to_string(steps) + " steps after consensus (Table comp1)";
  }
  return headline;
}

int ThesisCoverageSteps(GridKind grid) {
  switch (grid) {
    case GridKind::kTruncatedOctahedron:
      return 17;
    case GridKind::kCube:
      return 28;
    case GridKind::kHexagonalPrism:
      return 23;
    case GridKind::kRhombicDodecahedron:
      return 22;
  }
  return 0;
}

bool ParseSpreadRule(std::string_view name, SpreadRule& rule) {
  if (name == "exclusive")
    rule = SpreadRule::kExclusive;
  else if (name == "literal")
    rule = SpreadRule::kLiteral;
  else if (name == "gradient")
    rule = SpreadRule::kGradient;
  else
    return false;
  return true;
}

bool ParseVertexSet(std::string_view name, VertexSet& set) {
  if (name == "inside")
    set = VertexSet::kInside;
  else if (name == "covering")
    set = VertexSet::kCovering;
  else
    return false;
  return true;
}

std::vector<ParamSpec> SpreadParamSpecs() {
  const auto choice = ChoiceSpec;
  const auto number = [](std::string key, double def, std::string doc, bool positive) {
    return NumberSpec(std::move(key), ParamKind::kNumber, def, std::move(doc), 0.0, positive);
  };
  const ParamSpec rounds =
      NumberSpec("agreement_rounds", ParamKind::kInt, int64_t{3},
                 "consecutive agreed rounds before an agent starts spreading", 1.0, false);
  return {
      choice("grid", "truncated_octahedron", "space-filling grid of the vertices",
             {"truncated_octahedron", "cube", "hexagonal_prism", "rhombic_dodecahedron"}),
      choice("set", "inside",
             "target vertices: inside (the thesis's V ∩ M) or covering (every cell meeting M)",
             {"inside", "covering"}),
      choice("neighbourhood", "face", "neighbour vertices a vehicle may spread to",
             {"face", "nearest", "index27"}),
      choice(
          "rule", "exclusive",
          "exclusive: one newcomer per vertex per round; literal: the thesis's rule as written; "
          "gradient: exclusive claims, holders stay, the other vehicles follow hop counts to the "
          "nearest vacancy",
          {"exclusive", "literal", "gradient"}),
      number("agreement_tolerance_m", 0.05, "consensus seeds within this count as agreed, m", true),
      rounds,
      number("comm_margin_m", 1.0, "slack taken off R_c when judging who is in range, m", false),
      number("arrival_tolerance_m", 0.5, "guidance arrival tolerance, m", true),
      number("round_timeout_s", 60.0, "a round ends after this even if not all arrived, s", true),
  };
}

SpreadParams SpreadParamsFrom(const ParamSet& set) {
  SpreadParams p;
  if (!ParseGridKind(set.Choice("grid"), p.grid)) throw ParamError("grid", "unknown grid");
  if (!ParseVertexSet(set.Choice("set"), p.set)) throw ParamError("set", "unknown vertex set");
  if (!ParseNeighbourhood(set.Choice("neighbourhood"), p.neighbourhood)) {
    throw ParamError("neighbourhood", "unknown neighbourhood");
  }
  RequireSpanningNeighbourhood(p.grid, p.neighbourhood);
  if (!ParseSpreadRule(set.Choice("rule"), p.rule)) throw ParamError("rule", "unknown rule");
  p.agreement_tolerance_m = set.Number("agreement_tolerance_m");
  p.agreement_rounds = static_cast<int>(set.Int("agreement_rounds"));
  p.comm_margin_m = set.Number("comm_margin_m");
  p.guidance.arrival_tolerance_m = set.Number("arrival_tolerance_m");
  p.round_timeout_s = set.Number("round_timeout_s");
  return p;
}

AlgorithmInfo CoverageAlgorithmInfo() {
  AlgorithmInfo info;
  info.name = "coverage";
  info.doc = "complete sensing coverage: consensus on a grid (eqs. cons1-2), then random spreading";
  info.params = SpreadParamSpecs();
  info.make = [](const ParamSet& set, const RunContext& run) -> std::unique_ptr<Algorithm> {
    SpreadParams params = SpreadParamsFrom(set);
    params.lossy_links = run.world.comms.loss > 0.0;
    const VertexSet vertex_set = params.set;
    TargetVertices targets = [vertex_set](const Lattice& lattice, const engine::Box& region) {
      return lattice.VerticesIn(region, vertex_set);
    };
    RequireUsableGrid(params.grid, run);
    return std::make_unique<CoverageAlgorithm>(params, std::move(targets), run);
  };
  // remarks: the grid's network, and enough vehicles for its vertices
  info.remarks = [](const ParamSet& set, const RunContext& run) {
    const SpreadParams params = SpreadParamsFrom(set);
    const engine::WorldConfig& w = run.world;
    std::vector<ParamWarning> remarks;
    if (auto remark = ConnectivityRemark(params.grid, w)) remarks.push_back(*remark);
    // the vertices a run sees on average: the agreed grid lands anywhere within a cell
    size_t needed = 0;
    for (const GridTableRow& row : CompareGrids(w.region, w.sensing.range_m, params.set, 64)) {
      if (row.kind == params.grid) needed = static_cast<size_t>(std::lround(row.vertices_mean));
    }
    if (w.vehicle_count < needed) {
      remarks.push_back(
          {"vehicles.count", std::to_string(w.vehicle_count) + " vehicles for about " +
                                 std::to_string(needed) + " " + SetName(params.set) +
                                 " vertices (the mean over grid offsets): full coverage needs at "
                                 "least " +
                                 std::to_string(needed)});
    }
    return remarks;
  };
  return info;
}

}  // namespace swarm3d::controllers
