// Consensus of thesis eq. cons1: each agent replaces its value by the average of its own and its
// neighbours' values; angles (eq. "common", ch. 2.4) by a circular mean so ±π wrap is harmless.
// Small free functions that rendezvous, coverage, search and formation reuse.
#pragma once

#include <span>
#include <type_traits>
#include <vector>

#include "controllers/agent.h"
#include "engine/types.h"

namespace swarm3d::controllers {

/// eq. cons1: (own + Σ neighbours) / (1 + |N|).
double ConsensusAverage(double own, std::span<const double> neighbours);
/// eq. cons1 on each coordinate of a point or vector.
engine::Vec3 ConsensusAverage(const engine::Vec3& own, std::span<const engine::Vec3> neighbours);
/// The local agreement test that ends a consensus phase (the thesis leaves it open; DESIGN.md):
/// this round the agent's own value moved by at most tolerance_m, and every neighbour's value is
/// within tolerance_m of its new one. Agents that pass it for several rounds in a row stop. An
/// agent that hears nobody agrees with itself: a network that is not connected agrees in parts
/// (the thesis assumes it connected); grid search reconciles the parts when they meet.
bool LocallyAgreed(const engine::Vec3& before, const engine::Vec3& after,
                   std::span<const engine::Vec3> neighbours, double tolerance_m);

/// eq. "common" as a circular mean atan2(Σ sin, Σ cos) of own and neighbours' angles, in
/// (−π, π]; own when the unit vectors cancel (no mean direction exists).
double CircularMean(double own_rad, std::span<const double> neighbours_rad);

/// field(payload) of every inbox message whose payload is a P, in inbox order; others skipped.
template <typename P, typename F>
auto FromInbox(std::span<const Message> inbox, F field) {
  using T = std::decay_t<std::invoke_result_t<F, const P&>>;
  std::vector<T> values;
  values.reserve(inbox.size());
  for (const Message& m : inbox) {
    if (const auto* p = dynamic_cast<const P*>(m.payload.get())) values.push_back(field(*p));
  }
  return values;
}

}  // namespace swarm3d::controllers
