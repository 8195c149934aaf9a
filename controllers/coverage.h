// Complete sensing coverage of thesis ch. 2: consensus on a common grid (eqs. cons1, cons2, and
// "common" for the frame when shapes need it), then random spreading into vacant neighbour
// vertices (eq. "random coverage") until every vertex of a target set is occupied.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "controllers/agent.h"
#include "controllers/algorithm.h"
#include "controllers/guidance.h"
#include "controllers/lattice.h"
#include "controllers/registry.h"
#include "controllers/stations.h"

namespace swarm3d::controllers {

/// How far from a wall a vehicle holds a vertex that lies beyond it (the agents hold, and the
/// judge measures, the same clamped point), m: a surface gap of 1.5 m, so a vehicle flying
/// between two such points along a wall, or holding one, has room beyond the avoidance's own
/// wall clearance (0.3 m by default) to turn and to pass another holder. At 0.5 m, 0.2 m
/// beyond it, any heading error toward the wall was capped by the wall's half-space, and the
/// vehicle that set a round's length had touched that clearance in most rounds of `intruders`.
inline constexpr double kCoverageWallClearance_m = 1.5;

/// How spreading agents enter vacant vertices.
enum class SpreadRule {
  kExclusive,  ///< a vertex takes at most one newcomer per round (claims with random tickets)
  kLiteral,    ///< the thesis's rule: every agent moves at once, several may enter one vertex
  kGradient,   ///< exclusive claims, but one holder per vertex stays and the other vehicles
               ///< (guests) follow hop counts to the nearest vacancy their neighbours know of
};

/// Hop count of a vehicle that knows of no vacancy (gradient rule).
inline constexpr uint16_t kNoVacancy = 0xffff;

struct SpreadParams {
  GridKind grid = GridKind::kTruncatedOctahedron;
  VertexSet set = VertexSet::kInside;
  Neighbourhood neighbourhood = Neighbourhood::kFace;
  SpreadRule rule = SpreadRule::kExclusive;
  bool agree_orientation = false;       ///< also agree on yaw and pitch (eq. "common", shapes)
  double agreement_tolerance_m = 0.05;  ///< seeds within this count as agreed, m
  int agreement_rounds = 3;             ///< consecutive agreed rounds before spreading
  double comm_margin_m = 1.0;           ///< slack on R_c for vehicles not exactly on a vertex, m
  double round_timeout_s = 60.0;        ///< a round ends after this even if some are not there
  /// messages may be lost (the scenario's comms.loss > 0): senders not heard again are assumed
  /// to hold, and may claim, what they last said, so a lost claim puts no second newcomer on a
  /// vertex (slower: a vehicle gone out of range blocks entries near it for a few rounds)
  bool lossy_links = false;
  GuidanceParams guidance;
};

/// The target vertex set of the agreed grid (coverage: the region's; shapes: the shape's).
using TargetVertices = std::function<std::vector<VertexIndex>(const Lattice&, const engine::Box&)>;

/// A claim to enter a vacant vertex, decided in the next round where every rival claimant is
/// heard directly (`direct`, so one spreading round is one thesis step), else in the round after
/// (the rivals' claims relayed).
struct SpreadClaim {
  uint32_t from = 0;    ///< claimant's vehicle id
  uint64_t vertex = 0;  ///< VertexKey of the claimed vertex
  uint64_t round = 0;   ///< round the claim was made in
  uint64_t ticket = 0;  ///< random; the lowest ticket of a round wins the vertex
  bool direct = false;  ///< decided in round + 1 (every rival within R_c), else in round + 2

  /// The round the claim is decided in.
  uint64_t due() const { return round + (direct ? 1 : 2); }
};

enum class SpreadStage : uint8_t { kConsensus, kRelocate, kSpread };

/// No anchor yet: the agent still agrees on the grid by consensus.
inline constexpr uint32_t kNoAnchor = 0xffffffffu;

/// What a coverage or shape agent broadcasts each round.

struct SpreadMessage : MessagePayload {
  SpreadStage stage = SpreadStage::kConsensus;
  Vec3 seed_m;             ///< grid seed q_i (eq. cons1), after this round's update
  double yaw_rad = 0.0;    ///< frame yaw ψ_i (eq. "common")
  double pitch_rad = 0.0;  ///< frame pitch θ_i (eq. "common")
  uint64_t vertex = 0;     ///< VertexKey of the vertex it occupies at the end of this round
  Vec3 previous_m;         ///< where it was at this round's start (the relay's hearing point)
  bool has_claim = false;
  SpreadClaim claim;                   ///< its own claim made this round
  std::vector<SpreadClaim> relayed;    ///< claims it heard this round (two-hop information)
  bool heard_only_spreading = true;    ///< every sender it heard this round was spreading
  Vec3 base_m;                         ///< the point it holds a station about (its vertex), m
  int32_t station = kNoStation;        ///< its station about base_m (controllers/stations.h)
  bool guest = false;                  ///< gradient rule: on its vertex, but not its holder
  uint16_t vacancy_hops = kNoVacancy;  ///< gradient rule: hops from its vertex to a vacancy
  /// spreading: the id of the agent whose grid (seed_m, yaw, pitch) it uses, the lowest it knows
  uint32_t anchor = kNoAnchor;
  /// lossy links: the senders it heard this round and the vertex each named, by ascending id
  /// (what each claimed is in relayed), so a receiver that lost a sender's message still
  /// learns where it was and whether it claimed
  std::vector<std::pair<uint32_t, uint64_t>> heard_at;
};

/// One vehicle's coverage/shape controller: consensus, (relocation), spreading.
class SpreadAgent : public Agent {
 public:
  SpreadAgent(const SpreadParams& params, TargetVertices targets);

  void Reset(const AgentContext& context) override;
  Decision Step(const Observation& observation) override;

  SpreadStage stage() const { return stage_; }
  const Vec3& seed_m() const { return seed_m_; }
  double yaw_rad() const { return yaw_rad_; }
  double pitch_rad() const { return pitch_rad_; }
  /// The grid the agent uses now (its current seed and frame).
  Lattice CurrentLattice() const;
  /// The vertex the agent is at or flying to (valid in kRelocate and kSpread).
  VertexIndex vertex() const { return vertex_; }
  /// The vertex's flying point (its position, kept off the walls), on the grid it was chosen
  /// on (in consensus eq. cons2's q_i(K), the seed the round started with).
  const Vec3& base_m() const { return base_m_; }
  /// The point it flies to now: its station about its vertex.
  const Vec3& goal_m() const { return goal_m_; }
  bool has_seed() const { return has_seed_; }

 private:
  void ConsensusRound(const Observation& o, SpreadMessage& out);
  void SpreadRound(const Observation& o, SpreadMessage& out);
  /// What every message says of its sender: stage, grid seed and frame, vertex, position.
  void DescribeSelf(const Observation& o, SpreadMessage& out) const;
  void EnterSpreading(const Observation& o);
  /// Spreading: adopts the grid of the lowest-id anchor a spreading sender names.
  void FollowAnchor(const Observation& o);
  /// targets_ from the current grid.
  void ComputeTargets();
  /// The target vertex of `lattice` nearest p (eq. cons2's C[q](p)).
  VertexIndex NearestTarget(const Lattice& lattice, const Vec3& p) const;
  /// The point of the region (off its walls) nearest a vertex position: the flying goal.
  Vec3 Reachable(const Vec3& p) const;
  /// Whether a claim made from vertex position q would have reached this agent (directly, or
  /// relayed by a sender it heard this round).
  bool Covered(const Vec3& q, const Vec3& self_m) const;
  /// Whether every vertex a rival claimant of u could claim from (a neighbour of u) is heard
  /// from this agent's vertex: directly within R_c less the margin, or with `relays` also
  /// through a relay heard this round.
  bool RivalsHeard(const Lattice& lattice, const VertexIndex& u, bool relays) const;
  /// The station about base_m_ among the senders that hold the same point: the flying goal.
  void TakeStation(const Observation& o, SpreadMessage& out);
  /// Keeps what a sender said: where it is, what it claimed, whether it may claim.
  void Remember(VehicleId from, const SpreadMessage& p, uint64_t now);
  /// Whether a claim on u may be decided now: every sender that could claim u (last heard on,
  /// or claiming, a neighbour vertex of u within R_c) was heard again this round, so a lost
  /// message cannot have hidden a rival's claim.
  /// `told` is the round whose messages carry the rivals' claims: the deciding round for a
  /// direct claim, the one after the claim for a relayed one.
  bool KnownRivalsHeard(const Lattice& lattice, const VertexIndex& u, uint64_t now,
                        uint64_t told) const;
  /// Gradient rule: keeps one holder per target vertex (the lowest id; a second one, met
  /// through a lost claim, becomes a guest), and makes a guest alone there its holder.
  void UpdateHolding(const Observation& o, bool on_target);
  /// Gradient rule: a guest's move toward the nearest vacancy it has heard of (false: none).
  bool FollowGradient(const Lattice& lattice, const std::map<uint64_t, uint16_t>& hops_at);
  /// Gradient rule: hops from the agent's vertex to the nearest vacancy it knows of.
  uint16_t VacancyHops(const Lattice& lattice, const std::set<uint64_t>& occupied,
                       const std::map<uint64_t, uint16_t>& hops_at) const;

  SpreadParams params_;
  TargetVertices targets_fn_;
  AgentContext context_;
  Guidance guidance_;
  engine::Rng rng_{0};
  SpreadStage stage_ = SpreadStage::kConsensus;
  bool has_seed_ = false;
  Vec3 seed_m_;
  double yaw_rad_ = 0.0, pitch_rad_ = 0.0;
  int agreed_rounds_ = 0;
  VertexIndex vertex_;
  Vec3 base_m_;  ///< the vertex's flying point (off the walls)
  int32_t station_ = kNoStation;
  Vec3 station_base_m_;         ///< the point station_ is about
  Vec3 goal_m_;                 ///< the station about base_m_ it flies to
  std::set<uint64_t> targets_;  ///< VertexKeys of the target set of the current grid
  /// spreading: whose grid it uses (itself when it starts spreading, then the lowest id heard)
  uint32_t anchor_ = kNoAnchor;
  bool has_claim_ = false;
  SpreadClaim claim_;
  bool holder_ = false;  ///< gradient rule: holds its target vertex (else a guest there)
  /// gradient rule: rounds left before a holder that became a guest may claim (its neighbours
  /// must first hear, or forget, that it no longer only holds)
  uint64_t demoted_rounds_ = 0;
  /// every claim any vehicle can make is decided directly (R_c − margin covers two neighbour
  /// distances): only then may a vehicle claim again in the round it wins, from where it is not
  /// yet, without missing a rival's pending relayed claim
  bool all_direct_ = false;
  /// senders heard in recent rounds: where they said they are and what they claimed
  struct Heard {
    uint32_t id = 0;
    uint64_t vertex = 0;   ///< VertexKey of the vertex it said it holds or flies to
    uint64_t claimed = 0;  ///< VertexKey of the vertex it claimed then (its next vertex)
    bool has_claim = false;
    bool may_claim = true;      ///< gradient rule: a guest (a holder never claims)
    uint64_t round = 0;         ///< the round it was last heard in
    uint32_t rounds_heard = 0;  ///< bit k: heard in round `round − k`
  };
  std::vector<Heard> heard_;
  std::vector<SpreadClaim> known_claims_;  ///< claims heard (direct and relayed), recent rounds
  /// lossy links: senders whose last-round message a relay heard, with the vertex it named
  /// (ascending id)
  std::vector<std::pair<uint32_t, uint64_t>> told_by_relay_;
  std::vector<uint8_t> claim_seen_;        ///< scratch: (round mod 4, claimant) already known
  /// where this round's senders were when they heard last round's claims (relay points)
  std::vector<Vec3> hearers_;
};

/// What the evaluator measures at a round end.
struct SpreadMeasures {
  uint64_t vertices = 0;    ///< target vertices of the reference grid
  uint64_t occupied = 0;    ///< target vertices with a live vehicle on them
  uint64_t shared = 0;      ///< live vehicles on a target vertex another vehicle also holds
  uint64_t off_target = 0;  ///< live vehicles not on a target vertex
  uint32_t live = 0;
  uint32_t spreading = 0;           ///< live agents in the spreading stage
  double agreement_spread_m = 0.0;  ///< max distance of a live agent's seed to their mean
};

/// The run-level coverage algorithm: arrival rounds, occupancy judged from the snapshot.
class CoverageAlgorithm : public Algorithm {
 public:
  /// targets gives the target set of a grid; the covered-volume sample is drawn from the
  /// evaluator stream of the run's seed.
  CoverageAlgorithm(const SpreadParams& params, TargetVertices targets, const RunContext& run);

  RoundRule Rounds() const override;
  std::unique_ptr<Agent> MakeAgent(VehicleId id) override;
  std::vector<std::string> MetricColumns() const override;
  void EndRound(const engine::Snapshot& snapshot, std::span<Agent* const> agents,
                std::vector<double>& row) override;
  bool Finished() const override;
  bool Success() const override { return full_; }
  Summary Summarize() const override;
  /// Vertices of the target set held.
  double Progress() const override { return static_cast<double>(last_.occupied); }
  /// Occupancy over rounds, with the thesis's steps to full coverage on this grid (Table comp1)
  /// marked after the run's consensus ended.
  Headline HeadlineMetric() const override;
  Overlay Draw(const engine::Snapshot& snapshot) const override;

  /// The measures of a snapshot on the reference grid (the lowest-id spreading agent's).
  SpreadMeasures Measure(const engine::Snapshot& snapshot, std::span<Agent* const> agents);

 protected:
  /// Whether a measured round counts as the goal (coverage: every target vertex occupied).
  virtual bool Full(const SpreadMeasures& m) const;
  const SpreadParams& params() const { return params_; }
  const SpreadMeasures& last() const { return last_; }

 private:
  SpreadParams params_;
  TargetVertices targets_fn_;
  RunContext run_;
  std::vector<Vec3> samples_m_;  ///< fixed covered-volume sample points
  bool full_ = false;
  bool intruders_pending_ = false;
  uint64_t rounds_to_full_ = 0;
  double seconds_to_full_ = -1.0;
  int64_t consensus_rounds_ = -1;
  int64_t rounds_to_90pct_ = -1;  ///< first round after consensus with 90 % of the targets held
  SpreadMeasures last_;
  std::vector<double> intruder_detect_s_;
  std::vector<double> intruder_entry_s_;  ///< when each intruder came inside, −1 until then
  std::vector<OverlayPoint> overlay_;
};

/// Steps to full coverage the thesis measured on this grid (ch. 2, Table comp1, one region:
/// truncated octahedron 17 on 100 vertices, cube 28 on 172, hexagonal prism 23 on 140,
/// rhombic dodecahedron 22 on 142).
int ThesisCoverageSteps(GridKind grid);

/// Parses "exclusive" / "literal" / "gradient".
bool ParseSpreadRule(std::string_view name, SpreadRule& rule);
/// Parses "inside" / "covering".
bool ParseVertexSet(std::string_view name, VertexSet& set);

/// The params every grid-spreading algorithm shares (grid, set, rule, tolerances, ...).
std::vector<ParamSpec> SpreadParamSpecs();
/// SpreadParams from a validated set of SpreadParamSpecs() keys.
SpreadParams SpreadParamsFrom(const ParamSet& set);

/// Name, parameter schema and factory of "coverage".
AlgorithmInfo CoverageAlgorithmInfo();

}  // namespace swarm3d::controllers
