// Rendezvous, the consensus of thesis eq. cons1 on positions: each agent holds a meeting-point
// estimate (initially its own position), averages it each round with its neighbours' estimates
// and flies toward it with Guidance. With a connected graph all vehicles meet.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "controllers/agent.h"
#include "controllers/algorithm.h"
#include "controllers/guidance.h"
#include "controllers/registry.h"
#include "controllers/stations.h"

namespace swarm3d::controllers {

/// What a rendezvous agent broadcasts each round.
struct RendezvousMessage : MessagePayload {
  explicit RendezvousMessage(const Vec3& estimate, int32_t station_index = kNoStation)
      : estimate_m(estimate), station(station_index) {}
  Vec3 estimate_m;  ///< the sender's meeting-point estimate after its update this round
  int32_t station = kNoStation;  ///< the station it holds about the meeting point
};

struct RendezvousParams {
  double comm_period_s = 0.5;  ///< one round (consensus update and broadcast) every period
  double meet_radius_m = 5.0;  ///< met: every live vehicle and estimate within this of the centre
  GuidanceParams guidance;
};

/// One vehicle's rendezvous controller.
class RendezvousAgent : public Agent {
 public:
  explicit RendezvousAgent(const RendezvousParams& params);

  void Reset(const AgentContext& context) override;
  Decision Step(const Observation& observation) override;

  /// The current meeting-point estimate, world frame, m (valid once has_estimate()).
  const Vec3& estimate_m() const { return estimate_m_; }
  /// False until the first Step has seeded the estimate with the vehicle's own position.
  bool has_estimate() const { return has_estimate_; }

 private:
  RendezvousParams params_;
  Guidance guidance_;
  AgentContext context_;
  Vec3 estimate_m_;
  int32_t station_ = kNoStation;
  Vec3 goal_m_;  ///< its station about the estimate
  bool has_estimate_ = false;
};

/// Per-round measures of a rendezvous, computed from live vehicles only.
struct RendezvousMeasures {
  double estimate_spread_m = 0.0;  ///< max distance of a live agent's estimate to their mean
  double max_to_centroid_m = 0.0;  ///< max distance of a live vehicle to the live centroid
  uint64_t links = 0;              ///< communication links of the last round's graph
  uint32_t live = 0;               ///< live vehicles with an estimate
};

/// The run-level rendezvous: periodic rounds, meeting judged from the snapshot.
class RendezvousAlgorithm : public Algorithm {
 public:
  explicit RendezvousAlgorithm(const RendezvousParams& params);

  RoundRule Rounds() const override;
  std::unique_ptr<Agent> MakeAgent(VehicleId id) override;
  std::vector<std::string> MetricColumns() const override;
  void EndRound(const engine::Snapshot& snapshot, std::span<Agent* const> agents,
                std::vector<double>& row) override;
  bool Finished() const override { return met_; }
  bool Success() const override { return met_; }
  Summary Summarize() const override;
  /// The estimates drawing together.
  double Progress() const override { return -last_.estimate_spread_m; }
  /// A meeting needs two: with fewer live vehicles nothing can meet.
  uint32_t MinLiveVehicles() const override { return 2; }
  Headline HeadlineMetric() const override {
    return {.column = "max_to_centroid_m",
            .label = "largest distance to the centroid (m)",
            .over_time = true,
            .summary_key = "time_to_meet_s"};
  }
  Overlay Draw(const engine::Snapshot& snapshot) const override;

  /// The measures of one snapshot with its agents (agents[i] drives vehicle i).
  static RendezvousMeasures Measure(const engine::Snapshot& snapshot,
                                    std::span<Agent* const> agents);

 private:
  RendezvousParams params_;
  bool met_ = false;
  double time_to_meet_s_ = -1.0;
  RendezvousMeasures last_;
  std::vector<Vec3> estimates_m_;  ///< live agents' estimates at the last round end, for Draw
};

/// Name, parameter schema and factory of "rendezvous".
AlgorithmInfo RendezvousAlgorithmInfo();

}  // namespace swarm3d::controllers
