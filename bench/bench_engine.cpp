// bench_engine: what a tick costs beside the Bullet step it contains, for N = 100 … 100 000
// vehicles at constant density, and a whole 10 000-vehicle rendezvous. Each N runs in a child
// process of its own, so its peak memory is its own. Columns:
//   stock_ms   Bullet's stock btDiscreteDynamicsWorld stepping the World's bodies, walls and
//              filters (dbvt broadphase, Bullet's default margins)
//   bullet_ms  the World's own Bullet world (engine/physics.h) stepping the same bodies
//   tick_ms    a full World::Tick on 1 thread (sensing, proximity, comm graph, agents, actuation,
//              the Bullet step, read-back, targets, contacts), every tick a round start
//   ratio      tick_ms / bullet_ms (issue target ≤ 1.3 at 10 000), then tick_ms / stock_ms
//   tick2_ms   the same tick on 2 threads, wall time (after the World's probes: it runs the tick
//              on one thread when that measured faster, engine::ParallelChooser)
//   talk_ms    the 1-thread tick with every agent broadcasting every round; talk/tick ratio
//              (issue target ≤ 1.5 at 100 000)
//   rt_1t rt_2t  real-time factor at dt = 0.01 s: simulated over wall seconds, 1 and 2 threads
//   peak_MiB   the child's peak resident memory with the World and its agents (VmHWM)
// CPU columns are the calling thread's CPU time (a busy machine inflates them less than wall
// time); tick2 and the real-time factors are wall time. Run it from a Release build:
//   build/release/bench/bench_engine [--n 100,1000,...] [--no-scenario] [--scenario-seconds S]
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "engine/physics.h"
#include "engine/region.h"
#include "engine/vehicle.h"
#include "engine/worker_pool.h"
#include "engine/world.h"
#include "scenarios/loader.h"
#include "scenarios/runner.h"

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
  return v.empty() ? std::nan("") : v[v.size() / 2];
}

// this thread's CPU time, so other processes on a shared machine do not inflate the figures
double CpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}
double WallMs() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// peak resident memory of this process so far, MiB
double PeakMiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  }
  return std::nan("");
}

// runs f in a child process and returns the numbers it produced (NaNs if the child failed)
template <typename F>
std::vector<double> InChild(size_t count, F&& f) {
  int fds[2];
  if (pipe(fds) != 0) return std::vector<double>(count, std::nan(""));
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const std::vector<double> out = f();
    const auto bytes = static_cast<ssize_t>(out.size() * sizeof(double));
    const bool ok =
        out.size() == count && write(fds[1], out.data(), out.size() * sizeof(double)) == bytes;
    _exit(ok ? 0 : 1);  // no teardown: the parent has what it needs
  }
  close(fds[1]);
  std::vector<double> out(count, std::nan(""));
  if (pid > 0) {
    const auto bytes = static_cast<ssize_t>(count * sizeof(double));
    if (read(fds[0], out.data(), count * sizeof(double)) != bytes) out.assign(count, std::nan(""));
    waitpid(pid, nullptr, 0);
  }
  close(fds[0]);
  return out;
}

// the World's bodies, walls and collision filters in a Bullet world of their own
struct BareBullet {
  engine::Physics physics;
  btSphereShape sphere;
  std::vector<std::unique_ptr<btBoxShape>> wall_shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  BareBullet(const engine::WorldConfig& c, const std::vector<engine::Pose>& poses, bool tuned)
      : physics(tuned), sphere(static_cast<btScalar>(c.profile.radius_m)) {
    btDiscreteDynamicsWorld& world = physics.world();
    const engine::Region region(
        c.region, engine::Region::SafeThickness(c.wall_thickness_m, c.profile.v_max_m_s, c.dt_s));
    auto bt = [](const engine::Vec3& v) {
      return btVector3(static_cast<btScalar>(v.x), static_cast<btScalar>(v.y),
                       static_cast<btScalar>(v.z));
    };
    constexpr int kVehicles = 1 << 6, kWalls = 1 << 7;  // as engine/world.cpp
    for (const engine::WallBox& w : region.walls()) {
      wall_shapes.push_back(std::make_unique<btBoxShape>(bt(w.half_extents_m)));
      btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, wall_shapes.back().get());
      info.m_startWorldTransform.setOrigin(bt(w.center_m));
      bodies.push_back(std::make_unique<btRigidBody>(info));
      world.addRigidBody(bodies.back().get(), kWalls, kVehicles);
    }
    const int mask = kWalls | (c.physical_collisions ? kVehicles : 0);
    for (const engine::Pose& p : poses) {
      btVector3 inertia(0, 0, 0);
      sphere.calculateLocalInertia(static_cast<btScalar>(c.profile.mass_kg), inertia);
      btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(c.profile.mass_kg),
                                                    nullptr, &sphere, inertia);
      info.m_startWorldTransform.setOrigin(bt(p.position_m));
      info.m_friction = 0;
      info.m_restitution = 0;
      bodies.push_back(std::make_unique<btRigidBody>(info));
      btRigidBody* b = bodies.back().get();
      b->setAngularFactor(0);
      b->setFlags(b->getFlags() &
                  ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);  // as engine/vehicle.cpp
      b->setActivationState(DISABLE_DEACTIVATION);
      b->setLinearVelocity(bt(engine::Centreline(p) * kSpeedMS));
      world.addRigidBody(b, kVehicles, mask);
    }
  }
  void Step() { physics.Step(kDtS); }
};

int TimedTicks(uint32_t n) { return n >= 100000 ? 20 : (n >= 10000 ? 100 : 300); }

// Bullet's stock world with the World's bodies: median ms a step
double StockBullet(uint32_t n) {
  const engine::WorldConfig config = BenchConfig(n);
  BareBullet bare(config, engine::PlaceVehicles(config), false);
  std::vector<double> ms;
  for (int k = 0; k < kWarmUpTicks; ++k) bare.Step();
  for (int k = 0; k < TimedTicks(n); ++k) {
    const double t0 = CpuMs();
    bare.Step();
    ms.push_back(CpuMs() - t0);
  }
  return Median(ms);
}

// the World on 1 thread beside its own Bullet world: {bullet, tick, tick wall, talk, peak}
std::vector<double> OneThread(uint32_t n) {
  const engine::WorldConfig config = BenchConfig(n);
  engine::World world(config, {engine::RoundRule::Kind::kPeriodic, kDtS, 60.0}, 1);
  std::vector<CircleAgent> agents(n);
  std::vector<engine::Agent*> ptrs;
  for (auto& a : agents) ptrs.push_back(&a);
  const int ticks = TimedTicks(n);
  // the World alone first (vehicles reach cruise speed, buffers grow), talkative ticks included,
  // for its peak memory
  for (int k = 0; k < kWarmUpTicks; ++k) world.Tick(ptrs);
  std::vector<double> talk_ms;
  for (auto& a : agents) a.talkative = true;
  for (int k = 0; k < ticks / 2; ++k) {
    const double t0 = CpuMs();
    world.Tick(ptrs);
    talk_ms.push_back(CpuMs() - t0);
  }
  for (auto& a : agents) a.talkative = false;
  const double peak = PeakMiB();

  // then tick by tick in turn with the same bodies in a bare Bullet world (same cache pressure)
  std::vector<engine::Pose> poses;
  for (const auto& v : world.snapshot().vehicles) poses.push_back(v.pose);
  BareBullet bare(config, poses, true);
  for (int k = 0; k < kWarmUpTicks; ++k) {
    world.Tick(ptrs);
    bare.Step();
  }
  std::vector<double> bullet_ms, tick_ms, wall_ms;
  for (int k = 0; k < ticks; ++k) {
    double t0 = CpuMs();
    bare.Step();
    bullet_ms.push_back(CpuMs() - t0);
    const double w0 = WallMs();
    t0 = CpuMs();
    world.Tick(ptrs);
    tick_ms.push_back(CpuMs() - t0);
    wall_ms.push_back(WallMs() - w0);
  }
  return {Median(bullet_ms), Median(tick_ms), Median(wall_ms), Median(talk_ms), peak};
}

// the World on 2 threads: median wall ms a tick
double TwoThreads(uint32_t n) {
  const engine::WorldConfig config = BenchConfig(n);
  engine::World world(config, {engine::RoundRule::Kind::kPeriodic, kDtS, 60.0}, 2);
  std::vector<CircleAgent> agents(n);
  std::vector<engine::Agent*> ptrs;
  for (auto& a : agents) ptrs.push_back(&a);
  // past the World's probes of one thread against two (engine::ParallelChooser): the timed
  // ticks run as it chose
  const int warm_up = std::max<int>(2 * kWarmUpTicks, 2 * engine::ParallelChooser::kProbe);
  for (int k = 0; k < warm_up; ++k) world.Tick(ptrs);
  std::vector<double> ms;
  for (int k = 0; k < TimedTicks(n); ++k) {
    const double w0 = WallMs();
    world.Tick(ptrs);
    ms.push_back(WallMs() - w0);
  }
  return Median(ms);
}

// scenarios/rendezvous.yaml with 10 000 vehicles in a 1 km cube, the first seconds of it:
// {wall s of the run after loading, simulated s}
std::vector<double> Rendezvous(unsigned threads, double seconds) {
  namespace sc = swarm3d::scenarios;
  sc::Warnings warnings;
  const sc::Scenario scenario =
      sc::LoadScenarioFile(std::string(SWARM3D_SCENARIO_DIR) + "/rendezvous.yaml",
                           {"vehicles.count=10000", "region.size=[1000, 1000, 1000]",
                            "vehicles.placement.box={min: [50, 50, 50], max: [950, 950, 950]}",
                            "stop.max_seconds=" + std::to_string(seconds), "render.enabled=false"},
                           &warnings);
  sc::RunOptions options;
  options.threads = threads;
  const sc::RunResult result = sc::RunScenario(scenario, options);
  return {result.wall_time_s, result.sim_time_s};
}

std::vector<uint32_t> ParseList(const char* s) {
  std::vector<uint32_t> out;
  for (const char* p = s; *p != '\0';) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(p, &end, 10);
    if (end == p) break;
    out.push_back(static_cast<uint32_t>(v));
    p = *end == ',' ? end + 1 : end;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<uint32_t> sizes = {100, 1000, 10000, 100000};
  bool scenario = true;
  double scenario_seconds = 5.0;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--n") == 0 && a + 1 < argc) {
      sizes = ParseList(argv[++a]);
    } else if (std::strcmp(argv[a], "--no-scenario") == 0) {
      scenario = false;
    } else if (std::strcmp(argv[a], "--scenario-seconds") == 0 && a + 1 < argc) {
      scenario_seconds = std::max(0.1, std::atof(argv[++a]));
    } else {
      std::fprintf(
          stderr,
          "usage: bench_engine [--n 100,1000,...] [--no-scenario] [--scenario-seconds S]\n");
      return 2;
    }
  }
  std::printf(
      "constant density: 1 vehicle per %.0f m^3, R_c = %.0f m, dt = %.2f s, quadrotor, "
      "physical collisions on, %u cores\n",
      kSpacingM * kSpacingM * kSpacingM, kCommRangeM, kDtS, std::thread::hardware_concurrency());
  std::printf("%8s %9s %9s %9s %6s %6s %9s %9s %6s %7s %7s %9s\n", "N", "stock_ms", "bullet_ms",
              "tick_ms", "ratio", "/stock", "tick2_ms", "talk_ms", "ratio", "rt_1t", "rt_2t",
              "peak_MiB");
  for (uint32_t n : sizes) {
    const double stock = InChild(1, [n] { return std::vector<double>{StockBullet(n)}; })[0];
    const std::vector<double> one = InChild(5, [n] { return OneThread(n); });
    const double two = InChild(1, [n] { return std::vector<double>{TwoThreads(n)}; })[0];
    const double bullet = one[0], tick = one[1], wall = one[2], talk = one[3], peak = one[4];
    const double dt_ms = 1e3 * kDtS;
    std::printf("%8u %9.3f %9.3f %9.3f %6.2f %6.2f %9.3f %9.3f %6.2f %7.2f %7.2f %9.1f\n", n, stock,
                bullet, tick, tick / bullet, tick / stock, two, talk, talk / tick, dt_ms / wall,
                dt_ms / two, peak);
  }
  if (scenario) {
    std::printf(
        "\nscenarios/rendezvous.yaml, 10 000 vehicles in a 1 km cube, the first %.1f "
        "simulated s (loading not counted)\n",
        scenario_seconds);
    std::printf("%8s %9s %9s %7s\n", "threads", "wall_s", "sim_s", "rt");
    for (unsigned threads : {1u, 2u}) {
      const std::vector<double> r =
          InChild(2, [threads, scenario_seconds] { return Rendezvous(threads, scenario_seconds); });
      std::printf("%8u %9.2f %9.2f %7.2f\n", threads, r[0], r[1], r[1] / r[0]);
    }
  }
  return 0;
}
