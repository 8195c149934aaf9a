#include "controllers/rendezvous.h"

#include <algorithm>
#include <cstdio>

#include "controllers/consensus.h"

namespace swarm3d::controllers {

RendezvousAgent::RendezvousAgent(const RendezvousParams& params) : params_(params) {}

void RendezvousAgent::Reset(const AgentContext& context) {
  guidance_ = Guidance(context.profile, params_.guidance, context.avoidance, context.dt_s);
  context_ = context;
  estimate_m_ = goal_m_ = {};
  station_ = kNoStation;
  has_estimate_ = false;
}

Decision RendezvousAgent::Step(const Observation& observation) {
  Decision decision;
  // the estimate starts at the vehicle's own position
  if (!has_estimate_) {
    estimate_m_ = goal_m_ = observation.self.pose.position_m;
    has_estimate_ = true;
  }
  // eq. cons1: average own and neighbours' last-round estimates, then broadcast the result
  if (observation.round_start) {
    const std::vector<Vec3> neighbours = FromInbox<RendezvousMessage>(
        observation.inbox, [](const RendezvousMessage& m) { return m.estimate_m; });
    estimate_m_ = ConsensusAverage(estimate_m_, neighbours);
    // every vehicle meets at the same point: each holds its own station about it
    std::vector<StationClaim> others;
    for (const Message& m : observation.inbox) {
      if (const auto* p = dynamic_cast<const RendezvousMessage*>(m.payload.get())) {
        others.push_back({m.from.value, p->station});
      }
    }
    station_ = AssignStation(context_.id.value, station_, others);
    const double clearance_m = 2.0 * context_.profile.radius_m;
    const engine::Box allowed{context_.region.min + Vec3{1, 1, 1} * clearance_m,
                              context_.region.max - Vec3{1, 1, 1} * clearance_m};
    goal_m_ = StationPoint(allowed.Clamp(estimate_m_), station_, guidance_.StationSpacing(),
                           context_.profile.v_min_m_s <= 0.0, allowed);
    decision.broadcast = std::make_shared<const RendezvousMessage>(estimate_m_, station_);
  }
  // fly toward the station every tick
  bool arrived = false;
  decision.command = guidance_.Fly(observation, goal_m_, arrived);
  decision.at_goal = arrived;
  return decision;
}

RendezvousAlgorithm::RendezvousAlgorithm(const RendezvousParams& params) : params_(params) {}

RoundRule RendezvousAlgorithm::Rounds() const {
  RoundRule rule;
  rule.kind = RoundRule::Kind::kPeriodic;
  rule.period_s = params_.comm_period_s;
  return rule;
}

std::unique_ptr<Agent> RendezvousAlgorithm::MakeAgent(VehicleId) {
  return std::make_unique<RendezvousAgent>(params_);
}

std::vector<std::string> RendezvousAlgorithm::MetricColumns() const {
  return {"estimate_spread_m", "max_to_centroid_m", "links"};
}

RendezvousMeasures RendezvousAlgorithm::Measure(const engine::Snapshot& snapshot,
                                                std::span<Agent* const> agents) {
  RendezvousMeasures m;
  m.links = snapshot.links.size();
  // live vehicles that have an estimate, in id order
  std::vector<Vec3> positions;
  std::vector<Vec3> estimates;
  const size_t n = std::min(snapshot.vehicles.size(), agents.size());
  for (size_t i = 0; i < n; ++i) {
    if (!snapshot.vehicles[i].alive) continue;
    const auto* agent = dynamic_cast<const RendezvousAgent*>(agents[i]);
    if (agent == nullptr || !agent->has_estimate()) continue;
    positions.push_back(snapshot.vehicles[i].pose.position_m);
    estimates.push_back(agent->estimate_m());
  }
  m.live = static_cast<uint32_t>(positions.size());
  if (positions.empty()) return m;
  // spreads about the centroid of positions and the mean of estimates
  Vec3 centroid;
  Vec3 mean;
  for (size_t i = 0; i < positions.size(); ++i) {
    centroid += positions[i];
    mean += estimates[i];
  }
  centroid = centroid / static_cast<double>(positions.size());
  mean = mean / static_cast<double>(estimates.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    m.max_to_centroid_m = std::max(m.max_to_centroid_m, Distance(positions[i], centroid));
    m.estimate_spread_m = std::max(m.estimate_spread_m, Distance(estimates[i], mean));
  }
  return m;
}

void RendezvousAlgorithm::EndRound(const engine::Snapshot& snapshot,
                                   std::span<Agent* const> agents, std::vector<double>& row) {
  last_ = Measure(snapshot, agents);
  row.push_back(last_.estimate_spread_m);
  row.push_back(last_.max_to_centroid_m);
  row.push_back(static_cast<double>(last_.links));
  // keep the estimates for Draw, which sees only the snapshot
  estimates_m_.clear();
  const size_t n = std::min(snapshot.vehicles.size(), agents.size());
  for (size_t i = 0; i < n; ++i) {
    const auto* agent = dynamic_cast<const RendezvousAgent*>(agents[i]);
    if (snapshot.vehicles[i].alive && agent != nullptr && agent->has_estimate()) {
      estimates_m_.push_back(agent->estimate_m());
    }
  }
  // met: every live vehicle and every estimate within meet_radius of the centre
  if (!met_ && last_.live >= MinLiveVehicles() && last_.max_to_centroid_m <= params_.meet_radius_m &&
      last_.estimate_spread_m <= params_.meet_radius_m) {
    met_ = true;
    time_to_meet_s_ = snapshot.time_s;
  }
}

Summary RendezvousAlgorithm::Summarize() const {
  return {{"met", met_},
          {"final_spread_m", last_.estimate_spread_m},
          {"final_max_to_centroid_m", last_.max_to_centroid_m},
          {"time_to_meet_s", time_to_meet_s_}};
}

Overlay RendezvousAlgorithm::Draw(const engine::Snapshot&) const {
  Overlay overlay;
  for (const Vec3& e : estimates_m_) overlay.points.push_back({e, OverlayPoint::Style::kGoal});
  overlay.Label(OverlayPoint::Style::kGoal, "meeting-point estimate");
  char headline[64];
  std::snprintf(headline, sizeof headline, "spread %.1f m", last_.estimate_spread_m);
  overlay.headline = headline;
  return overlay;
}

namespace {

// a number parameter that must be > 0
ParamSpec PositiveNumber(const std::string& key, double default_value, const std::string& doc) {
  return NumberSpec(key, ParamKind::kNumber, default_value, doc, 0.0, true);
}

}  // namespace

AlgorithmInfo RendezvousAlgorithmInfo() {
  AlgorithmInfo info;
  info.name = "rendezvous";
  info.doc = "consensus on a meeting point (eq. cons1); every vehicle flies there";
  info.params = {
      PositiveNumber("comm_period_s", 0.5,
                     "seconds between rounds (consensus update and broadcast)"),
      PositiveNumber("arrival_tolerance_m", 0.5, "guidance arrival tolerance, m"),
      PositiveNumber("meet_radius_m", 5.0,
                     "met when every live vehicle and estimate is within this of the centre, m"),
  };
  info.make = [](const ParamSet& set, const RunContext& run) -> std::unique_ptr<Algorithm> {
    RendezvousParams params;
    params.comm_period_s = set.Number("comm_period_s");
    params.meet_radius_m = set.Number("meet_radius_m");
    params.guidance.arrival_tolerance_m = set.Number("arrival_tolerance_m");
    if (params.comm_period_s < run.world.dt_s) {
      throw ParamError("comm_period_s", "must be at least the time step dt");
    }
    // vehicles that cannot stop loiter about the meeting point: the radius must hold the orbit
    const Guidance guidance(run.world.profile, params.guidance);
    if (params.meet_radius_m <= guidance.ArrivalRadius()) {
      char message[128];
      std::snprintf(message, sizeof message,
                    "must exceed the %s's arrival radius about a goal (%.2f m)",
                    run.world.profile.name.c_str(), guidance.ArrivalRadius());
      throw ParamError("meet_radius_m", message);
    }
    return std::make_unique<RendezvousAlgorithm>(params);
  };
  info.remarks = [](const ParamSet& set, const RunContext& run) {
    // every vehicle starts within the placement box's diagonal of every point of it
    const double diagonal_m = engine::Norm(run.world.placement.box.Size());
    std::vector<ParamWarning> remarks;
    if (set.Number("meet_radius_m") >= diagonal_m) {
      char message[160];
      std::snprintf(message, sizeof message,
                    "%g m holds the whole placement box (diagonal %g m): the vehicles have met "
                    "before they move",
                    set.Number("meet_radius_m"), diagonal_m);
      remarks.push_back({"meet_radius_m", message});
    }
    return remarks;
  };
  return info;
}

}  // namespace swarm3d::controllers
