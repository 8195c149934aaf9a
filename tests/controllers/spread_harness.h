// The ideal round harness of the coverage tests: vehicles jump to their goals, messages reach
// everyone within R_c one round later (each lost with a set probability), and Spread() runs a
// spreading rule to full coverage while counting newcomers per vertex.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "controllers/coverage.h"
#include "engine/rng.h"

namespace swarm3d::controllers::testing_spread {

using engine::Box;
using engine::Vec3;

inline AgentContext Context(uint32_t id, uint32_t count, const Box& region, double rs, double rc,
                            uint64_t seed) {
  AgentContext c;
  c.id = VehicleId{id};
  c.vehicle_count = count;
  c.region = region;
  c.sensing_range_m = rs;
  c.comm_range_m = rc;
  c.seed = seed;
  return c;
}

inline TargetVertices RegionTargets(VertexSet set) {
  return
      [set](const Lattice& lattice, const Box& region) { return lattice.VerticesIn(region, set); };
}

/// Rounds of ideal motion: each agent is at its last goal when the next round starts.
struct Harness {
  /// Vehicles placed uniformly in the region, in pairs mirrored through its centre (and one on
  /// the centre when n is odd): the point symmetry makes the consensus end on the centre.
  Harness(const SpreadParams& params, TargetVertices targets, uint32_t n, const Box& region,
          double rs, double rc, uint64_t seed)
      : rc_m(rc), loss_rng(seed, 0, engine::StreamKind::kComms, 0) {
    engine::Rng rng(seed, 0, engine::StreamKind::kPlacement, 0);
    const Vec3 c = region.Center();
    for (uint32_t i = 0; i < n; ++i) {
      agents.push_back(std::make_unique<SpreadAgent>(params, targets));
      agents.back()->Reset(Context(i, n, region, rs, rc, seed));
      if (i % 2 == 1) {
        positions.push_back(c * 2.0 - positions.back());
      } else {
        positions.push_back(i + 1 == n ? c : rng.InBox(region));
      }
    }
    outbox.resize(n);
  }

  /// One round; returns the agents that moved to a new position.
  std::vector<uint32_t> Round() {
    const size_t n = agents.size();
    std::vector<std::shared_ptr<const MessagePayload>> sent(n);
    std::vector<uint32_t> moved;
    for (size_t i = 0; i < n; ++i) {
      std::vector<Message> inbox;
      for (size_t j = 0; j < n; ++j) {
        if (j == i || !outbox[j] || Distance(positions[i], positions[j]) > rc_m) continue;
        if (loss > 0.0 && loss_rng.Bernoulli(loss)) continue;
        inbox.push_back({VehicleId{static_cast<uint32_t>(j)}, outbox[j]});
      }
      Observation o;
      o.round = round;
      o.round_start = true;
      o.self.id = VehicleId{static_cast<uint32_t>(i)};
      o.self.pose.position_m = positions[i];
      o.inbox = inbox;
      sent[i] = agents[i]->Step(o).broadcast;
    }
    for (size_t i = 0; i < n; ++i) {
      const Vec3 goal = agents[i]->base_m();
      if (Distance(goal, positions[i]) > 1e-9) moved.push_back(static_cast<uint32_t>(i));
      positions[i] = goal;
    }
    outbox = std::move(sent);
    ++round;
    return moved;
  }

  bool AllSpreading() const {
    return std::all_of(agents.begin(), agents.end(),
                       [](const auto& a) { return a->stage() == SpreadStage::kSpread; });
  }

  double rc_m;
  double loss = 0.0;  ///< each message lost with this probability
  engine::Rng loss_rng;
  uint64_t round = 0;
  std::vector<std::unique_ptr<SpreadAgent>> agents;
  std::vector<Vec3> positions;
  std::vector<std::shared_ptr<const MessagePayload>> outbox;
};

struct SpreadOutcome {
  bool full = false;
  uint64_t rounds = 0;
  uint64_t consensus_rounds = 0;  ///< rounds until every agent was spreading
  int max_newcomers = 0;  ///< most vehicles entering one vacant vertex in one spreading round
  int conflicts = 0;      ///< (vertex, round) pairs where two or more entered a vacant vertex
  bool occupancy_dropped = false;
  size_t vertices = 0;
  size_t occupied = 0;
  size_t on_target = 0;
  size_t shared_vertices = 0;
};

inline const Box kSpreadRegion{{0, 0, 0}, {50, 50, 40}};

/// Vertices of the spreading region on the grid the symmetric consensus agrees on.
inline uint32_t SpreadVertices() {
  const Lattice lattice(GridKind::kTruncatedOctahedron, 10.0, GridFrame{kSpreadRegion.Center()});
  return static_cast<uint32_t>(lattice.VerticesIn(kSpreadRegion, VertexSet::kInside).size());
}

/// Spreading with `rule` in the ideal harness until every vertex is held or max_rounds pass.
inline SpreadOutcome Spread(SpreadRule rule, uint32_t n, uint64_t seed, int max_rounds,
                            double rc_m = 40.0, double loss = 0.0) {
  const Box region = kSpreadRegion;
  SpreadParams params;
  params.rule = rule;
  params.lossy_links = loss > 0.0;
  Harness h(params, RegionTargets(VertexSet::kInside), n, region, 10.0, rc_m, seed);
  h.loss = loss;
  SpreadOutcome out;
  size_t last_occupied = 0;
  bool spreading = false;  // every agent spread already at the start of this round
  for (int r = 0; r < max_rounds; ++r) {
    std::set<VertexIndex> held_before;
    if (spreading) {
      const Lattice before = h.agents[0]->CurrentLattice();
      for (const Vec3& p : h.positions) held_before.insert(before.Nearest(p));
    }
    const std::vector<uint32_t> moved = h.Round();
    if (!spreading) {
      spreading = h.AllSpreading();
      out.consensus_rounds = h.round;
      continue;
    }
    const Lattice lattice = h.agents[0]->CurrentLattice();
    const auto targets = lattice.VerticesIn(region, VertexSet::kInside);
    const std::set<VertexIndex> target_set(targets.begin(), targets.end());
    // newcomers: vehicles that entered a vertex nobody held at the round start
    std::map<VertexIndex, int> holders, newcomers;
    for (const Vec3& p : h.positions) ++holders[lattice.Nearest(p)];
    for (uint32_t i : moved) {
      const VertexIndex v = lattice.Nearest(h.positions[i]);
      if (held_before.count(v) == 0) {
        ++newcomers[v];
      }
    }
    for (const auto& [v, c] : newcomers) {
      if (target_set.count(v) == 0) continue;
      out.max_newcomers = std::max(out.max_newcomers, c);
      out.conflicts += c > 1;
    }
    out.vertices = targets.size();
    out.occupied = out.on_target = out.shared_vertices = 0;
    for (const auto& [v, c] : holders) {
      if (!target_set.count(v)) continue;
      ++out.occupied;
      out.on_target += static_cast<size_t>(c);
      out.shared_vertices += c > 1;
    }
    out.occupancy_dropped = out.occupancy_dropped || out.occupied < last_occupied;
    last_occupied = out.occupied;
    if (out.occupied == out.vertices) {
      out.full = true;
      out.rounds = h.round;
      break;
    }
  }
  return out;
}

}  // namespace swarm3d::controllers::testing_spread
