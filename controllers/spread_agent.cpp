// The onboard side of complete sensing coverage (thesis ch. 2): each SpreadAgent agrees on the
// common grid by consensus (eqs. cons1, cons2), then spreads into vacant neighbour vertices
// (eq. "random coverage", with the exclusive, gradient or literal rule). What it knows of its
// rivals for a vertex is in spread_rivals.cpp; CoverageAlgorithm (coverage.cpp) judges the run.
#include <algorithm>
#include <cmath>
#include <limits>

#include "controllers/consensus.h"
#include "controllers/coverage.h"

namespace swarm3d::controllers {
namespace {

// two vehicles whose vertex points are this close hold stations about one point, m
constexpr double kSamePoint_m = 0.5;
// while the grids still move, vertex points this share of the vertex spacing apart are one
// point: two vertices of one grid are a spacing apart, and two vehicles' estimates of one vertex
// differ by the disagreement of their grids, metres early in the consensus. With kSamePoint_m
// there, each of a dozen vehicles sent to one vertex heard no other about it and took station
// 0, and they pressed into one knot at the vertex (intruders, trial 2: one stood 25 s outside
// it, blocked, for a round that took 32 s)
constexpr double kShiftingSamePointShare = 0.25;
// how long a sender heard is remembered where it said it was (rivals a lost message may hide)
constexpr uint64_t kHeardRounds = 4;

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
  holder_ = false;
  demoted_rounds_ = 0;
  all_direct_ = false;
  anchor_ = kNoAnchor;
  heard_.clear();
  known_claims_.clear();
  told_by_relay_.clear();
  hearers_.clear();
}

void SpreadAgent::DescribeSelf(const Observation& o, SpreadMessage& out) const {
  out.stage = stage_;
  out.seed_m = seed_m_;
  out.yaw_rad = yaw_rad_;
  out.pitch_rad = pitch_rad_;
  out.vertex = VertexKey(vertex_);
  out.previous_m = o.self.pose.position_m;
  out.anchor = anchor_;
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
    std::erase_if(heard_, [&](const Heard& h) { return h.round + kHeardRounds < o.round; });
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
    Remember(m.from, *p, o.round);
    seeds.push_back(p->seed_m);
    yaws.push_back(p->yaw_rad);
    pitches.push_back(p->pitch_rad);
    if (p->has_claim) heard.push_back(p->claim);
  }
  // eq. cons1: the seed becomes the average of own and neighbours' seeds
  const Vec3 before = seed_m_;
  const GridFrame frame_before{before, yaw_rad_, pitch_rad_};  // q_i(K)'s grid, for eq. cons2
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
  const bool agreed =
      LocallyAgreed(before, seed_m_, seeds, tol) && turned_rad * context_.sensing_range_m <= tol;
  agreed_rounds_ = agreed ? agreed_rounds_ + 1 : 0;

  // eq. cons2: p_i(K+1) = C[q_i(K), R_s](p_i(K)), the vertex of V̂[q_i(K), R_s] nearest the
  // vehicle, on the grid of the seed this round started with. A shape's agents snap to the
  // whole grid: their V̂ is the shape, which stage St2 moves them into after the consensus.
  const Lattice lattice(params_.grid, context_.sensing_range_m, frame_before);
  vertex_ = params_.agree_orientation ? lattice.Nearest(o.self.pose.position_m)
                                      : NearestTarget(lattice, o.self.pose.position_m);
  base_m_ = Reachable(lattice.Position(vertex_));
  if (agreed_rounds_ >= params_.agreement_rounds) EnterSpreading(o);

  DescribeSelf(o, out);
  out.relayed = std::move(heard);
  out.heard_only_spreading = false;
}

void SpreadAgent::EnterSpreading(const Observation& o) {
  const Lattice lattice = CurrentLattice();
  // the grids are vertex-transitive: two neighbours of one vertex are at most this far apart
  const VertexIndex any = lattice.Nearest(o.self.pose.position_m);
  const std::vector<VertexIndex> around = lattice.Neighbours(any, params_.neighbourhood);
  double widest_m = 0.0;
  for (const VertexIndex& a : around) {
    for (const VertexIndex& b : around) {
      widest_m = std::max(widest_m, Distance(lattice.Position(a), lattice.Position(b)));
    }
  }
  all_direct_ =
      !params_.lossy_links && widest_m <= context_.comm_range_m - params_.comm_margin_m;
  anchor_ = context_.id.value;
  const std::vector<VertexIndex> targets = targets_fn_(lattice, context_.region);
  targets_.clear();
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

VertexIndex SpreadAgent::NearestTarget(const Lattice& lattice, const Vec3& p) const {
  VertexIndex best = lattice.Nearest(p);
  double best_m = std::numeric_limits<double>::infinity();
  for (const VertexIndex& v : targets_fn_(lattice, context_.region)) {
    const double d = Distance(lattice.Position(v), p);
    if (d < best_m) {
      best_m = d;
      best = v;
    }
  }
  return best;  // (no target vertex at all: the nearest of the grid)
}

void SpreadAgent::ComputeTargets() {
  targets_.clear();
  for (const VertexIndex& v : targets_fn_(CurrentLattice(), context_.region)) {
    targets_.insert(VertexKey(v));
  }
}

void SpreadAgent::FollowAnchor(const Observation& o) {
  // The averaging of eq. cons1 only converges: agents that passed the agreement test still hold
  // grids up to the tolerance apart, and a vertex that near a wall can be in one agent's V̂ and
  // not in its neighbour's, so their target sets could differ. A spreading agent therefore takes
  // the grid of the lowest id it hears of (min-id flooding): within the network's diameter in
  // rounds every agent holds one grid, bit for bit, and no vertex moves by more than the
  // agreement spread.
  const SpreadMessage* lowest = nullptr;
  for (const Message& m : o.inbox) {
    const auto* p = dynamic_cast<const SpreadMessage*>(m.payload.get());
    if (p == nullptr || p->stage == SpreadStage::kConsensus || p->anchor >= anchor_) continue;
    if (lowest == nullptr || p->anchor < lowest->anchor) lowest = p;
  }
  if (lowest == nullptr) return;
  const Vec3 at_m = CurrentLattice().Position(vertex_);
  anchor_ = lowest->anchor;
  seed_m_ = lowest->seed_m;
  yaw_rad_ = lowest->yaw_rad;
  pitch_rad_ = lowest->pitch_rad;
  const VertexIndex was = vertex_;
  vertex_ = CurrentLattice().Nearest(at_m);
  // (two groups that agreed apart and meet later: the claim named a vertex of the old grid)
  if (!(vertex_ == was)) has_claim_ = false;
  ComputeTargets();
}

Vec3 SpreadAgent::Reachable(const Vec3& p) const {
  // a vertex beyond a wall is flown to as near as the wall allows, so the vehicle arrives
  return context_.region.Clamp(p, context_.profile.radius_m + kCoverageWallClearance_m);
}

void SpreadAgent::TakeStation(const Observation& o, SpreadMessage& out) {
  // the senders about the same point say which stations are taken. A message names the point
  // its sender held last round. Once the grid is agreed, points stay put: a sender about this
  // round's point shares it, and a new point drops the old station. While the grids still move,
  // every point shifts with them (by metres a round early on), so the holders of a point are
  // the senders about the point this vehicle held last round, and the stations held there
  // carry over: judged on this round's point, two holders of one point each missed the other,
  // took the same station and stood side by side short of it for the round's timeout
  const bool shifting = stage_ == SpreadStage::kConsensus && station_ != kNoStation;
  const Vec3 shared_m = shifting ? station_base_m_ : base_m_;
  if (!shifting && Distance(base_m_, station_base_m_) > kSamePoint_m) station_ = kNoStation;
  const double same_m =
      shifting ? kShiftingSamePointShare * CurrentLattice().VertexSpacing() : kSamePoint_m;
  std::vector<StationClaim> others;
  for (const Message& m : o.inbox) {
    const auto* p = dynamic_cast<const SpreadMessage*>(m.payload.get());
    if (p != nullptr && Distance(p->base_m, shared_m) <= same_m) {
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
  } else if (station_ != 0) {
    // nobody said they hold this point (while the grids still move, nobody can; or the others
    // have left): the first station no vehicle the proximity sensor sees is on, so a vehicle
    // left alone moves in to the vertex itself (never out, so nothing passing makes it hop)
    const int32_t free = FreeStation(o, base_m_, spacing_m, can_hover, allowed,
                                     guidance_.avoidance().SafetyDistance());
    if (station_ == kNoStation || free < station_) station_ = free;
  }
  station_base_m_ = base_m_;
  goal_m_ = StationPoint(base_m_, station_, spacing_m, can_hover, allowed);
  out.base_m = base_m_;
  out.station = station_;
}

void SpreadAgent::UpdateHolding(const Observation& o, bool on_target) {
  if (!on_target) {
    holder_ = false;
    return;
  }
  // the holders and guests that said they are on this vertex
  const uint64_t here = VertexKey(vertex_);
  bool lower_holder = false, any_holder = false, lower_guest = false;
  for (const Message& m : o.inbox) {
    const auto* p = dynamic_cast<const SpreadMessage*>(m.payload.get());
    if (p == nullptr || p->vertex != here) continue;
    // one still agreeing on the grid will be a guest when it starts spreading
    const bool holds = p->stage == SpreadStage::kSpread && !p->guest;
    const bool lower = m.from.value < context_.id.value;
    any_holder = any_holder || holds;
    lower_holder = lower_holder || (holds && lower);
    lower_guest = lower_guest || (!holds && lower);
  }
  if (holder_) {
    // two holders of one vertex (a claim lost on the way): the higher id leaves as a guest,
    // claiming from the next round, when its neighbours know it may
    holder_ = !lower_holder;
    if (!holder_) demoted_rounds_ = kHeardRounds + 1;
  } else {
    // a vertex with guests only (its holder failed, or spreading has just begun): the lowest id
    holder_ = !any_holder && !lower_guest;
  }
}

bool SpreadAgent::FollowGradient(const Lattice& lattice,
                                 const std::map<uint64_t, uint16_t>& hops_at) {
  // the neighbour vertices with the fewest hops to a vacancy (all occupied: a guest may pass);
  // a guest that has heard of no vacancy stays (the counts reach it within a few rounds of one
  // opening, and a full grid keeps still)
  std::vector<VertexIndex> best;
  uint16_t fewest = kNoVacancy;
  for (const VertexIndex& u : lattice.Neighbours(vertex_, params_.neighbourhood)) {
    const auto it = hops_at.find(VertexKey(u));
    if (it == hops_at.end() || it->second == kNoVacancy) continue;
    if (it->second < fewest) {
      fewest = it->second;
      best.clear();
    }
    if (it->second == fewest) best.push_back(u);
  }
  if (best.empty()) return false;
  vertex_ = best[rng_.UniformInt(best.size())];
  return true;
}

uint16_t SpreadAgent::VacancyHops(const Lattice& lattice, const std::set<uint64_t>& occupied,
                                  const std::map<uint64_t, uint16_t>& hops_at) const {
  // one hop to a vacant target neighbour within R_c, else one more than a neighbour's count
  const Vec3 here_m = lattice.Position(vertex_);
  const double reach = context_.comm_range_m - params_.comm_margin_m;
  uint32_t hops = kNoVacancy;
  for (const VertexIndex& u : lattice.Neighbours(vertex_, params_.neighbourhood)) {
    const uint64_t key = VertexKey(u);
    if (targets_.count(key) != 0 && occupied.count(key) == 0 &&
        Distance(lattice.Position(u), here_m) <= reach) {
      return 1;
    }
    const auto it = hops_at.find(key);
    if (it != hops_at.end() && it->second != kNoVacancy)
      hops = std::min<uint32_t>(hops, it->second + 1u);
  }
  // a finite count stays below kNoVacancy; none known stays kNoVacancy
  return hops == kNoVacancy ? kNoVacancy
                            : static_cast<uint16_t>(std::min<uint32_t>(hops, kNoVacancy - 1u));
}

void SpreadAgent::SpreadRound(const Observation& o, SpreadMessage& out) {
  if (stage_ == SpreadStage::kRelocate) stage_ = SpreadStage::kSpread;
  FollowAnchor(o);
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
  // who was heard where in the last rounds, and the hop counts to a vacancy at each vertex
  std::map<uint64_t, uint16_t> hops_at;
  told_by_relay_.clear();
  for (const Message& m : o.inbox) {
    const auto* p = dynamic_cast<const SpreadMessage*>(m.payload.get());
    if (p == nullptr) continue;
    told_by_relay_.insert(told_by_relay_.end(), p->heard_at.begin(), p->heard_at.end());
    hearers_.push_back(p->previous_m);
    Remember(m.from, *p, now);
    if (p->stage == SpreadStage::kSpread) {
      occupied.insert(p->vertex);
      auto [at, added] = hops_at.emplace(p->vertex, p->vacancy_hops);
      if (!added) at->second = std::min(at->second, p->vacancy_hops);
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
  std::sort(told_by_relay_.begin(), told_by_relay_.end());
  told_by_relay_.erase(std::unique(told_by_relay_.begin(), told_by_relay_.end()),
                       told_by_relay_.end());
  // a relay's report is a hearing one round old: it keeps a sender whose own messages were lost
  // remembered where it was
  for (const auto& [id, vertex] : told_by_relay_) {
    if (id == context_.id.value || now == 0) continue;
    auto it = std::find_if(heard_.begin(), heard_.end(), [&](const Heard& h) { return h.id == id; });
    if (it == heard_.end()) it = heard_.insert(heard_.end(), Heard{id});
    if (it->rounds_heard != 0 && it->round >= now - 1) continue;
    const uint64_t since = now - 1 - it->round;
    it->rounds_heard = since >= 32 ? 0u : it->rounds_heard << since;
    it->round = now - 1;
    it->vertex = vertex;
  }
  only_spreading = only_spreading && senders_spreading;
  // a sender not heard this round (a lost message) still holds what it last said it held
  for (const Heard& h : heard_) {
    if (params_.lossy_links && h.round != now) occupied.insert(h.vertex);
  }
  std::sort(known_claims_.begin(), known_claims_.end(),
            [](const SpreadClaim& a, const SpreadClaim& b) {
              return std::tie(a.round, a.from) < std::tie(b.round, b.from);
            });

  const double reach = context_.comm_range_m - params_.comm_margin_m;
  bool moved = false;
  VertexIndex left;  // the vertex a claim won this round left (not claimed back at once)
  bool has_left = false;

  // exclusive entry: a claim is decided in the round it is due (the next one when every rival
  // is heard directly, else the one after). It enters when the vertex is still vacant, every
  // sender heard is spreading (for a relayed claim, every sender they heard too), its ticket is
  // the lowest of that round's claims for the vertex, and every vertex a rival could have
  // claimed from is within R_c of this vehicle (or, relayed, of a relay it heard this round),
  // so no rival's claim can have gone unheard.
  if (params_.rule != SpreadRule::kLiteral && has_claim_ && claim_.due() <= now) {
    bool enter = claim_.due() == now && occupied.count(claim_.vertex) == 0 &&
                 (claim_.direct ? senders_spreading : only_spreading);
    for (const SpreadClaim& c : known_claims_) {
      if (!enter) break;
      if (c.vertex != claim_.vertex || c.from == claim_.from) continue;
      // under loss, an earlier rival claim learnt of only now (its message lost, then relayed)
      // may have entered already
      if (params_.lossy_links && c.round < claim_.round) enter = false;
      if (c.round != claim_.round) continue;
      enter = std::tie(claim_.ticket, claim_.from) < std::tie(c.ticket, c.from);
    }
    const VertexIndex u = VertexFromKey(claim_.vertex);
    enter = enter && RivalsHeard(lattice, u, !claim_.direct) &&
            (!params_.lossy_links ||
             KnownRivalsHeard(lattice, u, now, claim_.direct ? now : claim_.round + 1));
    has_claim_ = false;
    if (enter) {
      left = vertex_;
      has_left = true;
      vertex_ = u;
      holder_ = true;
      moved = true;
    }
  }

  // eq. "random coverage": S = own vertex and its unoccupied neighbours of the target set, each
  // picked with probability 1/|S|; a vehicle off the target set must leave its vertex. A claim
  // won this round is flown now, and the next one is made from the vertex it flies to, so a
  // vehicle can move in every round.
  const Vec3 here_m = lattice.Position(vertex_);
  const bool on_target = targets_.count(VertexKey(vertex_)) != 0;
  const bool gradient = params_.rule == SpreadRule::kGradient;
  if (demoted_rounds_ > 0) --demoted_rounds_;
  if (gradient && !moved) UpdateHolding(o, on_target);
  // the gradient rule's holders stay: vacancies are filled by the guests
  const bool may_choose = params_.rule == SpreadRule::kLiteral
                              ? !moved
                              : !has_claim_ && !(gradient && (holder_ || demoted_rounds_ > 0)) &&
                                    !(moved && !all_direct_);
  if (may_choose) {
    std::vector<VertexIndex> choices;
    if (on_target && !gradient) choices.push_back(vertex_);
    for (const VertexIndex& u : lattice.Neighbours(vertex_, params_.neighbourhood)) {
      const uint64_t key = VertexKey(u);
      if (targets_.count(key) == 0 || occupied.count(key) != 0) continue;
      if (params_.rule != SpreadRule::kLiteral) {
        // a vacancy must be near enough that its occupant would be heard, not the one just
        // left, and not claimed by a claim still to be decided (one decided now shows as
        // occupied when this one is decided, so it does not block: a claimant that keeps
        // losing cannot starve others)
        if (Distance(lattice.Position(u), here_m) > reach || (has_left && u == left)) continue;
        const bool pending =
            std::any_of(known_claims_.begin(), known_claims_.end(),
                        [&](const SpreadClaim& c) { return c.vertex == key && c.due() > now; });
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
          // under loss every claim is relayed: decided a round later, when relays can tell
          // of rivals whose own messages were lost
          claim_ = SpreadClaim{context_.id.value, VertexKey(pick), now, rng_.Next(),
                               !params_.lossy_links && RivalsHeard(lattice, pick, false)};
        }
      }
    } else if (gradient && VacancyHops(lattice, occupied, hops_at) > 1 &&
               FollowGradient(lattice, hops_at)) {
      // no vacancy next to it (one it may not claim yet it waits by): a guest follows the hop
      // counts down toward the nearest one heard of
      moved = true;
    } else if (!on_target && !moved) {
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
  out.guest = gradient && !holder_;
  if (gradient) out.vacancy_hops = VacancyHops(lattice, occupied, hops_at);
  // (under loss a claim is said again until it is decided: a rival that lost the first message
  // learns of it, through relays too, before it decides its own)
  out.has_claim = has_claim_ && (claim_.round == now || params_.lossy_links);
  out.claim = claim_;
  // only claims decided with relays need relaying: a direct claim's rivals heard it themselves
  std::erase_if(heard, [](const SpreadClaim& c) { return c.direct; });
  out.relayed = std::move(heard);
  out.heard_only_spreading = senders_spreading;
  if (params_.lossy_links) {
    for (const Message& m : o.inbox) {
      if (const auto* p = dynamic_cast<const SpreadMessage*>(m.payload.get())) {
        out.heard_at.emplace_back(m.from.value, p->vertex);
      }
    }
    std::sort(out.heard_at.begin(), out.heard_at.end());
  }
}

}  // namespace swarm3d::controllers
