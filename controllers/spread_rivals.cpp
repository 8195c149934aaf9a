// What a SpreadAgent knows of its rivals for a vertex (thesis ch. 2, the exclusive rule): the
// senders it has heard, where they said they were and what they claimed, and whether every
// vehicle that could claim a vertex would have been heard (directly, or through a relay). The
// rest of the agent is in spread_agent.cpp.
#include <algorithm>

#include "controllers/coverage.h"

namespace swarm3d::controllers {

bool SpreadAgent::RivalsHeard(const Lattice& lattice, const VertexIndex& u, bool relays) const {
  const Vec3 here_m = lattice.Position(vertex_);
  for (const VertexIndex& q : lattice.Neighbours(u, params_.neighbourhood)) {
    const Vec3 qm = lattice.Position(q);
    // the walls keep every vehicle in the region, and the vertex a vehicle holds is its
    // nearest, so no rival can sit on a vertex farther than R_s from the region
    const bool reachable = Distance(qm, context_.region.Clamp(qm)) <= context_.sensing_range_m;
    if (q == vertex_ || !reachable) continue;
    const bool heard = relays
                           ? Covered(qm, here_m)
                           : Distance(qm, here_m) <= context_.comm_range_m - params_.comm_margin_m;
    if (!heard) return false;
  }
  return true;
}

bool SpreadAgent::Covered(const Vec3& q, const Vec3& self_m) const {
  const double reach = context_.comm_range_m - params_.comm_margin_m;
  if (Distance(self_m, q) <= reach) return true;
  for (const Vec3& h : hearers_) {
    if (Distance(h, q) <= reach) return true;
  }
  return false;
}

void SpreadAgent::Remember(VehicleId from, const SpreadMessage& p, uint64_t now) {
  // (a sender still agreeing on the grid names its vertex on a grid nearly agreed)
  auto it = std::find_if(heard_.begin(), heard_.end(),
                         [&](const Heard& h) { return h.id == from.value; });
  if (it == heard_.end()) it = heard_.insert(heard_.end(), Heard{from.value});
  it->vertex = p.vertex;
  it->has_claim = p.has_claim;
  it->claimed = p.claim.vertex;
  it->may_claim =
      params_.rule != SpreadRule::kGradient || p.guest || p.stage != SpreadStage::kSpread;
  const uint64_t since = now - it->round;
  it->rounds_heard = it->rounds_heard == 0 || since >= 32 ? 1u : (it->rounds_heard << since) | 1u;
  it->round = now;
}

bool SpreadAgent::KnownRivalsHeard(const Lattice& lattice, const VertexIndex& u, uint64_t now,
                                   uint64_t told) const {
  // a sender not heard this round may have moved a neighbour step in every round since: it may
  // now hold u, or claim u from next to it, if it was that near when last heard
  const Vec3 u_m = lattice.Position(u);
  double step_m = 0.0;
  for (const VertexIndex& q : lattice.Neighbours(u, params_.neighbourhood)) {
    step_m = std::max(step_m, Distance(lattice.Position(q), u_m));
  }
  // (a relayed claim is decided a round after `told`: a sender lost then may have been heard by
  // a relay, whose message of this round lists it and relays any claim it made)
  const bool relays_tell = told + 1 == now;
  for (const Heard& h : heard_) {
    // heard in the round that carries its claim, if it made one: that claim is known
    if (h.round >= told && h.round - told < 32 && ((h.rounds_heard >> (h.round - told)) & 1u)) {
      continue;
    }
    if (relays_tell) {
      const auto told_at = std::lower_bound(told_by_relay_.begin(), told_by_relay_.end(),
                                            std::pair<uint32_t, uint64_t>{h.id, 0});
      if (told_at != told_by_relay_.end() && told_at->first == h.id) {
        if (told_at->second == VertexKey(u)) return false;  // it holds u
        continue;  // elsewhere, and any claim it made is relayed
      }
    }
    if (h.vertex == VertexKey(u)) return false;  // it may hold u still
    if (!h.may_claim) continue;
    const double moves = static_cast<double>(now - h.round) + 1.0;
    const double said_m = Distance(lattice.Position(VertexFromKey(h.vertex)), u_m);
    const double claimed_m =
        h.has_claim ? Distance(lattice.Position(VertexFromKey(h.claimed)), u_m) : said_m;
    if (std::min(said_m, claimed_m) <= moves * step_m + 1e-6) return false;
  }
  return true;
}

}  // namespace swarm3d::controllers
