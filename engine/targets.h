// Targets the sensors search for: static (uniform, clustered or listed), moving (thesis ch. 5,
// eq. movingt: a direction uniform on the sphere, a normal step length, a new heading when a step
// would leave the region) and intruders flying a straight line into the region from outside.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/rng.h"
#include "engine/snapshot.h"
#include "engine/world_config.h"

namespace swarm3d::engine {

class Targets {
 public:
  /// Places every target from config with the stream (seed, trial, kTargets, 0). Ids run static,
  /// then moving, then intruders.
  Targets(const TargetsConfig& config, const Box& region, uint64_t seed, uint64_t trial);

  /// Advances moving targets and active intruders by dt_s, to end_time_s.
  void Move(double dt_s, double end_time_s);
  /// Sets waiting intruders on their way.
  void ReleaseIntruders();

  std::span<const TargetState> states() const { return states_; }
  std::span<TargetState> states() { return states_; }
  size_t size() const { return states_.size(); }

 private:
  // the current straight leg of a moving target or intruder
  struct Leg {
    Vec3 direction;          // unit vector
    double remaining_m = 0;  // left on this step (moving targets only)
    double speed_m_s = 0;
  };

  void DrawStep(TargetState& target, Leg& leg);

  TargetsConfig config_;
  Box region_;
  Rng rng_;
  std::vector<TargetState> states_;
  std::vector<Leg> legs_;  // one per target; static targets' legs are unused
};

}  // namespace swarm3d::engine
