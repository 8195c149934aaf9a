// bench_avoidance: what onboard collision avoidance costs per tick. The same fleet of quadrotors
// flies to random goals (a new one on arrival) at constant density, through the full World::Tick
// with Guidance::Fly, three ways: avoidance on (proximity sensing + ORCA filter), avoidance off
// (the sensing still runs), and the proximity range shrunk to the safety distance (almost no
// sightings: the tick without either). Prints a table; run it from a Release build.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <vector>

#include "controllers/guidance.h"
#include "engine/rng.h"
#include "engine/world.h"

namespace {

using namespace swarm3d;

constexpr double kSpacingM = 10.0;  // one vehicle per 10³ m³
constexpr double kDtS = 0.01;
constexpr int kWarmUpTicks = 200;
constexpr int kTimedTicks = 100;

// flies to a random goal in the region with the guidance every agent uses; a new goal on arrival
class WanderAgent : public engine::Agent {
 public:
  void Reset(const engine::AgentContext& c) override {
    guidance_ = controllers::Guidance(c.profile, {}, c.avoidance, c.dt_s);
    rng_ = c.Stream();
    region_ = c.region;
    goal_ = rng_.InBox(region_);
  }
  engine::Decision Step(const engine::Observation& o) override {
    engine::Decision d;
    bool arrived = false;
    d.command = guidance_.Fly(o, goal_, arrived);
    if (arrived) goal_ = rng_.InBox(region_);
    return d;
  }

 private:
  controllers::Guidance guidance_;
  engine::Rng rng_{0};
  engine::Box region_;
  engine::Vec3 goal_;
};

double CpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Result {
  double tick_ms = 0.0;
  uint64_t collisions = 0;
};

Result Run(uint32_t n, bool avoidance, bool sensing) {
  engine::WorldConfig c;
  c.seed = 7;
  c.dt_s = kDtS;
  const double side_m = kSpacingM * std::cbrt(static_cast<double>(n));
  c.region = {{0, 0, 0}, {side_m, side_m, side_m}};
  c.vehicle_count = n;
  c.profile = *engine::FindProfile("quadrotor");
  c.placement.box = c.region;
  c.placement.min_spacing_m = 1.0;
  c.comms.range_m = 15.0;
  c.avoidance.enabled = avoidance;
  const double safety_m = 2.0 * c.profile.radius_m + c.avoidance.separation_margin_m;
  c.sensing.proximity_range_m =
      sensing ? engine::DefaultProximityRange(c.profile, c.avoidance.separation_margin_m) : safety_m;
  engine::World world(c, {engine::RoundRule::Kind::kPeriodic, 1.0, 60.0});
  std::vector<WanderAgent> agents(n);
  std::vector<engine::Agent*> ptrs;
  for (uint32_t i = 0; i < n; ++i) {
    engine::AgentContext context;
    context.id = engine::VehicleId{i};
    context.profile = c.profile;
    context.region = c.region;
    context.dt_s = kDtS;
    context.seed = c.seed;
    context.avoidance = c.avoidance;
    agents[i].Reset(context);
    ptrs.push_back(&agents[i]);
  }
  for (int k = 0; k < kWarmUpTicks; ++k) world.Tick(ptrs);
  std::vector<double> ms;
  for (int k = 0; k < kTimedTicks; ++k) {
    const double t0 = CpuMs();
    world.Tick(ptrs);
    ms.push_back(CpuMs() - t0);
  }
  std::sort(ms.begin(), ms.end());
  Result r;
  r.tick_ms = ms[ms.size() / 2];
  r.collisions = world.snapshot().collisions;
  return r;
}

}  // namespace

int main() {
  std::printf("median thread CPU ms per World::Tick; quadrotors to random goals, 1 per %.0f m^3, "
              "physical collisions, dt = %.2f s\n", kSpacingM * kSpacingM * kSpacingM, kDtS);
  std::printf("%8s %12s %12s %12s %10s %12s %12s\n", "N", "no_sensing", "sensing_only",
              "avoidance", "cost", "contacts_off", "contacts_on");
  for (uint32_t n : {1000u, 10000u}) {
    const Result bare = Run(n, false, false);
    const Result off = Run(n, false, true);
    const Result on = Run(n, true, true);
    std::printf("%8u %12.3f %12.3f %12.3f %9.2fx %12lu %12lu\n", n, bare.tick_ms, off.tick_ms,
                on.tick_ms, on.tick_ms / bare.tick_ms, static_cast<unsigned long>(off.collisions),
                static_cast<unsigned long>(on.collisions));
  }
  return 0;
}
