#include "controllers/formation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <string>
#include <utility>

namespace swarm3d::controllers {

using engine::Dot;
using engine::Norm;

namespace {

constexpr uint32_t kMaxPerVehicleColumns = 6;  // per-pair and per-vehicle columns up to this n

double AngleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(Norm(engine::Cross(a, b)), Dot(a, b));
}

/// Evaluator settings (omniscient judging only; never seen by agents).
struct EvalParams {
  double tolerance_m = 1.0;
  double heading_tolerance_rad = 0.1;
  double hold_s = 5.0;
  uint64_t metrics_every = 10;
};

class FormationAlgorithm : public Algorithm {
 public:
  FormationAlgorithm(std::shared_ptr<const FormationConfig> config, const FormationLawParams& law,
                     const EvalParams& eval, double comm_period_s)
      : config_(std::move(config)), law_(law), eval_(eval), comm_period_s_(comm_period_s) {}

  RoundRule Rounds() const override {
    RoundRule rule;
    rule.kind = RoundRule::Kind::kPeriodic;
    rule.period_s = comm_period_s_;
    return rule;
  }

  std::unique_ptr<Agent> MakeAgent(VehicleId) override {
    return std::make_unique<FormationAgent>(config_, law_);
  }

  std::vector<std::string> MetricColumns() const override {
    std::vector<std::string> cols = {"max_error_m",
                                     "max_abs_ex_m",
                                     "max_abs_ey_m",
                                     "max_abs_ez_m",
                                     "heading_spread_rad",
                                     "speed_spread_m_s",
                                     "consensus_yaw_spread_rad",
                                     "consensus_pitch_spread_rad",
                                     "consensus_speed_spread_m_s",
                                     "consensus_centre_spread_m",
                                     "valid_permutation"};
    const auto n = static_cast<uint32_t>(config_->slots_m.size());
    if (n <= kMaxPerVehicleColumns) {
      for (uint32_t i = 0; i < n; ++i) {
        for (uint32_t j = i + 1; j < n; ++j) {
          const std::string pair = std::to_string(i) + "_" + std::to_string(j);
          cols.push_back("ex_" + pair);
          cols.push_back("ey_" + pair);
          cols.push_back("ez_" + pair);
        }
      }
      for (uint32_t i = 0; i < n; ++i) cols.push_back("heading_" + std::to_string(i) + "_rad");
      for (uint32_t i = 0; i < n; ++i) cols.push_back("speed_" + std::to_string(i) + "_m_s");
    }
    return cols;
  }

  void EndRound(const engine::Snapshot& snapshot, std::span<Agent* const> agents,
                std::vector<double>& row) override {
    const auto n = static_cast<uint32_t>(config_->slots_m.size());
    std::vector<const FormationAgent*> live;
    std::vector<uint32_t> live_index;
    std::vector<uint32_t> slot_of(n, 0);
    for (uint32_t i = 0; i < agents.size() && i < n; ++i) {
      const auto* a = dynamic_cast<const FormationAgent*>(agents[i]);
      if (a == nullptr) continue;
      slot_of[i] = a->slot();
      if (i < snapshot.vehicles.size() && snapshot.vehicles[i].alive) {
        live.push_back(a);
        live_index.push_back(i);
      }
    }
    permutation_ = slot_of;
    valid_permutation_ = IsPermutation(slot_of, n);

    // the agreed frame and consensus spreads, from the agents' consensus states
    double yaw_sum = 0, pitch_sum = 0, speed_sum = 0;
    Vec3 centre_sum;
    double yaw_lo = 0, yaw_hi = 0, pitch_lo = 0, pitch_hi = 0, v_lo = 0, v_hi = 0;
    double centre_spread = 0;
    for (size_t k = 0; k < live.size(); ++k) {
      const FormationAgent& a = *live[k];
      yaw_sum += a.consensus_yaw_rad();
      pitch_sum += a.consensus_pitch_rad();
      speed_sum += a.consensus_speed_m_s();
      centre_sum += a.centre_m();
      if (k == 0) {
        yaw_lo = yaw_hi = a.consensus_yaw_rad();
        pitch_lo = pitch_hi = a.consensus_pitch_rad();
        v_lo = v_hi = a.consensus_speed_m_s();
      }
      yaw_lo = std::min(yaw_lo, a.consensus_yaw_rad());
      yaw_hi = std::max(yaw_hi, a.consensus_yaw_rad());
      pitch_lo = std::min(pitch_lo, a.consensus_pitch_rad());
      pitch_hi = std::max(pitch_hi, a.consensus_pitch_rad());
      v_lo = std::min(v_lo, a.consensus_speed_m_s());
      v_hi = std::max(v_hi, a.consensus_speed_m_s());
      for (size_t m = k + 1; m < live.size(); ++m) {
        centre_spread =
            std::max(centre_spread, engine::Distance(a.centre_m(), live[m]->centre_m()));
      }
    }
    const double count = live.empty() ? 1.0 : static_cast<double>(live.size());
    const FormationFrame frame = FormationFrame::FromHeading(yaw_sum / count, pitch_sum / count);
    const Vec3 centre = centre_sum / count;
    const double speed = speed_sum / count;

    // actual headings and speeds against the agreed heading
    double heading_spread = 0, speed_lo = 0, speed_hi = 0;
    std::vector<double> heading_of(n, 0.0), speed_of(n, 0.0);
    for (size_t k = 0; k < live_index.size(); ++k) {
      const engine::VehicleState& v = snapshot.vehicles[live_index[k]];
      heading_of[live_index[k]] = AngleBetween(engine::Centreline(v.pose), frame.x);
      speed_of[live_index[k]] = v.speed_m_s;
      heading_spread = std::max(heading_spread, heading_of[live_index[k]]);
      if (k == 0) speed_lo = speed_hi = v.speed_m_s;
      speed_lo = std::min(speed_lo, v.speed_m_s);
      speed_hi = std::max(speed_hi, v.speed_m_s);
    }

    // pair errors e_ij = (ξ_i − ξ_j) − (S_p(i) − S_p(j)) in the agreed frame (thesis Figs. y, z)
    std::vector<Vec3> pair_error;
    double max_error = 0, max_ex = 0, max_ey = 0, max_ez = 0;
    for (uint32_t i = 0; i < n; ++i) {
      for (uint32_t j = i + 1; j < n; ++j) {
        Vec3 e;
        const bool both_live = i < snapshot.vehicles.size() && j < snapshot.vehicles.size() &&
                               snapshot.vehicles[i].alive && snapshot.vehicles[j].alive;
        if (both_live) {
          const Vec3 rel = frame.ToLocal(snapshot.vehicles[i].pose.position_m -
                                         snapshot.vehicles[j].pose.position_m);
          e = rel - (config_->slots_m[slot_of[i]] - config_->slots_m[slot_of[j]]);
          max_error = std::max(max_error, Norm(e));
          max_ex = std::max(max_ex, std::abs(e.x));
          max_ey = std::max(max_ey, std::abs(e.y));
          max_ez = std::max(max_ez, std::abs(e.z));
        }
        pair_error.push_back(e);
      }
    }

    // convergence: the largest error and the heading spread stay within tolerance
    const bool within = max_error < eval_.tolerance_m &&
                        heading_spread < eval_.heading_tolerance_rad &&
                        (!law_.anonymous || valid_permutation_);
    if (!within) {
      within_since_s_ = -1.0;
    } else if (within_since_s_ < 0.0) {
      within_since_s_ = snapshot.time_s;
    }
    held_ = within_since_s_ >= 0.0 && snapshot.time_s - within_since_s_ >= eval_.hold_s;
    max_error_m_ = max_error;
    heading_spread_rad_ = heading_spread;
    speed_spread_m_s_ = speed_hi - speed_lo;
    sim_time_s_ = snapshot.time_s;
    speed_switches_ = turn_switches_ = slot_changes_ = 0;
    for (const FormationAgent* a : live) {
      speed_switches_ += a->speed_switches();
      turn_switches_ += a->turn_switches();
      slot_changes_ += a->slot_changes();
    }
    live_count_ = static_cast<uint32_t>(live.size());

    // slots to draw, where the agreed state puts them now, and each agent's own T_i
    targets_world_.clear();
    for (const FormationAgent* a : live) targets_world_.push_back(a->fictitious_target_m());
    slots_world_.clear();
    for (const Vec3& s : config_->slots_m) {
      slots_world_.push_back(centre + frame.ToWorld({s.x + snapshot.time_s * speed, s.y, s.z}));
    }

    row = {max_error,
           max_ex,
           max_ey,
           max_ez,
           heading_spread,
           speed_hi - speed_lo,
           yaw_hi - yaw_lo,
           pitch_hi - pitch_lo,
           v_hi - v_lo,
           centre_spread,
           valid_permutation_ ? 1.0 : 0.0};
    if (n <= kMaxPerVehicleColumns) {
      for (const Vec3& e : pair_error) {
        row.push_back(e.x);
        row.push_back(e.y);
        row.push_back(e.z);
      }
      row.insert(row.end(), heading_of.begin(), heading_of.end());
      row.insert(row.end(), speed_of.begin(), speed_of.end());
    }
    row_due_ = rounds_seen_ % eval_.metrics_every == 0;
    ++rounds_seen_;
  }

  bool RowDue() const override { return row_due_; }
  bool Finished() const override { return held_; }
  bool Success() const override { return held_; }

  /// The largest error shrinking.
  double Progress() const override { return -max_error_m_; }

  Headline HeadlineMetric() const override {
    return {.column = "max_error_m",
            .label = "largest formation error max |e_ij| (m)",
            .over_time = true,
            .log_scale = true,
            .summary_key = "time_to_converge_s"};
  }

  Summary Summarize() const override {
    const double vehicle_seconds = sim_time_s_ * std::max<uint32_t>(live_count_, 1);
    const auto per_s = [&](uint64_t count) {
      return vehicle_seconds > 0.0 ? static_cast<double>(count) / vehicle_seconds : 0.0;
    };
    Summary s = {
        {"converged", held_},
        {"max_error_m", max_error_m_},
        {"time_to_converge_s", held_ ? within_since_s_ : -1.0},
        {"final_heading_spread_rad", heading_spread_rad_},
        {"final_speed_spread_m_s", speed_spread_m_s_},
        {"chattering_per_s", per_s(speed_switches_ + turn_switches_)},
        {"turn_switches_per_s", per_s(turn_switches_)},
        {"speed_switches_per_s", per_s(speed_switches_)},
        {"boundary_layer_m", law_.boundary_layer_m},
        {"c0_m", law_.c0_m},
    };
    if (law_.anonymous) {
      s.emplace_back("permutation", std::vector<double>(permutation_.begin(), permutation_.end()));
      s.emplace_back("valid_permutation", valid_permutation_);
      s.emplace_back("slot_changes", static_cast<int64_t>(slot_changes_));
    }
    return s;
  }

  Overlay Draw(const engine::Snapshot&) const override {
    Overlay overlay;
    for (const Vec3& p : slots_world_) overlay.points.push_back({p, OverlayPoint::Style::kSlot});
    for (const Vec3& p : targets_world_) {
      overlay.points.push_back({p, OverlayPoint::Style::kFictitious});
    }
    overlay.Label(OverlayPoint::Style::kSlot, "formation slot");
    overlay.Label(OverlayPoint::Style::kFictitious, "fictitious target T_i (eq. 12)");
    char buf[64];
    std::snprintf(buf, sizeof buf, "error %.2f m", max_error_m_);
    overlay.headline = buf;
    return overlay;
  }

 private:
  std::shared_ptr<const FormationConfig> config_;
  FormationLawParams law_;
  EvalParams eval_;
  double comm_period_s_;
  std::vector<uint32_t> permutation_;
  bool valid_permutation_ = false;
  double within_since_s_ = -1.0;
  bool held_ = false;
  double max_error_m_ = 0.0;
  double heading_spread_rad_ = 0.0;
  double speed_spread_m_s_ = 0.0;
  double sim_time_s_ = 0.0;
  uint64_t speed_switches_ = 0, turn_switches_ = 0, slot_changes_ = 0;
  uint32_t live_count_ = 0;
  uint64_t rounds_seen_ = 0;
  bool row_due_ = true;
  std::vector<Vec3> slots_world_;
  std::vector<Vec3> targets_world_;  // each live agent's fictitious target T_i
};

}  // namespace

double SwitchedSpeed(double behind_m, double consensus_speed_m_s, double v_min_m_s,
                     double v_max_m_s, double boundary_layer_m) {
  // eq. 20: V_max while behind the moving slot (x ≤ h), V_min once ahead
  if (boundary_layer_m <= 0.0) return behind_m >= 0.0 ? v_max_m_s : v_min_m_s;
  // boundary layer: blend through the consensus speed, which holds the slot exactly
  const double s = std::clamp(behind_m / boundary_layer_m, -1.0, 1.0);
  return s >= 0.0 ? consensus_speed_m_s + s * (v_max_m_s - consensus_speed_m_s)
                  : consensus_speed_m_s + s * (consensus_speed_m_s - v_min_m_s);
}

Vec3 TurnVector(const Vec3& centreline, const Vec3& d_m, double u_max_rad_s, double layer_rad) {
  // eq. 19: the part of d orthogonal to V_i = v_i c_i, so ⟨u, c⟩ = 0 (eq. 3)
  const double along_m = Dot(d_m, centreline);
  const Vec3 du = d_m - centreline * along_m;
  const double lateral_m = Norm(du);
  if (lateral_m <= 1e-9 * std::max(1.0, Norm(d_m))) {
    // on the sliding surface (d ∥ c) no turn; with d straight behind any normal turns toward it
    if (along_m >= 0.0) return {};
    Vec3 normal = engine::Normalized(engine::Cross(centreline, {0.0, 0.0, 1.0}));
    if (Norm(normal) == 0.0) {
      normal = engine::Normalized(engine::Cross(centreline, {1.0, 0.0, 0.0}));
    }
    return normal * u_max_rad_s;
  }
  // eq. 21: u = u_max ũ; inside the boundary layer |u| falls with the angle λ between c and d
  double gain = 1.0;
  if (layer_rad > 0.0) gain = std::min(1.0, std::atan2(lateral_m, along_m) / layer_rad);
  return du * (u_max_rad_s * gain / lateral_m);
}

void RatesFromTurn(const Vec3& u, double yaw_rad, double pitch_rad, double& pitch_rate_rad_s,
                   double& yaw_rate_rad_s) {
  // eqs. 17–18: A = ∂c/∂θ (unit), B = ∂c/∂ψ (length cosθ); eq. 16: c' = θ'A + ψ'B
  const double st = std::sin(pitch_rad), ct = std::cos(pitch_rad);
  const double sp = std::sin(yaw_rad), cp = std::cos(yaw_rad);
  const Vec3 a{-st * cp, -st * sp, -ct};
  const Vec3 b{-ct * sp, ct * cp, 0.0};
  // eq. 22: q = ⟨u, A⟩. eq. 23 reads r = ⟨u, B⟩, which is ψ'·cos²θ; the engine integrates
  // ψ += r·dt, so r = ⟨u, B⟩/cos²θ. The two agree in level flight (θ = 0), where the formation
  // flies; with this r the engine's |u| = sqrt(q² + cos²θ r²) is the commanded |u| at any θ.
  const double cos2 = std::max(ct * ct, 1e-6);
  pitch_rate_rad_s = Dot(u, a);
  yaw_rate_rad_s = Dot(u, b) / cos2;
}

FormationAgent::FormationAgent(std::shared_ptr<const FormationConfig> config,
                               const FormationLawParams& law)
    : config_(std::move(config)), law_(law) {}

void FormationAgent::Reset(const AgentContext& context) {
  context_ = context;
  avoidance_ = Avoidance(context.profile, context.avoidance, context.dt_s);
  rng_ = context.Stream();
  const auto n = static_cast<uint32_t>(config_->slots_m.size());
  // ṽ_i(0): own draw strictly inside (V_min, V_max), so the agreed v_0 can be caught up with
  // (V_max) and fallen back from (V_min)
  const double v_lo = context.profile.v_min_m_s, v_hi = context.profile.v_max_m_s;
  speed_m_s_ = v_lo + (0.25 + 0.5 * rng_.Uniform()) * (v_hi - v_lo);
  if (!law_.anonymous) {
    slot_ = context.id.value % n;
  } else {
    slot_ = law_.same_initial_slot ? 0 : static_cast<uint32_t>(rng_.UniformInt(n));
  }
  centre_m_ = {};
  yaw_rad_ = pitch_rad_ = 0.0;
  started_ = false;
  last_speed_m_s_ = 0.0;
  last_turn_ = {};
  speed_switches_ = turn_switches_ = slot_changes_ = 0;
}

Vec3 FormationAgent::SlotPosition(uint32_t s, double time_s) const {
  // eqs. 13–14, 39: centre estimate + (X_s + t ṽ, Y_s, Z_s) in the agreed frame
  const FormationFrame frame = FormationFrame::FromHeading(yaw_rad_, pitch_rad_);
  const Vec3& slot = config_->slots_m[s];
  return centre_m_ + frame.ToWorld({slot.x + time_s * speed_m_s_, slot.y, slot.z});
}

void FormationAgent::UpdateConsensus(const Observation& observation) {
  // eq. 10: average own and neighbours' heading, speed and centre estimate ξ + x̃
  Vec3 centre_sum = centre_m_;
  double yaw_sum = yaw_rad_, pitch_sum = pitch_rad_, speed_sum = speed_m_s_;
  double count = 1.0;
  for (const Message& m : observation.inbox) {
    const auto* f = dynamic_cast<const FormationMessage*>(m.payload.get());
    if (f == nullptr) continue;
    centre_sum += f->centre_m;
    yaw_sum += f->yaw_rad;
    pitch_sum += f->pitch_rad;
    speed_sum += f->speed_m_s;
    count += 1.0;
  }
  centre_m_ = centre_sum / count;
  yaw_rad_ = yaw_sum / count;
  pitch_rad_ = pitch_sum / count;
  speed_m_s_ = speed_sum / count;
}

void FormationAgent::UpdatePermutation(const Observation& observation) {
  // eqs. 39–40: a slot is taken when another robot is within λ of where it is now
  const auto taken = [&](uint32_t s) {
    const Vec3 p = SlotPosition(s, observation.time_s);
    for (const Message& m : observation.inbox) {
      const auto* f = dynamic_cast<const FormationMessage*>(m.payload.get());
      if (f != nullptr && engine::Distance(f->position_m, p) <= law_.lambda_m) return true;
    }
    return false;
  };
  if (!taken(slot_)) return;  // b_i = 0: keep p(i)
  // eq. 41: uniform over S = {p(i)} ∪ vacant slots adjacent to p(i) in g
  std::vector<uint32_t> choices{slot_};
  for (uint32_t s : config_->adjacency[slot_]) {
    if (!taken(s)) choices.push_back(s);
  }
  if (choices.size() < 2) {
    // literal eq. 41 stays put, which deadlocks when a shared slot's neighbours are all taken;
    // the escape rule then moves to any adjacent slot, so the conflict walks on to a vacancy
    if (!law_.escape_when_blocked) return;
    choices.insert(choices.end(), config_->adjacency[slot_].begin(),
                   config_->adjacency[slot_].end());
    if (choices.size() < 2) return;
  }
  const uint32_t next = choices[rng_.UniformInt(choices.size())];
  if (next != slot_) {
    slot_ = next;
    ++slot_changes_;
  }
}

Decision FormationAgent::Step(const Observation& observation) {
  const engine::VehicleState& self = observation.self;
  if (!started_) {
    // consensus variables start from the robot's own heading and position (x̃_i(0) = 0)
    centre_m_ = self.pose.position_m;
    yaw_rad_ = self.pose.yaw_rad;
    pitch_rad_ = self.pose.pitch_rad;
  }

  Decision decision;
  if (observation.round_start) {
    UpdateConsensus(observation);
    if (law_.anonymous && observation.round > 0 &&
        observation.round % law_.permutation_every == 0) {
      UpdatePermutation(observation);
    }
    auto message = std::make_shared<FormationMessage>();
    message->position_m = self.pose.position_m;
    message->centre_m = centre_m_;
    message->yaw_rad = yaw_rad_;
    message->pitch_rad = pitch_rad_;
    message->speed_m_s = speed_m_s_;
    decision.broadcast = std::move(message);
  }

  // eqs. 12–15: the fictitious target T_i in the frame whose x axis is the agreed heading
  const FormationFrame frame = FormationFrame::FromHeading(yaw_rad_, pitch_rad_);
  const Vec3 local = frame.ToLocal(self.pose.position_m - centre_m_);
  const Vec3& slot = config_->slots_m[slot_];
  const double h = slot.x + observation.time_s * speed_m_s_;
  const double tx = (local.x <= h ? h : local.x) + law_.c0_m;
  const Vec3 d = frame.ToWorld({tx - local.x, slot.y - local.y, slot.z - local.z});
  fictitious_target_m_ = self.pose.position_m + d;

  // eq. 20 speed, eqs. 19 and 21 turn, eqs. 22–23 rates
  const double v = SwitchedSpeed(h - local.x, speed_m_s_, context_.profile.v_min_m_s,
                                 context_.profile.v_max_m_s, law_.boundary_layer_m);
  // the turn's layer is the angle whose lateral offset at the look-ahead c_0 is the layer width,
  // so the loop rate u_max·c_0/boundary_layer is the same however far the target is
  const Vec3 u = TurnVector(engine::Centreline(self.pose), d, law_.u_max_rad_s,
                            law_.boundary_layer_m / law_.c0_m);
  decision.command.speed_m_s = v;
  RatesFromTurn(u, self.pose.yaw_rad, self.pose.pitch_rad, decision.command.pitch_rate_rad_s,
                decision.command.yaw_rate_rad_s);
  // last, the vehicle's collision avoidance: the law's command unless another vehicle is in the way
  decision.command = avoidance_.Filter(observation, decision.command);

  // chattering: bang-bang jumps of the commanded speed and turn
  if (started_) {
    const double speed_range = context_.profile.v_max_m_s - context_.profile.v_min_m_s;
    if (std::abs(v - last_speed_m_s_) > 0.5 * speed_range) ++speed_switches_;
    if (Norm(u - last_turn_) > law_.u_max_rad_s) ++turn_switches_;
  }
  last_speed_m_s_ = v;
  last_turn_ = u;
  started_ = true;
  decision.at_goal = true;
  return decision;
}

AlgorithmInfo FormationAlgorithmInfo() {
  AlgorithmInfo info;
  info.name = "formation";
  info.doc =
      "3D formation building of nonholonomic vehicles by consensus (thesis ch. 6), "
      "named or anonymous";
  info.params = FormationConfigParams();
  std::vector<ParamSpec>& p = info.params;
  p.push_back(NumberSpec("c0", ParamKind::kNumber, 10.0,
                         "c_0 of eq. 12: look-ahead of the fictitious target (m), "
                         "> 2·V_max/u_max",
                         0.0, true));
  p.push_back(NumberSpec("boundary_layer", ParamKind::kNumber, 0.0,
                         "smoothing of the switches (0 = pure switching): the speed blends "
                         "over |h − x| < this (m), the turn over an angle this/c0 (rad)",
                         0.0));
  p.push_back(NumberSpec("u_max", ParamKind::kNumber, 0.0,
                         "bound on |u| the law commands, rad/s (0 = the profile's u_max)", 0.0));
  p.push_back(NumberSpec("comm_period", ParamKind::kNumber, 0.01,
                         "seconds between consensus rounds (T_s)", 0.0, true));
  p.push_back(NumberSpec("anonymous", ParamKind::kBool, false,
                         "robots pick their slots by eq. 41 (ch. 6.4)"));
  p.push_back(NumberSpec("lambda", ParamKind::kNumber, 20.0,
                         "vacancy radius λ of eqs. 39–40 (m), < R_c/2", 0.0, true));
  p.push_back(NumberSpec("permutation_every", ParamKind::kInt, int64_t{10},
                         "N: rounds between permutation updates (eq. 41)", 1.0));
  p.push_back(NumberSpec("permutation_rule", ParamKind::kChoice, std::string("escape"),
                         "eq. 41 literally (thesis: a shared slot with no vacant neighbour is "
                         "kept, which can deadlock) or escape (then move to any neighbour)"));
  p.back().choices = {"escape", "thesis"};
  p.push_back(NumberSpec("initial_slot", ParamKind::kChoice, std::string("random"),
                         "anonymous: each robot's first slot is random (own stream) or the "
                         "same for all"));
  p.back().choices = {"random", "same"};
  p.push_back(NumberSpec("tolerance_m", ParamKind::kNumber, 1.0,
                         "converged while every pair error |e_ij| is below this (m)", 0.0, true));
  p.push_back(NumberSpec("heading_tolerance_rad", ParamKind::kNumber, 0.1,
                         "converged while every heading is within this of the agreed one (rad)",
                         0.0, true));
  p.push_back(NumberSpec("hold_s", ParamKind::kNumber, 5.0,
                         "the run ends once converged for this long (simulated s)", 0.0));
  p.push_back(NumberSpec("metrics_every", ParamKind::kInt, int64_t{10},
                         "write a metrics.csv row every N rounds", 1.0));

  info.make = [](const ParamSet& params, const RunContext& run) -> std::unique_ptr<Algorithm> {
    const engine::VehicleProfile& profile = run.world.profile;
    const uint32_t n = run.world.vehicle_count;
    if (n == 0) throw ParamError("configuration", "needs at least one vehicle");
    FormationLawParams law;
    law.c0_m = params.Number("c0");
    law.boundary_layer_m = params.Number("boundary_layer");
    const double u_param = params.Number("u_max");
    double u_max = u_param > 0.0 ? u_param : profile.u_max_rad_s;
    if (!std::isfinite(u_max)) u_max = std::min(profile.q_max_rad_s, profile.r_max_rad_s);
    law.u_max_rad_s = u_max;
    // eq. 12: the target stays beyond the turning diameter, so the turn law can always point at it
    const double c0_min = 2.0 * profile.v_max_m_s / u_max;
    if (!(law.c0_m > c0_min)) {
      throw ParamError("c0", FormatNumbers("must be > 2·V_max/u_max = %g (got %g)", c0_min, law.c0_m));
    }
    if (params.Number("comm_period") < run.world.dt_s) {
      throw ParamError("comm_period", FormatNumbers("must be at least the time step dt = %g s (got %g)",
                                             run.world.dt_s, params.Number("comm_period")));
    }
    law.anonymous = params.Bool("anonymous");
    law.lambda_m = params.Number("lambda");
    if (law.anonymous && !(law.lambda_m < 0.5 * run.world.comms.range_m)) {
      throw ParamError("lambda", FormatNumbers("must be < R_c/2 = %g (got %g)",
                                        0.5 * run.world.comms.range_m, law.lambda_m));
    }
    law.permutation_every = static_cast<uint32_t>(params.Int("permutation_every"));
    law.same_initial_slot = params.Choice("initial_slot") == "same";
    law.escape_when_blocked = params.Choice("permutation_rule") == "escape";
    EvalParams eval;
    eval.tolerance_m = params.Number("tolerance_m");
    eval.heading_tolerance_rad = params.Number("heading_tolerance_rad");
    eval.hold_s = params.Number("hold_s");
    eval.metrics_every = static_cast<uint64_t>(params.Int("metrics_every"));
    auto config = std::make_shared<const FormationConfig>(
        BuildFormationConfig(params, n, run.world.seed, run.world.trial));
    // slots closer than two vehicles may come are a formation no vehicle can fly
    double closest_m = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < config->slots_m.size(); ++i) {
      for (size_t j = i + 1; j < config->slots_m.size(); ++j) {
        closest_m = std::min(closest_m, engine::Distance(config->slots_m[i], config->slots_m[j]));
      }
    }
    RequireSafeSpacing(params.Choice("configuration") == "list" ? "slots" : "spacing_m",
                       "the formation's closest slots", closest_m, run.world);
    return std::make_unique<FormationAlgorithm>(std::move(config), law, eval,
                                                params.Number("comm_period"));
  };
  // remarks: keys the chosen configuration ignores, and tolerances met before anything moves
  info.remarks = [](const ParamSet& params, const RunContext& run) {
    std::vector<ParamWarning> remarks;
    const std::string& configuration = params.Choice("configuration");
    if (configuration != "list" && !params.List("slots").empty()) {
      remarks.push_back({"slots", "only used with configuration: list (it is " + configuration + ")"});
    }
    if (configuration != "random" && params.Number("random_extent_m") > 0.0) {
      remarks.push_back({"random_extent_m", "only used with configuration: random"});
    }
    const FormationConfig config =
        BuildFormationConfig(params, run.world.vehicle_count, run.world.seed, run.world.trial);
    double widest_m = 0.0;
    for (const Vec3& a : config.slots_m) {
      for (const Vec3& b : config.slots_m) widest_m = std::max(widest_m, engine::Distance(a, b));
    }
    // |e_ij| = |(x_i − x_j) − (c_i − c_j)| is at most the placement's diagonal plus the widest slots
    const double start_bound_m = engine::Norm(run.world.placement.box.Size()) + widest_m;
    if (params.Number("tolerance_m") >= start_bound_m) {
      remarks.push_back({"tolerance_m", FormatNumbers("%g m is more than any pair error can be at the "
                                               "start (%g m): converged before anything moves",
                                               params.Number("tolerance_m"), start_bound_m)});
    }
    return remarks;
  };
  return info;
}

}  // namespace swarm3d::controllers
