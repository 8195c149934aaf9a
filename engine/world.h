// The World owns all simulation state: the Bullet dynamics world (zero gravity), the region
// walls, the vehicles, the targets, the comm graph, the clock and the seeded streams. Tick()
// advances one fixed dt through the named stages of a tick.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "engine/agent.h"
#include "engine/snapshot.h"
#include "engine/world_config.h"

namespace swarm3d::engine {

class World {
 public:
  /// Builds the Bullet world, walls, vehicles (placed from config) and targets. A tick's
  /// per-vehicle stages (sensing, the comm graph, the agents' decisions, actuation, read-back,
  /// detection) run on `threads` threads (the calling one included); the Bullet step and the
  /// delivery of messages stay on the calling thread, and results are the same for any count.
  /// Agents that must run on the calling thread (Python's) need threads = 1.
  World(const WorldConfig& config, const RoundRule& rounds, unsigned threads = 1);

  /// true (the default): with threads > 1, each tick runs on them or on the calling thread
  /// alone, whichever a few timed ticks found faster (engine::ParallelChooser; the results are
  /// the same either way). false: always on all of them, for tests that must exercise the pool.
  void set_measured_threads(bool measured);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// One tick: sense → communicate (round starts) → decide → actuate → step → read back,
  /// detect targets and contacts → record. agents[i] drives vehicle i.
  void Tick(std::span<Agent* const> agents);

  /// The world after the last tick.
  const Snapshot& snapshot() const;
  double time_s() const;
  uint64_t tick() const;
  /// Rounds completed so far.
  uint64_t rounds_completed() const;
  /// True when the last Tick() ended a round.
  bool round_ended() const;
  /// True when every live agent reported done on the last tick (and at least one is live).
  bool all_done() const;
  /// Live (not failed) vehicles.
  uint32_t live_count() const;
  const WorldConfig& config() const;
  /// Sets intruders that wait outside (TargetsConfig::intruders_wait) on their way.
  void ReleaseIntruders();

  /// Digest of the full state (positions, headings, speeds, targets,
  /// time), for determinism tests: equal runs give equal hashes.
  uint64_t StateHash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm3d::engine
