// A tick of the World allocates nothing once its buffers have grown: every stage reuses its
// vectors, and the worker pool takes its stages' lambdas by reference (a std::function would
// allocate for a lambda of more than two captured words). Counted with a global operator new,
// which is why this test has an executable of its own.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "engine/world.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace swarm3d::engine {
namespace {

// every vehicle flies the same straight line at the same speed, so no pair's distance changes:
// the neighbour lists keep their sizes through their rebuilds
struct AlongX : Agent {
  void Reset(const AgentContext&) override {}
  Decision Step(const Observation&) override {
    Decision d;
    d.command = {2.0, 0.0, 0.0};
    return d;
  }
};

TEST(WorldAllocations, SteadyTicksAllocateNothing) {
  for (unsigned threads : {1u, 2u}) {
    SCOPED_TRACE(threads);
    WorldConfig c;
    c.seed = 3;
    c.dt_s = 0.01;
    c.vehicle_count = 1000;  // past kMinParallelCheap: the pool's paths run
    c.profile = *FindProfile("quadrotor");
    c.region = {{0, 0, 0}, {200, 200, 200}};
    c.placement.box = {{20, 20, 20}, {120, 120, 120}};
    c.placement.min_spacing_m = 2.0;
    c.placement.random_heading = false;
    c.comms.range_m = 15.0;
    World world(c, {RoundRule::Kind::kPeriodic, c.dt_s, 60.0}, threads);  // a round every tick
    world.set_measured_threads(false);  // every tick on the pool's paths
    std::vector<AlongX> agents(c.vehicle_count);
    std::vector<Agent*> pointers;
    for (AlongX& a : agents) pointers.push_back(&a);
    // reach cruise speed and pass a rebuild of the neighbour lists (2 m/s, skins of 1-1.5 m)
    for (int k = 0; k < 150; ++k) world.Tick(pointers);
    g_allocations = 0;
    g_counting = true;
    for (int k = 0; k < 200; ++k) world.Tick(pointers);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "allocations in 200 ticks";
    EXPECT_GT(world.snapshot().links.size(), 0u) << "the comm graph should have edges";
  }
}

}  // namespace
}  // namespace swarm3d::engine
