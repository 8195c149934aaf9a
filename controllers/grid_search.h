// Grid random search (thesis ch. 3): agents agree on a common grid by consensus, then move each
// round to a uniform unvisited neighbour vertex, sharing visited vertices and detected targets.
// SearchAgent and SearchAlgorithm are the parts the Lévy searches of ch. 4–5 reuse.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/algorithm.h"
#include "controllers/guidance.h"
#include "controllers/lattice.h"
#include "controllers/registry.h"

namespace swarm3d::controllers {

/// When a search agent stops, judged on its own knowledge only.
enum class StopRule {
  kKnownCount,    ///< it knows targets_total targets are found (eq. stop2)
  kUnknownCount,  ///< its map has every vertex of the region visited (eq. stop1)
};

/// A target as an agent knows it: id and where it was seen.
struct KnownTarget {
  TargetId id;
  Vec3 position_m;
};

/// What a search agent broadcasts each round.
struct SearchMessage : MessagePayload {
  Vec3 grid_seed_m;                  ///< q_i, the consensus variable that places the grid
  uint32_t grid_id = 0;              ///< lowest vehicle id whose seed went into the grid
  bool grid_fixed = false;           ///< the sender has ended its consensus phase
  std::vector<uint64_t> visited;     ///< VertexKey of every vertex it knows visited, ascending
  std::vector<KnownTarget> targets;  ///< targets it knows found, by ascending id
};

/// Settings shared by every search agent.
struct SearchConfig {
  GridKind grid = GridKind::kTruncatedOctahedron;
  Neighbourhood neighbourhood = Neighbourhood::kFace;
  VertexSet vertex_set = VertexSet::kCovering;
  StopRule stop_rule = StopRule::kKnownCount;
  bool use_grid = true;            ///< false: continuous moves, no consensus, no vertex set
  bool share_visited = true;       ///< broadcast and merge visited vertices
  /// Consensus (eqs. cons3–cons4) ends by the local agreement test: own seed moved and every
  /// neighbour's seed within agreement_tolerance_m, for agreement_rounds rounds in a row
  /// (0: the grid is frozen on the agent's own seed at once, for ideal harnesses).
  double agreement_tolerance_m = 0.05;
  uint32_t agreement_rounds = 3;
  /// eq. cons4 as written: every consensus round the agent flies to the nearest vertex of its
  /// current grid. false: it holds where it was deployed until its grid is frozen, so that the
  /// network it was deployed in stays connected for the consensus (moves of up to R_s can break
  /// links when R_c is near the grid's neighbour distance)
  bool consensus_moves_each_round = true;
  uint32_t targets_total = 0;      ///< the known target count (scenario 1 of ch. 3)
  GuidanceParams guidance;
};

/// The grid that stands when two frozen grids meet: the lower grid id (the lowest vehicle id
/// that went into its consensus), then the lower seed.
bool GridPrecedes(uint32_t id_a, const Vec3& a, uint32_t id_b, const Vec3& b);

/// A search agent: consensus on the grid, knowledge merging, guidance and the stop rules.
/// Subclasses choose the next goal (PickNextGoal).
class SearchAgent : public Agent {
 public:
  explicit SearchAgent(const SearchConfig& config);

  void Reset(const AgentContext& context) override;
  Decision Step(const Observation& observation) override;

  /// The agent's own stop rule is met.
  bool done() const { return done_; }
  /// The consensus phase is over and the grid is frozen.
  bool grid_fixed() const { return grid_fixed_; }
  /// Whether the agent searches on a grid (continuous Lévy agents do not, and agree on none).
  bool uses_grid() const { return config_.use_grid; }
  double agreement_tolerance_m() const { return config_.agreement_tolerance_m; }
  /// The agent's current grid (for continuous agents: a fixed grid used for metrics only).
  const Lattice& lattice() const { return lattice_; }
  /// Vertices of the region in the frozen grid, ascending VertexKey (empty before the freeze).
  std::span<const uint64_t> region_keys() const { return region_keys_; }
  /// Whether region_keys()[n] is known visited.
  bool visited(size_t n) const { return visited_[n] != 0; }
  /// Number of region vertices known visited.
  size_t visited_count() const { return visited_count_; }
  /// Targets the agent knows are found, by id.
  const std::map<uint32_t, Vec3>& known_targets() const { return known_targets_; }
  /// VertexKey of each vertex the agent itself arrived at during the search, in order
  /// (continuous agents: the vertex of the metric grid nearest each arrival).
  std::span<const uint64_t> arrivals() const { return arrivals_; }
  /// The point the agent is flying to.
  const Vec3& goal_m() const { return goal_m_; }

  /// Merges a neighbour's message into this agent's knowledge (visited vertices, targets).
  /// Two parts of the network that agreed apart (out of range of each other while they agreed)
  /// meet on different grids: the one whose grid has the higher grid_id adopts the other's and
  /// starts its visited map afresh from the sender's (its own vertices of the old grid are not
  /// carried over: snapping them would mark cells nobody searched). Returns whether it adopted.
  bool Merge(const SearchMessage& message);
  /// The id that names the agent's grid (the lowest vehicle id that took part in its consensus).
  uint32_t grid_id() const { return grid_id_; }
  /// How many times the agent adopted another part's grid.
  uint32_t adoptions() const { return adoptions_; }
  /// Records the agent's own sightings.
  void See(std::span<const TargetSighting> sightings);
  /// Index of a key in region_keys(), if it is a region vertex.
  std::optional<size_t> RegionIndex(uint64_t key) const;
  /// With the `inside` set: the agent has visited every vertex of V ∩ M it knows of and now
  /// also searches the cells beyond (the covering set), where V ∩ M leaves gaps at the walls.
  bool widened() const { return widened_; }

 protected:
  /// Picks the next goal after an arrival in the search phase; sets goal_m_ (and, on a grid,
  /// current_). `from` is the vehicle's position.
  virtual void PickNextGoal(const Vec3& from) = 0;
  /// Marks a region vertex visited.
  void MarkVisited(uint64_t key);
  /// The goal point for a grid vertex: its position, kept inside the region.
  Vec3 GoalFor(const VertexIndex& v) const;
  /// Whether p is inside the region shrunk by the margin a vehicle keeps from the walls.
  bool InsideRegion(const Vec3& p) const;

  SearchConfig config_;
  AgentContext context_;
  engine::Rng rng_{0};
  Lattice lattice_;
  VertexIndex current_;
  Vec3 goal_m_;
  double wall_margin_m_ = 0.0;

 private:
  void StartRound(const Observation& observation, bool arrived);
  void Start(const Vec3& position_m);
  void FreezeGrid();
  bool StopRuleMet() const;
  /// `inside` set, every vertex of it visited: the cells V ∩ M leaves unseen join the search.
  void Widen();
  /// Takes the grid of seed_m (one that indexes about the same vertices), carrying over what
  /// it knows visited, its arrivals and its goal vertex, by position.
  void Rebase(const Vec3& seed_m, uint32_t grid_id);

  Guidance guidance_;
  bool started_ = false;
  bool grid_fixed_ = false;
  bool grid_settled_ = false;  ///< frozen, unchanged this round, every neighbour on the same grid
  uint32_t agreed_rounds_ = 0;
  uint32_t grid_id_ = 0;
  uint32_t adoptions_ = 0;
  bool done_ = false;
  Vec3 grid_seed_m_;
  std::vector<uint64_t> region_keys_;
  std::vector<uint8_t> visited_;
  size_t visited_count_ = 0;
  /// `inside` set: the covering vertices V ∩ M lacks (ascending), and those heard visited
  std::vector<uint64_t> gap_keys_;
  std::set<uint64_t> gap_visited_;
  bool widened_ = false;
  std::map<uint32_t, Vec3> known_targets_;
  std::vector<uint64_t> arrivals_;
};

/// Ch. 3 search: a uniform unvisited neighbour vertex, else a uniform neighbour (eq. search).
class GridSearchAgent : public SearchAgent {
 public:
  explicit GridSearchAgent(const SearchConfig& config) : SearchAgent(config) {}

 protected:
  void PickNextGoal(const Vec3& from) override;
};

/// The run-level judge of every search: true target state from the snapshot, the agents' stops.
class SearchAlgorithm : public Algorithm {
 public:
  using AgentFactory = std::function<std::unique_ptr<SearchAgent>(VehicleId)>;
  /// labels are summary entries naming the variant (method, grid, neighbourhood, ...).
  SearchAlgorithm(const RunContext& run, AgentFactory factory, Summary labels);

  RoundRule Rounds() const override;
  std::unique_ptr<Agent> MakeAgent(VehicleId id) override { return factory_(id); }
  std::vector<std::string> MetricColumns() const override;
  void EndRound(const engine::Snapshot& snapshot, std::span<Agent* const> agents,
                std::vector<double>& row) override;
  bool Finished() const override { return finished_; }
  bool Success() const override;
  Summary Summarize() const override;
  /// Targets found, then vertices visited; none for moving targets, which may return to
  /// vertices already searched however long the search has seen nothing new.
  double Progress() const override {
    if (run_.world.targets.moving_count > 0) return std::numeric_limits<double>::quiet_NaN();
    return 1e9 * targets_found_ + static_cast<double>(visits_.size());
  }
  Headline HeadlineMetric() const override {
    return {.column = "targets_found",
            .label = "targets found",
            .over_time = true,
            .summary_key = "seconds_to_find_all"};
  }
  Overlay Draw(const engine::Snapshot& snapshot) const override;
  void EndTick(const engine::Snapshot& snapshot, std::span<Agent* const> agents) override;

 private:
  /// Per tick: true target state, stops judged against it, the run's stop.
  void Observe(const engine::Snapshot& snapshot, std::span<Agent* const> agents);
  /// consensus_rounds_, grid_mismatch_m_ and grid_adoptions_ from the agents' grids now,
  /// measured against reference's (the first live agent's); nullptr measures nothing.
  void MeasureGrids(const engine::Snapshot& snapshot, std::span<Agent* const> agents,
                    const SearchAgent* reference);

  RunContext run_;
  AgentFactory factory_;
  Summary labels_;
  bool observed_ = false;
  uint64_t last_round_ = 0;
  std::vector<double> first_detect_s_;
  uint32_t targets_total_ = 0;
  uint32_t targets_found_ = 0;
  std::vector<uint8_t> stopped_;  ///< per vehicle: its stop has been judged
  bool any_stop_ = false;
  bool stops_correct_ = true;
  bool finished_ = false;
  int64_t rounds_to_stop_ = -1;
  double seconds_to_stop_ = -1.0;
  double path_to_stop_m_ = -1.0;
  int64_t rounds_to_find_all_ = -1;
  double seconds_to_find_all_ = -1.0;
  std::map<uint64_t, uint32_t> visits_;  ///< union of arrivals: VertexKey → count
  std::vector<size_t> arrivals_seen_;    ///< per vehicle: arrivals already counted
  uint64_t revisits_ = 0;
  uint32_t agents_done_ = 0;
  /// how far the agents' grids are from one common grid at the last round end (−1 until every
  /// agent's grid is frozen)
  double grid_mismatch_m_ = -1.0;
  double grid_tolerance_m_ = 0.0;  ///< the agents' agreement tolerance
  bool uses_grid_ = true;          ///< false for the continuous Lévy flight (no consensus)
  int64_t consensus_rounds_ = -1;  ///< rounds until every live agent's grid was frozen
  uint64_t grid_adoptions_ = 0;    ///< grids adopted when parts that agreed apart met
  uint64_t agents_widened_ = 0;    ///< `inside` set: agents searching the gaps beyond V ∩ M
  std::vector<Vec3> drawn_visited_m_;
  std::vector<Vec3> drawn_vacant_m_;
};

/// Parses "known_count" / "unknown_count".
bool ParseStopRule(std::string_view name, StopRule& rule);
/// The common parameters of the grid searches (grid, neighbourhood, vertex set, consensus, ...).
std::vector<ParamSpec> SearchGridParams();
/// Fills the grid parts of a SearchConfig from validated params; throws ParamError.
SearchConfig SearchConfigFrom(const ParamSet& params, const RunContext& run);
/// The remark for a known-count stop with no targets to find (met before the search starts).
std::vector<ParamWarning> KnownCountRemarks(const RunContext& run);
/// The summary entries naming a search variant: method, grid, neighbourhood, vertex set, stop.
Summary SearchLabels(const SearchConfig& config, const std::string& method);

/// The "grid_search" algorithm of the registry.
AlgorithmInfo GridSearchAlgorithmInfo();

}  // namespace swarm3d::controllers
