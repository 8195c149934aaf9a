#include "controllers/formation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace swarm3d::controllers {
namespace {

using engine::Centreline;
using engine::Dot;
using engine::Norm;
using engine::Vec3;

engine::VehicleProfile FixedWing() {
  // the engine's fixed_wing profile: the thesis's V_min 2, V_max 8, U_max 2
  engine::VehicleProfile p;
  p.name = "fixed_wing";
  p.v_min_m_s = 2.0;
  p.v_max_m_s = 8.0;
  p.q_max_rad_s = 2.0;
  p.r_max_rad_s = 2.0;
  p.u_max_rad_s = 2.0;
  p.a_max_m_s2 = 3.0;
  p.pitch_limit_rad = 1.0472;
  return p;
}

RunContext MakeRun(uint32_t n, uint64_t seed = 1, uint64_t trial = 0) {
  RunContext run;
  run.world.seed = seed;
  run.world.trial = trial;
  run.world.vehicle_count = n;
  run.world.profile = FixedWing();
  run.world.comms.range_m = 100.0;
  return run;
}

ParamSet Params() { return DefaultParams(FormationAlgorithmInfo().params); }

Vec3 RandomUnit(engine::Rng& rng) { return rng.UnitSphere(); }

TEST(FormationLaw, TurnVectorIsOrthogonalAndBounded) {
  engine::Rng rng(11);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 c = RandomUnit(rng);
    const Vec3 d = RandomUnit(rng) * rng.Uniform(0.1, 200.0);
    const double layer = (k % 2 == 0) ? 0.0 : rng.Uniform(0.01, 0.5);
    const Vec3 u = TurnVector(c, d, 2.0, layer);
    EXPECT_NEAR(Dot(u, c), 0.0, 1e-9);
    EXPECT_LE(Norm(u), 2.0 + 1e-12);
    if (layer == 0.0) {
      EXPECT_NEAR(Norm(u), 2.0, 1e-9);  // pure switching turns at u_max
    }
    // u turns c toward d: the angle to d shrinks
    EXPECT_GE(Dot(u, d), -1e-9);
  }
}

TEST(FormationLaw, TurnVectorOnAndOffTheSlidingSurface) {
  const Vec3 c{1, 0, 0};
  EXPECT_EQ(Norm(TurnVector(c, {10, 0, 0}, 2.0, 0.0)), 0.0);
  const Vec3 behind = TurnVector(c, {-10, 0, 0}, 2.0, 0.0);
  EXPECT_NEAR(Norm(behind), 2.0, 1e-12);
  EXPECT_NEAR(Dot(behind, c), 0.0, 1e-12);
  // inside the boundary layer the turn shrinks with the angle to d
  const Vec3 small = TurnVector(c, {10, 0.5, 0}, 2.0, 0.1);
  EXPECT_NEAR(Norm(small), 2.0 * std::atan2(0.5, 10.0) / 0.1, 1e-9);
  EXPECT_GT(small.y, 0.0);
  EXPECT_NEAR(Norm(TurnVector(c, {10, 3.0, 0}, 2.0, 0.1)), 2.0, 1e-9);
  EXPECT_NEAR(Norm(TurnVector(c, {-10, 0.5, 0}, 2.0, 0.1)), 2.0, 1e-9);  // behind: full turn
}

TEST(FormationLaw, RatesReproduceTheTurnVectorInTheEngineModel) {
  engine::Rng rng(5);
  for (int k = 0; k < 500; ++k) {
    const double yaw = rng.Uniform(-3.1, 3.1), pitch = rng.Uniform(-1.0, 1.0);
    const Vec3 c = Centreline(yaw, pitch);
    const Vec3 u = TurnVector(c, RandomUnit(rng) * 20.0, 2.0, 0.0);
    double q = 0, r = 0;
    RatesFromTurn(u, yaw, pitch, q, r);
    // the engine integrates θ += q dt, ψ += r dt: dc/dt by a central difference must equal u
    const double h = 1e-6;
    const Vec3 dc =
        (Centreline(yaw + r * h, pitch + q * h) - Centreline(yaw - r * h, pitch - q * h)) /
        (2.0 * h);
    EXPECT_NEAR(Norm(dc - u), 0.0, 1e-6);
    // and the engine's |u| = sqrt(q² + cos²θ r²) is the commanded one
    const double ct = std::cos(pitch);
    EXPECT_NEAR(std::sqrt(q * q + ct * ct * r * r), Norm(u), 1e-9);
    // eq. 22 exactly; eq. 23 exactly in level flight
    const Vec3 a{-std::sin(pitch) * std::cos(yaw), -std::sin(pitch) * std::sin(yaw), -ct};
    EXPECT_NEAR(q, Dot(u, a), 1e-12);
  }
  double q = 0, r = 0;
  const Vec3 u{0, 2, 0};
  RatesFromTurn(u, 0.0, 0.0, q, r);
  EXPECT_NEAR(q, 0.0, 1e-12);
  EXPECT_NEAR(r, 2.0, 1e-12);  // eq. 23: r = ⟨u, B⟩ with B = (0, 1, 0)
}

TEST(FormationLaw, SpeedSwitchesAndBlends) {
  EXPECT_EQ(SwitchedSpeed(0.3, 5.0, 2.0, 8.0, 0.0), 8.0);   // eq. 20: behind → V_max
  EXPECT_EQ(SwitchedSpeed(0.0, 5.0, 2.0, 8.0, 0.0), 8.0);   // x = h → V_max
  EXPECT_EQ(SwitchedSpeed(-0.3, 5.0, 2.0, 8.0, 0.0), 2.0);  // ahead → V_min
  EXPECT_EQ(SwitchedSpeed(0.0, 5.0, 2.0, 8.0, 1.0), 5.0);   // on the surface: the slot's speed
  EXPECT_NEAR(SwitchedSpeed(0.5, 5.0, 2.0, 8.0, 1.0), 6.5, 1e-12);
  EXPECT_NEAR(SwitchedSpeed(-0.5, 5.0, 2.0, 8.0, 1.0), 3.5, 1e-12);
  EXPECT_EQ(SwitchedSpeed(4.0, 5.0, 2.0, 8.0, 1.0), 8.0);
  EXPECT_EQ(SwitchedSpeed(-4.0, 5.0, 2.0, 8.0, 1.0), 2.0);
}

TEST(FormationFactory, RejectsABadC0WithTheKeyNamed) {
  ParamSet p = Params();
  p.Set("c0", 5.0);
  try {
    FormationAlgorithmInfo().make(p, MakeRun(6));
    FAIL() << "c0 = 5 accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key, "c0");
    EXPECT_EQ(std::string(e.what()), "must be > 2·V_max/u_max = 8 (got 5)");
  }
  p.Set("c0", 8.5);
  EXPECT_NE(FormationAlgorithmInfo().make(p, MakeRun(6)), nullptr);
  ParamSet a = Params();
  a.Set("anonymous", true);
  a.Set("lambda", 60.0);
  try {
    FormationAlgorithmInfo().make(a, MakeRun(6));
    FAIL() << "lambda = 60 accepted with R_c = 100";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key, "lambda");
  }
}

/// A hand-built observation of a vehicle at a pose, on a round start with the given inbox.
Observation Observe(const engine::VehicleState& self, double time_s, uint64_t round,
                    std::span<const Message> inbox) {
  Observation o;
  o.time_s = time_s;
  o.tick = round;
  o.round = round;
  o.round_start = true;
  o.self = self;
  o.inbox = inbox;
  return o;
}

AgentContext Context(uint32_t id, uint32_t n) {
  AgentContext ctx;
  ctx.id = VehicleId{id};
  ctx.vehicle_count = n;
  ctx.profile = FixedWing();
  ctx.comm_range_m = 100.0;
  ctx.seed = 3;
  return ctx;
}

TEST(FormationAgent, FlyingOnItsSlotNeedsNoTurn) {
  ParamSet p = Params();
  p.Set("boundary_layer", 1.0);
  auto alg = FormationAlgorithmInfo().make(p, MakeRun(3));
  auto agent = alg->MakeAgent(VehicleId{1});
  agent->Reset(Context(1, 3));
  engine::VehicleState self;
  self.id = VehicleId{1};
  self.pose.position_m = {10, 20, 30};  // the middle slot of the line sits at the centre
  self.speed_m_s = 5.0;
  const Decision d = agent->Step(Observe(self, 0.0, 0, {}));
  const auto& f = dynamic_cast<const FormationAgent&>(*agent);
  EXPECT_NEAR(d.command.pitch_rate_rad_s, 0.0, 1e-12);
  EXPECT_NEAR(d.command.yaw_rate_rad_s, 0.0, 1e-12);
  EXPECT_NEAR(d.command.speed_m_s, f.consensus_speed_m_s(), 1e-12);
  EXPECT_GT(f.consensus_speed_m_s(), 2.0);
  EXPECT_LT(f.consensus_speed_m_s(), 8.0);
  ASSERT_NE(d.broadcast, nullptr);
  const auto* m = dynamic_cast<const FormationMessage*>(d.broadcast.get());
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->position_m, self.pose.position_m);
  EXPECT_EQ(m->centre_m, self.pose.position_m);
}

TEST(FormationAgent, TurnsTowardItsSlotAndSpeedsUpWhenBehind) {
  // the neighbour's message puts the agreed centre 40 m to the agent's left (+y) and ahead
  auto alg = FormationAlgorithmInfo().make(Params(), MakeRun(3));
  auto agent = alg->MakeAgent(VehicleId{1});
  agent->Reset(Context(1, 3));
  engine::VehicleState self;
  self.id = VehicleId{1};
  auto msg = std::make_shared<FormationMessage>();
  msg->centre_m = {160, 80, 0};
  msg->speed_m_s = 5.0;
  const std::vector<Message> inbox = {{VehicleId{0}, msg}};
  const Decision d = agent->Step(Observe(self, 0.0, 0, inbox));
  EXPECT_EQ(d.command.speed_m_s, 8.0);
  EXPECT_GT(d.command.yaw_rate_rad_s, 0.0);  // turn left, toward +y
  EXPECT_NEAR(d.command.pitch_rate_rad_s, 0.0, 1e-12);
}

TEST(FormationAgent, ConsensusConvergesOnAConnectedGraph) {
  // five agents on a path graph 0–1–2–3–4, fixed in place; messages are one round late
  constexpr uint32_t kN = 5;
  ParamSet p = Params();
  auto alg = FormationAlgorithmInfo().make(p, MakeRun(kN));
  std::vector<std::unique_ptr<Agent>> agents;
  std::vector<engine::VehicleState> states(kN);
  for (uint32_t i = 0; i < kN; ++i) {
    agents.push_back(alg->MakeAgent(VehicleId{i}));
    agents.back()->Reset(Context(i, kN));
    states[i].id = VehicleId{i};
    states[i].pose.position_m = {20.0 * i, 5.0 * i * i, -3.0 * i};
    states[i].pose.yaw_rad = -1.5 + 0.7 * i;
    states[i].speed_m_s = 4.0;
  }
  std::vector<std::shared_ptr<const MessagePayload>> sent(kN);
  for (uint64_t round = 0; round < 400; ++round) {
    std::vector<std::shared_ptr<const MessagePayload>> next(kN);
    for (uint32_t i = 0; i < kN; ++i) {
      std::vector<Message> inbox;
      for (uint32_t j : {i - 1, i + 1}) {
        if (j < kN && sent[j]) inbox.push_back({VehicleId{j}, sent[j]});
      }
      next[i] = agents[i]->Step(Observe(states[i], 0.01 * round, round, inbox)).broadcast;
    }
    sent = next;
  }
  const auto& a0 = dynamic_cast<const FormationAgent&>(*agents[0]);
  for (uint32_t i = 1; i < kN; ++i) {
    const auto& a = dynamic_cast<const FormationAgent&>(*agents[i]);
    EXPECT_NEAR(a.consensus_yaw_rad(), a0.consensus_yaw_rad(), 1e-6);
    EXPECT_NEAR(a.consensus_speed_m_s(), a0.consensus_speed_m_s(), 1e-6);
    EXPECT_NEAR(engine::Distance(a.centre_m(), a0.centre_m()), 0.0, 1e-6);
  }
  // the agreed values lie within the initial ones
  EXPECT_GT(a0.consensus_yaw_rad(), -1.5);
  EXPECT_LT(a0.consensus_yaw_rad(), 1.3);
  EXPECT_GT(a0.centre_m().x, 0.0);
  EXPECT_LT(a0.centre_m().x, 80.0);
}

/// The engine's vehicle model without Bullet: clamp, θ += q dt, ψ += r dt, ξ += v c dt.
void Integrate(engine::VehicleState& s, const Command& cmd, const engine::VehicleProfile& p,
               double dt) {
  const double v_goal = std::clamp(cmd.speed_m_s, p.v_min_m_s, p.v_max_m_s);
  const double dv = std::clamp(v_goal - s.speed_m_s, -p.a_max_m_s2 * dt, p.a_max_m_s2 * dt);
  s.speed_m_s += dv;
  double q = std::clamp(cmd.pitch_rate_rad_s, -p.q_max_rad_s, p.q_max_rad_s);
  double r = std::clamp(cmd.yaw_rate_rad_s, -p.r_max_rad_s, p.r_max_rad_s);
  const double ct = std::cos(s.pose.pitch_rad);
  const double u = std::sqrt(q * q + ct * ct * r * r);
  if (u > p.u_max_rad_s) {
    q *= p.u_max_rad_s / u;
    r *= p.u_max_rad_s / u;
  }
  s.pose.pitch_rad = std::clamp(s.pose.pitch_rad + q * dt, -p.pitch_limit_rad, p.pitch_limit_rad);
  s.pose.yaw_rad = engine::WrapAngle(s.pose.yaw_rad + r * dt);
  s.pose.position_m += Centreline(s.pose) * (s.speed_m_s * dt);
  s.path_length_m += s.speed_m_s * dt;
}

struct KinematicRun {
  bool finished = false;
  Summary summary;
  double seconds = 0.0;
};

/// Runs a formation with all-to-all links within R_c, a round every tick, until it finishes.
KinematicRun RunKinematic(const ParamSet& params, uint32_t n, uint64_t trial, double max_s,
                          double a_max_m_s2 = 3.0) {
  RunContext run = MakeRun(n, 42, trial);
  run.world.profile.a_max_m_s2 = a_max_m_s2;
  auto alg = FormationAlgorithmInfo().make(params, run);
  const double dt = 0.01;
  std::vector<std::unique_ptr<Agent>> agents;
  std::vector<Agent*> raw;
  engine::Snapshot snap;
  engine::Rng place(42, trial, engine::StreamKind::kPlacement, 0);
  for (uint32_t i = 0; i < n; ++i) {
    agents.push_back(alg->MakeAgent(VehicleId{i}));
    AgentContext ctx = Context(i, n);
    ctx.profile = run.world.profile;
    ctx.seed = 42;
    ctx.trial = trial;
    agents.back()->Reset(ctx);
    raw.push_back(agents.back().get());
    engine::VehicleState s;
    s.id = VehicleId{i};
    s.pose.position_m = place.InBox({{-30, -30, -10}, {30, 30, 10}});
    s.pose.yaw_rad = place.Uniform(-3.14159, 3.14159);
    s.speed_m_s = run.world.profile.v_min_m_s;
    snap.vehicles.push_back(s);
  }
  std::vector<std::shared_ptr<const MessagePayload>> sent(n);
  KinematicRun out;
  for (uint64_t tick = 0; tick * dt < max_s && !out.finished; ++tick) {
    std::vector<std::shared_ptr<const MessagePayload>> next(n);
    std::vector<Command> commands(n);
    for (uint32_t i = 0; i < n; ++i) {
      std::vector<Message> inbox;
      for (uint32_t j = 0; j < n; ++j) {
        const double range =
            engine::Distance(snap.vehicles[i].pose.position_m, snap.vehicles[j].pose.position_m);
        if (j != i && sent[j] && range <= run.world.comms.range_m) {
          inbox.push_back({VehicleId{j}, sent[j]});
        }
      }
      const Decision d = agents[i]->Step(Observe(snap.vehicles[i], tick * dt, tick, inbox));
      next[i] = d.broadcast;
      commands[i] = d.command;
    }
    sent = next;
    for (uint32_t i = 0; i < n; ++i)
      Integrate(snap.vehicles[i], commands[i], run.world.profile, dt);
    snap.time_s = (tick + 1) * dt;
    snap.tick = tick + 1;
    snap.round = tick + 1;
    std::vector<double> row;
    alg->EndRound(snap, raw, row);
    EXPECT_EQ(row.size(), alg->MetricColumns().size());
    out.finished = alg->Finished();
  }
  out.summary = alg->Summarize();
  out.seconds = snap.time_s;
  return out;
}

const SummaryValue& Get(const Summary& s, const std::string& key) {
  for (const auto& [k, v] : s) {
    if (k == key) return v;
  }
  ADD_FAILURE() << "no summary key " << key;
  static const SummaryValue kNone = false;
  return kNone;
}

TEST(FormationKinematic, NamedFormationsConverge) {
  // pure switching needs the thesis's model, where speed is an input (no acceleration limit);
  // with the fixed wing's 3 m/s² the speed switch limit-cycles, which the boundary layer removes
  struct Case {
    const char* config;
    uint32_t n;
    double layer;
    double a_max;
  };
  for (const Case& c :
       {Case{"edge", 6, 0.0, 1e3}, Case{"edge", 6, 0.5, 3.0}, Case{"tetrahedron", 4, 0.0, 1e3},
        Case{"tetrahedron", 4, 0.5, 3.0}, Case{"random", 6, 0.5, 3.0}}) {
    ParamSet p = Params();
    p.Set("configuration", std::string(c.config));
    p.Set("boundary_layer", c.layer);
    const KinematicRun r = RunKinematic(p, c.n, 0, 120.0, c.a_max);
    SCOPED_TRACE(std::string(c.config) + " layer " + std::to_string(c.layer));
    EXPECT_TRUE(r.finished);
    EXPECT_TRUE(std::get<bool>(Get(r.summary, "converged")));
    EXPECT_LT(std::get<double>(Get(r.summary, "max_error_m")), 1.0);
    EXPECT_GT(std::get<double>(Get(r.summary, "time_to_converge_s")), 0.0);
    EXPECT_LT(std::get<double>(Get(r.summary, "final_heading_spread_rad")), 0.1);
  }
}

TEST(FormationKinematic, PureSwitchingLimitCyclesUnderAnAccelerationLimit) {
  const KinematicRun r = RunKinematic(Params(), 6, 0, 60.0, 3.0);
  EXPECT_FALSE(r.finished);
  EXPECT_GT(std::get<double>(Get(r.summary, "max_error_m")), 1.0);
  EXPECT_LT(std::get<double>(Get(r.summary, "final_heading_spread_rad")), 0.1);
}

TEST(FormationKinematic, BoundaryLayerCutsChattering) {
  ParamSet pure = Params();
  ParamSet smooth = Params();
  smooth.Set("boundary_layer", 0.5);
  const KinematicRun a = RunKinematic(pure, 6, 1, 60.0, 1e3);
  const KinematicRun b = RunKinematic(smooth, 6, 1, 60.0, 1e3);
  const double chatter_pure = std::get<double>(Get(a.summary, "chattering_per_s"));
  const double chatter_smooth = std::get<double>(Get(b.summary, "chattering_per_s"));
  EXPECT_GT(chatter_pure, 5.0 * chatter_smooth + 1.0);
}

TEST(FormationKinematic, AnonymousRobotsEndWithAValidPermutation) {
  for (const char* start : {"same", "random"}) {
    for (uint64_t trial = 0; trial < 2; ++trial) {
      ParamSet p = Params();
      p.Set("anonymous", true);
      p.Set("boundary_layer", 0.5);
      p.Set("initial_slot", std::string(start));
      const KinematicRun r = RunKinematic(p, 5, trial, 150.0);
      SCOPED_TRACE(std::string(start) + " trial " + std::to_string(trial));
      EXPECT_TRUE(r.finished);
      EXPECT_TRUE(std::get<bool>(Get(r.summary, "valid_permutation")));
      const auto& perm = std::get<std::vector<double>>(Get(r.summary, "permutation"));
      EXPECT_TRUE(IsPermutation(std::vector<uint32_t>(perm.begin(), perm.end()), 5));
      if (std::string(start) == "same") {
        EXPECT_GE(std::get<int64_t>(Get(r.summary, "slot_changes")), 4);
      }
    }
  }
}

}  // namespace
}  // namespace swarm3d::controllers
