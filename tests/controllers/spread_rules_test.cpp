// The spreading rules in the ideal round harness: one-round claims (one spreading round is one
// thesis step), the vacancy-gradient rule with as many vehicles as vertices, and message loss.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "controllers/coverage.h"
#include "tests/controllers/spread_harness.h"

namespace swarm3d::controllers {
namespace {

using testing_spread::Harness;
using testing_spread::kSpreadRegion;
using testing_spread::RegionTargets;
using testing_spread::Spread;
using testing_spread::SpreadOutcome;
using testing_spread::SpreadVertices;

/// The claim a harness agent broadcast in its last round, if any.
const SpreadMessage* LastMessage(const Harness& h, size_t i) {
  return dynamic_cast<const SpreadMessage*>(h.outbox[i].get());
}

TEST(SpreadRulesTest, AClaimWhoseRivalsAllHearItIsEnteredInTheNextRound) {
  // one vehicle alone: R_c = 40 m is over twice the 17.9 m neighbour distance plus the margin, so
  // every claim is direct and is flown in the round after it was made; the vehicle claims its
  // next vertex in that same round, so it moves in nearly every round
  SpreadParams params;
  Harness h(params, RegionTargets(VertexSet::kInside), 1, kSpreadRegion, 10.0, 40.0, 7);
  while (!h.AllSpreading()) h.Round();
  int claims = 0, moves = 0, claims_while_moving = 0;
  for (int r = 0; r < 40; ++r) {
    const SpreadMessage* before = LastMessage(h, 0);
    ASSERT_NE(before, nullptr);
    const bool claimed = before->has_claim;
    const uint64_t claimed_vertex = before->claim.vertex;
    if (claimed) {
      EXPECT_TRUE(before->claim.direct);
    }
    const bool moved = !h.Round().empty();
    if (claimed) {
      ++claims;
      EXPECT_TRUE(moved) << "round " << h.round;
      EXPECT_EQ(VertexKey(h.agents[0]->vertex()), claimed_vertex) << "round " << h.round;
    } else {
      EXPECT_FALSE(moved) << "round " << h.round;
    }
    moves += moved;
    claims_while_moving += moved && LastMessage(h, 0)->has_claim;
  }
  EXPECT_EQ(moves, claims);
  EXPECT_GE(moves, 30);  // it stays only when it draws its own vertex (1 in |S|)
  EXPECT_GE(claims_while_moving, 20);
}

TEST(SpreadRulesTest, ClaimsAreRelayedWhereARivalMayBeOutOfRange) {
  // R_c = 32 m: a rival two neighbour distances away may not be heard, so claims are relayed
  SpreadParams params;
  Harness h(params, RegionTargets(VertexSet::kInside), 2, kSpreadRegion, 10.0, 32.0, 7);
  int relayed = 0;
  for (int r = 0; r < 60; ++r) {
    h.Round();
    for (size_t i = 0; i < 2; ++i) {
      const SpreadMessage* m = LastMessage(h, i);
      if (m != nullptr && m->has_claim && !m->claim.direct) ++relayed;
    }
  }
  EXPECT_GT(relayed, 0);
}

struct RuleFigures {
  int full = 0;
  int trials = 0;
  int max_newcomers = 0;
  int conflicts = 0;
  bool occupancy_dropped = false;
  double mean_steps = 0.0;  ///< spreading rounds of the trials that filled
};

RuleFigures Trials(SpreadRule rule, int trials, int max_rounds, double loss = 0.0) {
  RuleFigures f;
  const uint32_t n = SpreadVertices();
  for (int t = 1; t <= trials; ++t) {
    const SpreadOutcome o = Spread(rule, n, static_cast<uint64_t>(t), max_rounds, 40.0, loss);
    ++f.trials;
    f.max_newcomers = std::max(f.max_newcomers, o.max_newcomers);
    f.conflicts += o.conflicts;
    f.occupancy_dropped = f.occupancy_dropped || o.occupancy_dropped;
    if (o.full) {
      ++f.full;
      f.mean_steps += static_cast<double>(o.rounds - o.consensus_rounds);
    }
  }
  if (f.full > 0) f.mean_steps /= f.full;
  std::printf("rule %d loss %.2f: %d of %d full, mean spreading steps %.1f, %d conflicts\n",
              static_cast<int>(rule), loss, f.full, f.trials, f.mean_steps, f.conflicts);
  return f;
}

TEST(SpreadRulesTest, SpreadingAgentsEndOnOneGridBitForBit) {
  // consensus ends within the agreement tolerance, not exactly; once spreading, the lowest id's
  // grid floods the network, so every agent's V̂ is the same set
  SpreadParams params;
  Harness h(params, RegionTargets(VertexSet::kInside), 60, kSpreadRegion, 10.0, 40.0, 7);
  double spread_at_start_m = -1.0;
  int after = 0;
  for (int r = 0; r < 200 && after < 20; ++r) {
    h.Round();
    const bool any = std::any_of(h.agents.begin(), h.agents.end(), [](const auto& a) {
      return a->stage() == SpreadStage::kSpread;
    });
    if (any && spread_at_start_m < 0.0) {
      spread_at_start_m = 0.0;
      for (const auto& a : h.agents) {
        spread_at_start_m =
            std::max(spread_at_start_m, Distance(a->seed_m(), h.agents[0]->seed_m()));
      }
    }
    if (h.AllSpreading()) ++after;
  }
  ASSERT_EQ(after, 20);
  EXPECT_GT(spread_at_start_m, 0.0);  // the consensus alone leaves them apart
  EXPECT_LE(spread_at_start_m, params.agreement_tolerance_m * 4.0);
  for (const auto& a : h.agents) {
    EXPECT_EQ(a->seed_m().x, h.agents[0]->seed_m().x);
    EXPECT_EQ(a->seed_m().y, h.agents[0]->seed_m().y);
    EXPECT_EQ(a->seed_m().z, h.agents[0]->seed_m().z);
  }
}

TEST(SpreadRulesTest, GradientRuleFillsWithAsManyVehiclesAsVertices) {
  // no spare vehicle: the vehicles consensus stacked on one vertex walk the hop counts to the
  // vacancies, while the random rule leaves the last vacancies to a random walk of holes
  const RuleFigures gradient = Trials(SpreadRule::kGradient, 50, 400);
  EXPECT_GE(gradient.full, 48);
  EXPECT_LE(gradient.max_newcomers, 1);
  EXPECT_FALSE(gradient.occupancy_dropped);
  const RuleFigures random = Trials(SpreadRule::kExclusive, 50, 400);
  EXPECT_LT(gradient.mean_steps, random.mean_steps);
}

TEST(SpreadRulesTest, UnderMessageLossNoVertexTakesTwoNewcomers) {
  // 30 % of messages lost: a claimant enters only when it heard again every sender that could
  // hold the vertex or claim it (remembered for a few rounds where it said it was), so a lost
  // claim cannot put a second newcomer there; the gradient rule's holders never claim, so few
  // senders must be heard and the grid fills
  // (claims are relayed under loss, and relays say whom they heard and where, so a sender whose
  // own message was lost is still known)
  const RuleFigures gradient = Trials(SpreadRule::kGradient, 50, 1500, 0.3);
  EXPECT_GE(gradient.full, 48);
  EXPECT_EQ(gradient.conflicts, 0);
  EXPECT_FALSE(gradient.occupancy_dropped);
  // under the random rule every neighbour may claim, so entries are rarer; still none collide
  const RuleFigures random = Trials(SpreadRule::kExclusive, 5, 400, 0.3);
  EXPECT_GE(random.full, 4);
  EXPECT_EQ(random.conflicts, 0);
  EXPECT_FALSE(random.occupancy_dropped);
}

}  // namespace
}  // namespace swarm3d::controllers
