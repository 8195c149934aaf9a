// Grid random search of thesis ch. 3 and the search agent/evaluator the Lévy searches share.
#include "controllers/grid_search.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <tuple>
#include <utility>

#include "controllers/consensus.h"
#include "controllers/grid_checks.h"

namespace swarm3d::controllers {

namespace {

const char* StopRuleName(StopRule rule) {
  return rule == StopRule::kKnownCount ? "known_count" : "unknown_count";
}

const char* VertexSetName(VertexSet set) {
  return set == VertexSet::kInside ? "inside" : "covering";
}

const char* NeighbourhoodName(Neighbourhood n) {
  switch (n) {
    case Neighbourhood::kFace:
      return "face";
    case Neighbourhood::kNearest:
      return "nearest";
    case Neighbourhood::kIndex27:
      return "index27";
  }
  return "face";
}

}  // namespace

SearchAgent::SearchAgent(const SearchConfig& config)
    : config_(config), lattice_(config.grid, 1.0) {}

void SearchAgent::Reset(const AgentContext& context) {
  context_ = context;
  rng_ = context.Stream();
  lattice_ = Lattice(config_.grid, context.sensing_range_m);
  current_ = {};
  goal_m_ = {};
  guidance_ = Guidance(context.profile, config_.guidance, context.avoidance, context.dt_s);
  wall_margin_m_ = context.profile.radius_m + config_.guidance.arrival_tolerance_m;
  started_ = false;
  grid_fixed_ = false;
  grid_settled_ = false;
  agreed_rounds_ = 0;
  grid_id_ = context.id.value;
  adoptions_ = 0;
  done_ = false;
  grid_seed_m_ = {};
  region_keys_.clear();
  visited_.clear();
  visited_count_ = 0;
  gap_keys_.clear();
  gap_visited_.clear();
  widened_ = false;
  known_targets_.clear();
  arrivals_.clear();
}

Decision SearchAgent::Step(const Observation& observation) {
  Decision decision;
  See(observation.sightings);
  if (!started_) Start(observation.self.pose.position_m);

  // arrival at the goal of the round that just ended, then the round's updates
  bool arrived = false;
  decision.command = guidance_.Fly(observation, goal_m_, arrived);
  if (observation.round_start) {
    const Vec3 old_goal = goal_m_;
    StartRound(observation, arrived);
    if (!(goal_m_ == old_goal)) {
      decision.command = guidance_.Fly(observation, goal_m_, arrived);
    }
    auto message = std::make_shared<SearchMessage>();
    message->grid_seed_m = grid_seed_m_;
    message->grid_id = grid_id_;
    message->grid_fixed = grid_fixed_;
    if (config_.share_visited) {
      for (size_t n = 0; n < region_keys_.size(); ++n) {
        if (visited_[n]) message->visited.push_back(region_keys_[n]);
      }
    }
    for (const auto& [id, position_m] : known_targets_) {
      message->targets.push_back({TargetId{id}, position_m});
    }
    decision.broadcast = std::move(message);
  }

  // eqs. stop1/stop2: a stopped agent holds its vertex
  done_ = done_ || StopRuleMet();
  decision.at_goal = arrived;
  decision.done = done_;
  return decision;
}

void SearchAgent::StartRound(const Observation& observation, bool arrived) {
  const Vec3& position_m = observation.self.pose.position_m;

  std::vector<const SearchMessage*> messages;
  for (const Message& m : observation.inbox) {
    if (const auto* s = dynamic_cast<const SearchMessage*>(m.payload.get())) messages.push_back(s);
  }

  // common grid by consensus (eqs. cons3–cons4), frozen for the search once the agent and its
  // neighbours agree (a fixed number of rounds left agents on different grids, each then
  // dropping the others' visited maps)
  bool just_frozen = false;
  if (config_.use_grid && !grid_fixed_) {
    // a neighbour that has frozen its grid ends this agent's consensus: its grid stands (the
    // first by grid id, then seed, of those heard). Averaging on beside frozen neighbours can
    // strand an agent between two of them whose seeds differ by more than the tolerance: both
    // ends of a chain agree before its middle does, and the middle then never agrees
    const SearchMessage* standing = nullptr;
    for (const SearchMessage* s : messages) {
      if (s->grid_fixed && (standing == nullptr || GridPrecedes(s->grid_id, s->grid_seed_m,
                                                                standing->grid_id,
                                                                standing->grid_seed_m))) {
        standing = s;
      }
    }
    if (standing != nullptr) {
      grid_seed_m_ = standing->grid_seed_m;
      grid_id_ = standing->grid_id;
      agreed_rounds_ = config_.agreement_rounds;
    } else if (agreed_rounds_ < config_.agreement_rounds) {
      // eq. cons4: p_i(k+1) = C[q_i(k)](p_i(k)), the nearest vertex of the grid of q_i(k)
      // (held until the grid is frozen with consensus_motion: after_agreement)
      if (config_.consensus_moves_each_round) {
        current_ = lattice_.Nearest(position_m);
        goal_m_ = GoalFor(current_);
      }
      // eq. cons3: q_i(k+1) = (q_i(k) + Σ_j q_j(k)) / (1 + |N_i(k)|)
      std::vector<Vec3> seeds;
      for (const SearchMessage* s : messages) seeds.push_back(s->grid_seed_m);
      const Vec3 before = grid_seed_m_;
      grid_seed_m_ = ConsensusAverage(grid_seed_m_, seeds);
      for (const SearchMessage* s : messages) grid_id_ = std::min(grid_id_, s->grid_id);
      lattice_ = Lattice(config_.grid, context_.sensing_range_m, GridFrame{grid_seed_m_});
      const bool agreed = LocallyAgreed(before, grid_seed_m_, seeds, config_.agreement_tolerance_m);
      agreed_rounds_ = agreed ? agreed_rounds_ + 1 : 0;
    }
    if (agreed_rounds_ >= config_.agreement_rounds) {
      FreezeGrid();
      current_ = lattice_.Nearest(position_m);
      goal_m_ = GoalFor(current_);
      just_frozen = true;
    }
  }

  bool adopted = false;
  const Vec3 seed_before_m = grid_seed_m_;
  for (const SearchMessage* s : messages) adopted = Merge(*s) || adopted;
  if (adopted) {
    // on the adopted grid: to its vertex nearest where the vehicle is
    current_ = lattice_.Nearest(position_m);
    goal_m_ = GoalFor(current_);
  }
  // settled: frozen before this round, unchanged by it, and every neighbour heard is on the
  // same grid. Only a settled agent may stop, so that no stop comes between a rebase and the
  // neighbours who would take it next round (the chain's two ends froze a little apart)
  grid_settled_ = grid_fixed_ && !just_frozen && grid_seed_m_ == seed_before_m;
  for (const SearchMessage* s : messages) {
    const Vec3 off_m = s->grid_seed_m - lattice_.Position(lattice_.Nearest(s->grid_seed_m));
    grid_settled_ = grid_settled_ && s->grid_fixed && Norm(off_m) <= config_.agreement_tolerance_m;
  }

  const bool searching = !config_.use_grid || (grid_fixed_ && !just_frozen && !adopted);
  if (!searching || !arrived) return;
  // the goal vertex is reached: it is searched
  if (config_.use_grid) {
    const uint64_t key = VertexKey(current_);
    MarkVisited(key);
    arrivals_.push_back(key);
  } else {
    arrivals_.push_back(VertexKey(lattice_.Nearest(position_m)));
  }
  done_ = done_ || StopRuleMet();
  if (!done_) PickNextGoal(position_m);
}

void SearchAgent::Start(const Vec3& position_m) {
  // the first grid seed is where the agent starts; a continuous agent's grid (for the visited
  // metric only) is one fixed grid shared by all
  started_ = true;
  grid_seed_m_ = position_m;
  grid_id_ = context_.id.value;
  goal_m_ = position_m;
  if (config_.use_grid) {
    lattice_ = Lattice(config_.grid, context_.sensing_range_m, GridFrame{grid_seed_m_});
  } else {
    lattice_ = Lattice(config_.grid, context_.sensing_range_m, GridFrame{context_.region.min});
  }
}

bool SearchAgent::StopRuleMet() const {
  // the stop rules belong to the second stage (the search on the common grid): an agent that
  // knows every target before its grid is agreed and settled still finishes the consensus, so
  // that a stop never leaves it on a grid of its own (the targets in view at the start, say)
  if (config_.use_grid && !grid_settled_) return false;
  if (config_.stop_rule == StopRule::kKnownCount) {
    return known_targets_.size() >= config_.targets_total;
  }
  return !region_keys_.empty() && visited_count_ == region_keys_.size();
}

void SearchAgent::See(std::span<const TargetSighting> sightings) {
  for (const TargetSighting& s : sightings) known_targets_.emplace(s.id.value, s.position_m);
}

Vec3 SearchAgent::GoalFor(const VertexIndex& v) const {
  // a covering vertex may lie just outside the walls; the nearest reachable point still sees
  // every point of its cell inside the region (projection onto the box is non-expansive)
  return context_.region.Clamp(lattice_.Position(v), wall_margin_m_);
}

bool SearchAgent::InsideRegion(const Vec3& p) const {
  return context_.region.Contains(p, wall_margin_m_);
}

void GridSearchAgent::PickNextGoal(const Vec3&) {
  // eq. search: uniform over unvisited neighbours Ŝ, else uniform over the neighbours S
  std::vector<VertexIndex> unvisited;
  std::vector<VertexIndex> all;
  for (const VertexIndex& v : lattice_.Neighbours(current_, config_.neighbourhood)) {
    const auto n = RegionIndex(VertexKey(v));
    if (!n) continue;
    all.push_back(v);
    if (!visited(*n)) unvisited.push_back(v);
  }
  const std::vector<VertexIndex>& pool = unvisited.empty() ? all : unvisited;
  if (pool.empty()) return;
  current_ = pool[rng_.UniformInt(pool.size())];
  goal_m_ = GoalFor(current_);
}

SearchAlgorithm::SearchAlgorithm(const RunContext& run, AgentFactory factory, Summary labels)
    : run_(run), factory_(std::move(factory)), labels_(std::move(labels)) {}

RoundRule SearchAlgorithm::Rounds() const {
  RoundRule rule;
  rule.kind = RoundRule::Kind::kArrival;
  // a Lévy jump may cross the whole region: allow several crossings at top speed
  const double diagonal_m = Norm(run_.world.region.Size());
  const double v_max = std::max(run_.world.profile.v_max_m_s, 1e-3);
  rule.timeout_s = 3.0 * diagonal_m / v_max + 30.0;
  return rule;
}

std::vector<std::string> SearchAlgorithm::MetricColumns() const {
  return {"targets_found", "vertices_visited", "revisits", "agents_done"};
}

void SearchAlgorithm::EndTick(const engine::Snapshot& snapshot, std::span<Agent* const> agents) {
  Observe(snapshot, agents);
}

void SearchAlgorithm::Observe(const engine::Snapshot& snapshot, std::span<Agent* const> agents) {
  // a stop may come mid-round (a sighting): such a round counts as begun
  observed_ = true;
  const bool round_ended = snapshot.round > last_round_;
  last_round_ = snapshot.round;
  const auto rounds_so_far = static_cast<int64_t>(snapshot.round + (round_ended ? 0 : 1));

  // true target state
  targets_total_ = static_cast<uint32_t>(snapshot.targets.size());
  first_detect_s_.assign(snapshot.targets.size(), -1.0);
  targets_found_ = 0;
  for (size_t t = 0; t < snapshot.targets.size(); ++t) {
    if (!snapshot.targets[t].found) continue;
    ++targets_found_;
    first_detect_s_[t] = snapshot.targets[t].first_detect_time_s;
  }
  const bool all_found = targets_found_ == targets_total_;
  if (all_found && rounds_to_find_all_ < 0) {
    rounds_to_find_all_ = rounds_so_far;
    seconds_to_find_all_ = snapshot.time_s;
  }

  // a stop is right only if every target was really found when the agent stopped
  stopped_.resize(agents.size(), 0);
  uint32_t live = 0;
  uint32_t done = 0;
  for (size_t i = 0; i < agents.size(); ++i) {
    const auto* agent = dynamic_cast<const SearchAgent*>(agents[i]);
    if (agent == nullptr) continue;
    if (agent->done() && !stopped_[i]) {
      stopped_[i] = 1;
      any_stop_ = true;
      stops_correct_ = stops_correct_ && all_found;
    }
    if (i < snapshot.vehicles.size() && snapshot.vehicles[i].alive) {
      ++live;
      if (agent->done()) ++done;
    }
  }
  agents_done_ = done;

  // the run's stop: every live agent done
  if (!finished_ && live > 0 && done == live) {
    finished_ = true;
    rounds_to_stop_ = rounds_so_far;
    seconds_to_stop_ = snapshot.time_s;
    path_to_stop_m_ = 0.0;
    for (const auto& v : snapshot.vehicles) path_to_stop_m_ += v.path_length_m;
    // the stop can come at a round start, after the last agents' grids were reconciled but
    // before another round end would measure them: the grids are measured as the run ends
    const SearchAgent* reference = nullptr;
    for (size_t i = 0; i < agents.size() && reference == nullptr; ++i) {
      const bool alive = i < snapshot.vehicles.size() && snapshot.vehicles[i].alive;
      if (alive) reference = dynamic_cast<const SearchAgent*>(agents[i]);
    }
    MeasureGrids(snapshot, agents, reference);
  }
}

void SearchAlgorithm::MeasureGrids(const engine::Snapshot& snapshot,
                                   std::span<Agent* const> agents,
                                   const SearchAgent* reference) {
  if (reference != nullptr) {
    uses_grid_ = reference->uses_grid();
    grid_tolerance_m_ = reference->agreement_tolerance_m();
  }
  // agents without a grid (continuous Lévy) have no consensus: their search starts at once
  if (reference != nullptr && !reference->uses_grid() && consensus_rounds_ < 0) {
    consensus_rounds_ = 0;
  }
  // how far the agents' frozen grids are from one common grid (0 when consensus converged), at
  // every round end once all are frozen: parts that agreed apart converge when they meet
  if (reference != nullptr && reference->grid_fixed()) {
    double mismatch_m = 0.0;
    bool all_fixed = true;
    uint64_t adoptions = 0;
    const Lattice& common = reference->lattice();
    for (size_t i = 0; i < agents.size(); ++i) {
      const auto* agent = dynamic_cast<const SearchAgent*>(agents[i]);
      if (agent == nullptr) continue;
      adoptions += agent->adoptions();
      // a failed vehicle's grid no longer matters
      if (i < snapshot.vehicles.size() && !snapshot.vehicles[i].alive) continue;
      all_fixed = all_fixed && agent->grid_fixed();
      const Vec3 origin_m = agent->lattice().frame().origin_m;
      mismatch_m =
          std::max(mismatch_m, Distance(origin_m, common.Position(common.Nearest(origin_m))));
    }
    grid_adoptions_ = adoptions;
    if (all_fixed) {
      grid_mismatch_m_ = mismatch_m;
      if (consensus_rounds_ < 0) consensus_rounds_ = static_cast<int64_t>(snapshot.round);
    }
  }
}

void SearchAlgorithm::EndRound(const engine::Snapshot& snapshot, std::span<Agent* const> agents,
                               std::vector<double>& row) {
  Observe(snapshot, agents);

  // union of the vertices the agents arrived at, and revisits
  arrivals_seen_.resize(agents.size(), 0);
  const SearchAgent* reference = nullptr;
  uint64_t widened = 0;
  for (size_t i = 0; i < agents.size(); ++i) {
    const auto* agent = dynamic_cast<const SearchAgent*>(agents[i]);
    if (agent == nullptr) continue;
    const auto arrivals = agent->arrivals();
    for (size_t a = arrivals_seen_[i]; a < arrivals.size(); ++a) {
      if (visits_[arrivals[a]]++ > 0) ++revisits_;
    }
    arrivals_seen_[i] = arrivals.size();
    const bool alive = i < snapshot.vehicles.size() && snapshot.vehicles[i].alive;
    if (alive && reference == nullptr) reference = agent;
    widened += agent->widened();
  }
  agents_widened_ = widened;

  MeasureGrids(snapshot, agents, reference);

  // what Draw shows: visited vertices and, on a frozen grid, the vacant region vertices
  drawn_visited_m_.clear();
  drawn_vacant_m_.clear();
  if (reference != nullptr) {
    const Lattice& lattice = reference->lattice();
    for (const auto& [key, count] : visits_) {
      drawn_visited_m_.push_back(lattice.Position(VertexFromKey(key)));
    }
    for (uint64_t key : reference->region_keys()) {
      if (visits_.count(key) == 0) drawn_vacant_m_.push_back(lattice.Position(VertexFromKey(key)));
    }
  }

  row.push_back(static_cast<double>(targets_found_));
  row.push_back(static_cast<double>(visits_.size()));
  row.push_back(static_cast<double>(revisits_));
  row.push_back(static_cast<double>(agents_done_));
}

bool SearchAlgorithm::Success() const { return observed_ && targets_found_ == targets_total_; }

Summary SearchAlgorithm::Summarize() const {
  Summary summary = labels_;
  summary.emplace_back("targets_total", static_cast<int64_t>(targets_total_));
  summary.emplace_back("targets_found", static_cast<int64_t>(targets_found_));
  summary.emplace_back("stop_correct", any_stop_ && stops_correct_);
  summary.emplace_back("consensus_rounds", consensus_rounds_);
  summary.emplace_back("rounds_to_stop", rounds_to_stop_);
  summary.emplace_back("seconds_to_stop", seconds_to_stop_);
  summary.emplace_back("path_length_to_stop_m", path_to_stop_m_);
  summary.emplace_back("rounds_to_find_all", rounds_to_find_all_);
  // the thesis's steps: search rounds after the common grid (the union stop less consensus)
  // (0 when every target was seen before the grid was agreed)
  summary.emplace_back("search_steps",
                       rounds_to_find_all_ >= 0 && consensus_rounds_ >= 0
                           ? std::max(rounds_to_find_all_ - consensus_rounds_, int64_t{0})
                           : int64_t{-1});
  summary.emplace_back("seconds_to_find_all", seconds_to_find_all_);
  summary.emplace_back("first_detect_times_s", first_detect_s_);
  summary.emplace_back("vertices_visited", static_cast<int64_t>(visits_.size()));
  summary.emplace_back("revisits", static_cast<int64_t>(revisits_));
  summary.emplace_back("grid_mismatch_m", grid_mismatch_m_);
  // every live agent ended on one grid, within the agreement tolerance (no grid: true)
  summary.emplace_back("grids_agreed", !uses_grid_ || (grid_mismatch_m_ >= 0.0 &&
                                                       grid_mismatch_m_ <= grid_tolerance_m_));
  summary.emplace_back("grid_adoptions", static_cast<int64_t>(grid_adoptions_));
  summary.emplace_back("agents_widened", static_cast<int64_t>(agents_widened_));
  return summary;
}

Overlay SearchAlgorithm::Draw(const engine::Snapshot&) const {
  Overlay overlay;
  for (const Vec3& p : drawn_vacant_m_) overlay.points.push_back({p, OverlayPoint::Style::kVacant});
  for (const Vec3& p : drawn_visited_m_) {
    overlay.points.push_back({p, OverlayPoint::Style::kVisited});
  }
  overlay.Label(OverlayPoint::Style::kVacant, "vertex not visited");
  overlay.Label(OverlayPoint::Style::kVisited, "vertex visited");
  overlay.headline =
      "targets " + std::to_string(targets_found_) + "/" + std::to_string(targets_total_);
  return overlay;
}

bool ParseStopRule(std::string_view name, StopRule& rule) {
  if (name == "known_count") {
    rule = StopRule::kKnownCount;
    return true;
  }
  if (name == "unknown_count") {
    rule = StopRule::kUnknownCount;
    return true;
  }
  return false;
}

std::vector<ParamSpec> SearchGridParams() {
  std::vector<ParamSpec> specs;
  ParamSpec grid = Spec("grid", ParamKind::kChoice, std::string("truncated_octahedron"),
                        "grid of the search (ch. 2 grids)");
  grid.choices = {"truncated_octahedron", "cube", "hexagonal_prism", "rhombic_dodecahedron"};
  specs.push_back(grid);
  ParamSpec nbhd = Spec("neighbourhood", ParamKind::kChoice, std::string("face"),
                        "neighbour vertices: Voronoi faces, closest shell, or 26-cell index box");
  nbhd.choices = {"face", "nearest", "index27"};
  specs.push_back(nbhd);
  ParamSpec set =
      Spec("vertex_set", ParamKind::kChoice, std::string("covering"),
           "inside = the thesis's V∩M (gaps at the walls); covering = every cell meeting M");
  set.choices = {"inside", "covering"};
  specs.push_back(set);
  specs.push_back(NumberSpec("agreement_tolerance_m", ParamKind::kNumber, 0.05,
                             "the grid consensus (eqs. cons3-cons4) ends when the agent's seed "
                             "and every neighbour's are within this, m",
                             0.0, true));
  specs.push_back(NumberSpec("agreement_rounds", ParamKind::kInt, int64_t{3},
                             "consecutive agreed rounds before an agent freezes its grid", 1.0,
                             false));
  ParamSpec motion =
      Spec("consensus_motion", ParamKind::kChoice, std::string("each_round"),
           "each_round = eq. cons4 as written (to the nearest vertex every consensus round); "
           "after_agreement = hold the deployed position until the grid is frozen (keeps a "
           "sparse network connected)");
  motion.choices = {"each_round", "after_agreement"};
  specs.push_back(motion);
  ParamSpec tolerance = Spec("arrival_tolerance_m", ParamKind::kNumber, 0.5,
                             "distance from a goal that counts as arrived, m");
  tolerance.min = 0;
  tolerance.min_exclusive = true;
  specs.push_back(tolerance);
  return specs;
}

SearchConfig SearchConfigFrom(const ParamSet& params, const RunContext& run) {
  SearchConfig config;
  if (!ParseGridKind(params.Choice("grid"), config.grid)) {
    throw ParamError("grid", "unknown grid '" + params.Choice("grid") + "'");
  }
  if (!ParseNeighbourhood(params.Choice("neighbourhood"), config.neighbourhood)) {
    throw ParamError("neighbourhood",
                     "unknown neighbourhood '" + params.Choice("neighbourhood") + "'");
  }
  RequireSpanningNeighbourhood(config.grid, config.neighbourhood);
  config.vertex_set =
      params.Choice("vertex_set") == "inside" ? VertexSet::kInside : VertexSet::kCovering;
  RequireUsableGrid(config.grid, run);
  config.agreement_tolerance_m = params.Number("agreement_tolerance_m");
  config.agreement_rounds = static_cast<uint32_t>(params.Int("agreement_rounds"));
  config.consensus_moves_each_round = params.Choice("consensus_motion") == "each_round";
  config.guidance.arrival_tolerance_m = params.Number("arrival_tolerance_m");
  config.targets_total = run.targets_total;
  return config;
}

std::vector<ParamWarning> KnownCountRemarks(const RunContext& run) {
  if (run.targets_total > 0) return {};
  return {{"targets.static.count",
           "no targets: the stop rule known_count (every target found) is met at once, as "
           "soon as the grid is agreed"}};
}

Summary SearchLabels(const SearchConfig& config, const std::string& method) {
  Summary labels;
  labels.emplace_back("method", method);
  // named even for the continuous Lévy flight, whose grid only indexes the visited metric
  labels.emplace_back("grid", std::string(GridName(config.grid)));
  labels.emplace_back("neighbourhood", std::string(NeighbourhoodName(config.neighbourhood)));
  labels.emplace_back("vertex_set", std::string(VertexSetName(config.vertex_set)));
  labels.emplace_back("consensus_motion", std::string(config.consensus_moves_each_round
                                                          ? "each_round"
                                                          : "after_agreement"));
  labels.emplace_back("stop_rule", std::string(StopRuleName(config.stop_rule)));
  return labels;
}

AlgorithmInfo GridSearchAlgorithmInfo() {
  AlgorithmInfo info;
  info.name = "grid_search";
  info.doc = "ch. 3 random search on a common grid: unvisited neighbour vertices first";
  info.params = SearchGridParams();
  ParamSpec stop =
      Spec("stop_rule", ParamKind::kChoice, std::string("known_count"),
           "known_count: stop when all targets are known found; unknown_count: when every "
           "vertex is known visited");
  stop.choices = {"known_count", "unknown_count"};
  info.params.push_back(stop);
  info.make = [](const ParamSet& params, const RunContext& run) -> std::unique_ptr<Algorithm> {
    SearchConfig config = SearchConfigFrom(params, run);
    if (!ParseStopRule(params.Choice("stop_rule"), config.stop_rule)) {
      throw ParamError("stop_rule", "unknown stop rule '" + params.Choice("stop_rule") + "'");
    }
    auto factory = [config](VehicleId) -> std::unique_ptr<SearchAgent> {
      return std::make_unique<GridSearchAgent>(config);
    };
    return std::make_unique<SearchAlgorithm>(run, factory, SearchLabels(config, "neighbouring"));
  };
  info.remarks = [](const ParamSet& params, const RunContext& run) {
    return params.Choice("stop_rule") == "known_count" ? KnownCountRemarks(run)
                                                       : std::vector<ParamWarning>{};
  };
  return info;
}

}  // namespace swarm3d::controllers
