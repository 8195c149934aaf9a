// The onboard side of complete sensing coverage (thesis ch. 2): each SpreadAgent agrees on the
// common grid by consensus (eqs. cons1, cons2), then spreads into vacant neighbour vertices
// (eq. "random coverage", with the exclusive or the literal rule). CoverageAlgorithm
// (coverage.cpp) judges the run.
#include <algorithm>
#include <cmath>
#include <limits>

#include "controllers/consensus.h"
#include "controllers/coverage.h"

namespace swarm3d::controllers {
namespace {

// two vehicles whose vertex points are this close hold stations about one point, m
constexpr double kSamePoint_m = 0.5;

}  // namespace

SpreadAgent::SpreadAgent(const SpreadParams& params, TargetVertices targets)
    : params_(params), targets_fn_(std::move(targets)) {}

void SpreadAgent::Reset(const AgentContext& context) {
  context_ = context;
  guidance_ = Guidance(context.profile, params_.guidance, context.avoidance, context.dt_s);
  rng_ = context.Stream();
  stage_ = SpreadStage::kConsensus;
  has_seed_ = false;
  seed_m_ = {};
  yaw_rad_ = pitch_rad_ = 0.0;
  agreed_rounds_ = 0;
  vertex_ = {};
  base_m_ = station_base_m_ = {};
  station_ = kNoStation;
  goal_m_ = {};
  targets_.clear();
  has_claim_ = false;
  claim_ = {};
  known_claims_.clear();
  hearers_.clear();
}

void SpreadAgent::DescribeSelf(const Observation& o, SpreadMessage& out) const {
  out.stage = stage_;
  out.seed_m = seed_m_;
  out.yaw_rad = yaw_rad_;
  out.pitch_rad = pitch_rad_;
  out.vertex = VertexKey(vertex_);
  out.previous_m = o.self.pose.position_m;
}

Lattice SpreadAgent::CurrentLattice() const {
  return Lattice(params_.grid, context_.sensing_range_m, GridFrame{seed_m_, yaw_rad_, pitch_rad_});
}

Decision SpreadAgent::Step(const Observation& o) {
  Decision decision;
  // the seed starts at the vehicle's own position, the frame at its own heading
  if (!has_seed_) {
    seed_m_ = o.self.pose.position_m;
    if (params_.agree_orientation) {
      yaw_rad_ = o.self.pose.yaw_rad;
      pitch_rad_ = o.self.pose.pitch_rad;
    }
    base_m_ = goal_m_ = seed_m_;
    has_seed_ = true;
  }
  if (o.round_start) {
    auto out = std::make_shared<SpreadMessage>();
    if (stage_ == SpreadStage::kConsensus) {
      ConsensusRound(o, *out);
    } else {
      SpreadRound(o, *out);
    }
    TakeStation(o, *out);
    decision.broadcast = std::move(out);
  }
  bool arrived = false;
  decision.command = guidance_.Fly(o, goal_m_, arrived);
  decision.at_goal = arrived;
  return decision;
}

void SpreadAgent::ConsensusRound(const Observation& o, SpreadMessage& out) {
  std::vector<Vec3> seeds;
  std::vector<double> yaws, pitches;
  std::vector<SpreadClaim> heard;
  for (const Message& m : o.inbox) {
    const auto* p = dynamic_cast<const SpreadMessage*>(m.payload.get());
    if (p == nullptr) continue;
    seeds.push_back(p->seed_m);
    yaws.push_back(p->yaw_rad);
    pitches.push_back(p->pitch_rad);
    if (p->has_claim) heard.push_back(p->claim);
  }
  // eq. cons1: the seed becomes the average of own and neighbours' seeds
  const Vec3 before = seed_m_;
  seed_m_ = ConsensusAverage(seed_m_, seeds);
  // eq. "common": the frame's yaw and pitch by the same averaging (circular, so ±π is harmless)
  double turned_rad = 0.0;
  if (params_.agree_orientation) {
    const double yaw = CircularMean(yaw_rad_, yaws);
    const double pitch = CircularMean(pitch_rad_, pitches);
    turned_rad = std::max(std::abs(engine::WrapAngle(yaw - yaw_rad_)),
                          std::abs(engine::WrapAngle(pitch - pitch_rad_)));
    for (size_t j = 0; j < yaws.size(); ++j) {
      turned_rad = std::max({turned_rad, std::abs(engine::WrapAngle(yaws[j] - yaw)),
                             std::abs(engine::WrapAngle(pitches[j] - pitch))});
    }
    yaw_rad_ = yaw;
    pitch_rad_ = pitch;
  }
  // agreement, decided locally: own change and every neighbour's seed within the tolerance (an
  // angle counts by the displacement it causes one R_s away), for several rounds in a row
  const double tol = params_.agreement_tolerance_m;
  const bool agreed = LocallyAgreed(before, seed_m_, seeds, tol) &&
                      turned_rad * context_.sensing_range_m <= tol;
  agreed_rounds_ = agreed ? agreed_rounds_ + 1 : 0;

  // eq. cons2: move to the nearest vertex of the grid the current seed defines
  const Lattice lattice = CurrentLattice();
  vertex_ = lattice.Nearest(o.self.pose.position_m);
  base_m_ = Reachable(lattice.Position(vertex_));
  if (agreed_rounds_ >= params_.agreement_rounds) EnterSpreading(o);

  DescribeSelf(o, out);
  out.relayed = std::move(heard);
  out.heard_only_spreading = false;
}

void SpreadAgent::EnterSpreading(const Observation& o) {
  const Lattice lattice = CurrentLattice();
  const std::vector<VertexIndex> targets = targets_fn_(lattice, context_.region);
  for (const VertexIndex& v : targets) targets_.insert(VertexKey(v));
  if (!params_.agree_orientation || targets.empty()) {
    stage_ = SpreadStage::kSpread;
    return;
  }
  // St2 (ch. 2.4): move to the closest vertex of the grid inside the shape
  double best = std::numeric_limits<double>::infinity();
  for (const VertexIndex& v : targets) {
    const double d = Distance(lattice.Position(v), o.self.pose.position_m);
    if (d < best) {
      best = d;
      vertex_ = v;
    }
  }
  base_m_ = Reachable(lattice.Position(vertex_));
  stage_ = SpreadStage::kRelocate;
}

Vec3 SpreadAgent::Reachable(const Vec3& p) const {
  // a vertex beyond a wall is flown to as near as the wall allows, so the vehicle arrives
  return context_.region.Clamp(p, context_.profile.radius_m + kCoverageWallClearance_m);
}

void SpreadAgent::TakeStation(const Observation& o, SpreadMessage& out) {
  // a new point drops the old station; the senders about the same point say which are taken
  if (Distance(base_m_, station_base_m_) > kSamePoint_m) station_ = kNoStation;
  std::vector<StationClaim> others;
  for (const Message& m : o.inbox) {
    const auto* p = dynamic_cast<const SpreadMessage*>(m.payload.get());
    if (p != nullptr && Distance(p->base_m, base_m_) <= kSamePoint_m) {
      others.push_back({m.from.value, p->station});
    }
  }
  const double clearance_m = context_.profile.radius_m + kCoverageWallClearance_m;
  const engine::Box allowed{context_.region.min + Vec3{1, 1, 1} * clearance_m,
                            context_.region.max - Vec3{1, 1, 1} * clearance_m};
  const double spacing_m = guidance_.StationSpacing();
  const bool can_hover = context_.profile.v_min_m_s <= 0.0;
  if (!others.empty()) {
    station_ = AssignStation(context_.id.value, station_, others);
  } else if (station_ == kNoStation) {
    // nobody said they hold this point (while the grids still move, nobody can): the first
    // station no vehicle the proximity sensor sees is on
    station_ = FreeStation(o, base_m_, spacing_m, can_hover, allowed, guidance_.avoidance().SafetyDistance());
  }
  station_base_m_ = base_m_;
  goal_m_ = StationPoint(base_m_, station_, spacing_m, can_hover, allowed);
  out.base_m = base_m_;
  out.station = station_;
}

bool SpreadAgent::Covered(const Vec3& q, const Vec3& self_m) const {
  const double reach = context_.comm_range_m - params_.comm_margin_m;
  if (Distance(self_m, q) <= reach) return true;
  for (const Vec3& h : hearers_) {
    if (Distance(h, q) <= reach) return true;
  }
  return false;
}

void SpreadAgent::SpreadRound(const Observation& o, SpreadMessage& out) {
  if (stage_ == SpreadStage::kRelocate) stage_ = SpreadStage::kSpread;
  const Lattice lattice = CurrentLattice();
  const uint64_t now = o.round;

  // what the messages tell: occupied vertices, claims (direct and relayed), who could relay
  std::set<uint64_t> occupied;
  std::vector<SpreadClaim> heard;
  bool senders_spreading = true;  // every sender heard is spreading
  bool only_spreading = true;     // ... and so is every sender they heard
  hearers_.clear();
  // the claims of the last four rounds, each once: a claim is its maker's and round's, relayed
  // verbatim, so the first copy heard stands for all (one slot per round mod 4 and claimant)
  std::erase_if(known_claims_, [&](const SpreadClaim& c) { return c.round + 3 < now; });
  const size_t n = context_.vehicle_count;
  claim_seen_.assign(4 * n, 0);
  const auto fresh = [&](const SpreadClaim& c) {
    if (c.round + 3 < now || c.from >= n) return false;
    uint8_t& seen = claim_seen_[(c.round % 4) * n + c.from];
    const bool first = seen == 0;
    seen = 1;
    return first;
  };
  for (const SpreadClaim& c : known_claims_) fresh(c);
  for (const Message& m : o.inbox) {
    const auto* p = dynamic_cast<const SpreadMessage*>(m.payload.get());
    if (p == nullptr) continue;
    hearers_.push_back(p->previous_m);
    if (p->stage == SpreadStage::kSpread) {
      occupied.insert(p->vertex);
    } else {
      senders_spreading = false;
    }
    only_spreading = only_spreading && p->heard_only_spreading;
    if (p->has_claim) heard.push_back(p->claim);
    for (const SpreadClaim& c : p->relayed) {
      if (fresh(c)) known_claims_.push_back(c);
    }
  }
  for (const SpreadClaim& c : heard) {
    if (fresh(c)) known_claims_.push_back(c);
  }
  only_spreading = only_spreading && senders_spreading;
  std::sort(known_claims_.begin(), known_claims_.end(),
            [](const SpreadClaim& a, const SpreadClaim& b) {
              return std::tie(a.round, a.from) < std::tie(b.round, b.from);
            });

  const Vec3 here_m = lattice.Position(vertex_);
  const uint64_t here = VertexKey(vertex_);
  const bool on_target = targets_.count(here) != 0;
  const double reach = context_.comm_range_m - params_.comm_margin_m;
  bool moved = false;

  // exclusive entry: a claim made two rounds ago is decided now. It enters when the vertex is
  // still vacant, every sender heard (and every sender they heard) is spreading, its ticket is
  // the lowest of that round's claims for the vertex (heard directly last round, or relayed this
  // round), and every vertex a rival could have claimed from is within R_c of this vehicle or of
  // a relay it heard this round, so no rival's claim can have gone unheard.
  if (params_.rule == SpreadRule::kExclusive && has_claim_ && claim_.round + 2 <= now) {
    bool enter = claim_.round + 2 == now && occupied.count(claim_.vertex) == 0 && only_spreading;
    for (const SpreadClaim& c : known_claims_) {
      if (!enter) break;
      if (c.vertex != claim_.vertex || c.round != claim_.round || c.from == claim_.from) continue;
      enter = std::tie(claim_.ticket, claim_.from) < std::tie(c.ticket, c.from);
    }
    const VertexIndex u = VertexFromKey(claim_.vertex);
    for (const VertexIndex& q : lattice.Neighbours(u, params_.neighbourhood)) {
      if (!enter) break;
      const Vec3 qm = lattice.Position(q);
      // the walls keep every vehicle in the region, and the vertex a vehicle holds is its
      // nearest, so no rival can sit on a vertex farther than R_s from the region
      const bool reachable = Distance(qm, context_.region.Clamp(qm)) <= context_.sensing_range_m;
      if (q == vertex_ || !reachable) continue;
      enter = Covered(qm, here_m);
    }
    has_claim_ = false;
    if (enter) {
      vertex_ = u;
      moved = true;
    }
  }

  // eq. "random coverage": S = own vertex and its unoccupied neighbours of the target set, each
  // picked with probability 1/|S|; a vehicle off the target set must leave its vertex
  if (!moved && !has_claim_) {
    std::vector<VertexIndex> choices;
    if (on_target) choices.push_back(vertex_);
    for (const VertexIndex& u : lattice.Neighbours(vertex_, params_.neighbourhood)) {
      const uint64_t key = VertexKey(u);
      if (targets_.count(key) == 0 || occupied.count(key) != 0) continue;
      if (params_.rule == SpreadRule::kExclusive) {
        // a vacancy must be near enough that its occupant would be heard, and not claimed by
        // an older claim still to be decided (one decided now shows as occupied when this one
        // is decided, so it does not block: a claimant that keeps losing cannot starve others)
        if (Distance(lattice.Position(u), here_m) > reach) continue;
        const bool pending =
            std::any_of(known_claims_.begin(), known_claims_.end(),
                        [&](const SpreadClaim& c) { return c.vertex == key && c.round + 2 > now; });
        if (pending) continue;
      }
      choices.push_back(u);
    }
    if (!choices.empty()) {
      const VertexIndex pick = choices[rng_.UniformInt(choices.size())];
      if (!(pick == vertex_)) {
        if (params_.rule == SpreadRule::kLiteral) {
          vertex_ = pick;
          moved = true;
        } else {
          has_claim_ = true;
          claim_ = SpreadClaim{context_.id.value, VertexKey(pick), now, rng_.Next()};
        }
      }
    } else if (!on_target) {
      // off the target set with no vacancy in reach: step to the neighbour off the set nearest
      // the region's centre (vertices off the set hold any number of vehicles)
      const Vec3 centre = context_.region.Center();
      double best = Distance(here_m, centre);
      for (const VertexIndex& u : lattice.Neighbours(vertex_, params_.neighbourhood)) {
        if (targets_.count(VertexKey(u)) != 0) continue;
        const double d = Distance(lattice.Position(u), centre);
        if (d < best) {
          best = d;
          vertex_ = u;
          moved = true;
        }
      }
    }
  }
  base_m_ = Reachable(lattice.Position(vertex_));

  DescribeSelf(o, out);
  out.has_claim = has_claim_ && claim_.round == now;
  out.claim = claim_;
  out.relayed = std::move(heard);
  out.heard_only_spreading = senders_spreading;
}

}  // namespace swarm3d::controllers
