// bench_engine: per-tick cost of bare Bullet against a full World::Tick on the same bodies, and
// the comm graph's grid build against the naive O(N²) search, for N = 100 … 100 000 vehicles at
// constant density. Prints a table; run it from a Release build.
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <vector>

#include "engine/comm_graph.h"
#include "engine/region.h"
#include "engine/world.h"

namespace {

using namespace swarm3d;

constexpr double kSpacingM = 10.0;  // one vehicle per 10³ m³
constexpr double kCommRangeM = 15.0;
constexpr double kDtS = 0.01;
// cruise speed of every vehicle, reached after kWarmUpTicks (quadrotor a_max = 4 m/s²)
constexpr double kSpeedMS = 1.0;
constexpr int kWarmUpTicks = 30;

// flies a wide circle at cruise speed; when talkative, broadcasts the same payload every round
struct CircleAgent : engine::Agent {
  bool talkative = false;
  std::shared_ptr<const engine::MessagePayload> payload =
      std::make_shared<engine::MessagePayload>();
  void Reset(const engine::AgentContext&) override {}
  engine::Decision Step(const engine::Observation& o) override {
    engine::Decision d;
    d.command = {kSpeedMS, 0.0, 0.2};
    if (talkative && o.round_start) d.broadcast = payload;
    return d;
  }
};

engine::WorldConfig BenchConfig(uint32_t n) {
  engine::WorldConfig c;
  c.seed = 7;
  c.dt_s = kDtS;
  const double side_m = kSpacingM * std::cbrt(static_cast<double>(n));
  c.region = {{0, 0, 0}, {side_m, side_m, side_m}};
  c.vehicle_count = n;
  c.profile = *engine::FindProfile("quadrotor");
  c.placement.box = c.region;
  c.comms.range_m = kCommRangeM;
  c.sensing.range_m = 10.0;
  c.targets.static_count = 10;
  c.targets.moving_count = 10;
  return c;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// this thread's CPU time, so other processes on a shared machine do not inflate the figures
double CpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

template <typename F>
double MedianMs(int reps, F&& f) {
  std::vector<double> ms;
  for (int r = 0; r < reps; ++r) {
    const double t0 = CpuMs();
    f();
    ms.push_back(CpuMs() - t0);
  }
  return Median(ms);
}

// a bare Bullet world with the World's bodies: same walls, spheres, filters and velocities
struct BareBullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btSphereShape sphere;
  std::vector<std::unique_ptr<btBoxShape>> wall_shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  BareBullet(const engine::WorldConfig& c, const engine::Snapshot& s)
      : sphere(static_cast<btScalar>(c.profile.radius_m)) {
    world.setGravity(btVector3(0, 0, 0));
    const engine::Region region(
        c.region, engine::Region::SafeThickness(c.wall_thickness_m, c.profile.v_max_m_s, c.dt_s));
    auto bt = [](const engine::Vec3& v) {
      return btVector3(static_cast<btScalar>(v.x), static_cast<btScalar>(v.y), static_cast<btScalar>(v.z));
    };
    for (const engine::WallBox& w : region.walls()) {
      wall_shapes.push_back(std::make_unique<btBoxShape>(bt(w.half_extents_m)));
      btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, wall_shapes.back().get());
      info.m_startWorldTransform.setOrigin(bt(w.center_m));
      bodies.push_back(std::make_unique<btRigidBody>(info));
      world.addRigidBody(bodies.back().get(), 1 << 7, 1 << 6);
    }
    for (const engine::VehicleState& v : s.vehicles) {
      btVector3 inertia(0, 0, 0);
      sphere.calculateLocalInertia(static_cast<btScalar>(c.profile.mass_kg), inertia);
      btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(c.profile.mass_kg), nullptr,
                                                    &sphere, inertia);
      info.m_startWorldTransform.setOrigin(bt(v.pose.position_m));
      bodies.push_back(std::make_unique<btRigidBody>(info));
      btRigidBody* b = bodies.back().get();
      b->setAngularFactor(0);
      b->setFlags(b->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);  // as engine/vehicle.cpp
      b->setActivationState(DISABLE_DEACTIVATION);
      b->setLinearVelocity(bt(engine::Centreline(v.pose) * kSpeedMS));
      world.addRigidBody(b, 1 << 6, 1 << 7);
    }
  }
  ~BareBullet() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }
  void Step() { world.stepSimulation(static_cast<btScalar>(kDtS), 1, static_cast<btScalar>(kDtS)); }
};

}  // namespace

int main() {
  std::printf("median thread CPU time per call; ");
  std::printf("constant density: 1 vehicle per %.0f m^3, R_c = %.0f m, dt = %.2f s, quadrotor\n",
              kSpacingM * kSpacingM * kSpacingM, kCommRangeM, kDtS);
  std::printf("%8s %10s %10s %6s %10s %6s %10s %10s %8s %7s\n", "N", "bullet_ms", "tick_ms",
              "ratio", "talk_ms", "ratio", "graph_ms", "naive_ms", "speedup", "degree");
  for (uint32_t n : {100u, 1000u, 10000u, 100000u}) {
    const engine::WorldConfig config = BenchConfig(n);
    engine::World world(config, {engine::RoundRule::Kind::kPeriodic, kDtS, 60.0});
    std::vector<CircleAgent> agents(n);
    std::vector<engine::Agent*> ptrs;
    for (auto& a : agents) ptrs.push_back(&a);
    BareBullet bare(config, world.snapshot());

    // warm up both (vehicles reach cruise speed, buffers grow, the broadphase settles), then
    // time them tick by tick in turn, so both see the same cache pressure
    const int ticks = n >= 100000 ? 20 : (n >= 10000 ? 100 : 300);
    for (int k = 0; k < kWarmUpTicks; ++k) {
      world.Tick(ptrs);
      bare.Step();
    }
    std::vector<double> bullet_ms, tick_ms, talk_ms;
    for (int k = 0; k < ticks; ++k) {
      bullet_ms.push_back(MedianMs(1, [&] { bare.Step(); }));
      tick_ms.push_back(MedianMs(1, [&] { world.Tick(ptrs); }));
    }
    // the same with every agent broadcasting each round (message delivery every tick)
    for (auto& a : agents) a.talkative = true;
    for (int k = 0; k < ticks / 2; ++k) talk_ms.push_back(MedianMs(1, [&] { world.Tick(ptrs); }));

    // comm graph over the vehicles' current positions
    std::vector<engine::Vec3> points;
    for (const auto& v : world.snapshot().vehicles) points.push_back(v.pose.position_m);
    engine::CommGraph graph, naive;
    const double graph_ms = MedianMs(n >= 100000 ? 5 : 21, [&] { graph.Build(points, {}, kCommRangeM); });
    double naive_ms = std::nan("");
    if (n <= 10000) naive_ms = MedianMs(n >= 10000 ? 3 : 11, [&] { naive.BuildBruteForce(points, {}, kCommRangeM); });

    const double b = Median(bullet_ms), t = Median(tick_ms), m = Median(talk_ms);
    std::printf("%8u %10.3f %10.3f %6.2f %10.3f %6.2f %10.3f %10.3f %8.1f %7.2f\n", n, b, t, t / b, m,
                m / b, graph_ms, naive_ms, naive_ms / graph_ms,
                2.0 * static_cast<double>(graph.edge_count()) / n);
  }
  return 0;
}
