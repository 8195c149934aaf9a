// Plain configuration structs the World is built from; the scenario loader fills them.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/proximity.h"
#include "engine/types.h"
#include "engine/vehicle_profile.h"

namespace swarm3d::engine {

/// Initial placement of the vehicles.
struct PlacementConfig {
  enum class Kind { kUniformBox, kList };
  Kind kind = Kind::kUniformBox;
  Box box{{0, 0, 0}, {10, 10, 10}};  ///< kUniformBox: positions drawn uniformly in here
  std::vector<Vec3> positions_m;     ///< kList: one per vehicle
  double min_spacing_m = 0.0;        ///< kUniformBox: redraw a point closer than this to another
  /// kUniformBox, > 0: redraw a vehicle's point until it lies within this of an earlier vehicle,
  /// so that the disk graph at this range starts connected (a connected random deployment)
  double connected_within_m = 0.0;
  bool random_heading = true;        ///< yaw uniform in (−π, π]; pitch 0
  double yaw_rad = 0.0;              ///< used when random_heading is false
  std::vector<double> headings_rad;  ///< kList, random_heading false: one yaw per vehicle, or empty
};

/// A failure of one vehicle at a given time: it stops moving and broadcasting.
struct FailureAt {
  VehicleId id;
  double time_s = 0.0;
};

struct FailureConfig {
  std::vector<FailureAt> at;     ///< failures at given times
  double random_rate_per_s = 0;  ///< each live vehicle fails with this hazard rate
  uint32_t random_max = 0;       ///< at most this many random failures (0 = no random failures)
};

struct CommsConfig {
  double range_m = 100.0;  ///< R_c
  double loss = 0.0;       ///< probability that one message to one neighbour is lost
  FailureConfig failures;
};

enum class DetectMode { kAlongPath, kAtVertices };

struct SensingConfig {
  double range_m = 10.0;  ///< R_s
  DetectMode detect = DetectMode::kAlongPath;
  /// other vehicles and walls within this are sensed every tick; 0 = DefaultProximityRange
  double proximity_range_m = 0.0;
  double proximity_noise_m = 0.0;  ///< σ of each sighting component (m, and m/s for velocity)
};

/// Targets: static (sparse uniform, clustered or listed), moving (thesis ch. 5), intruders.
struct TargetsConfig {
  enum class Layout { kUniform, kClustered, kList };
  uint32_t static_count = 0;
  Layout layout = Layout::kUniform;
  uint32_t clusters = 1;
  double cluster_spread_m = 5.0;  ///< standard deviation of a target about its cluster centre
  std::vector<Vec3> positions_m;  ///< kList

  uint32_t moving_count = 0;
  double moving_speed_m_s = 1.0;     ///< speed along a step
  double moving_step_mean_m = 10.0;  ///< step length ~ N(mean, sd), thesis ch. 5
  double moving_step_sd_m = 3.0;

  uint32_t intruder_count = 0;
  double intruder_speed_m_s = 1.0;  ///< straight line from outside through the region
  /// intruders wait outside, neither moving nor seen, until World::ReleaseIntruders()
  bool intruders_wait = false;
};

/// Everything the engine needs to build a World.
struct WorldConfig {
  uint64_t seed = 1;
  uint64_t trial = 0;
  double dt_s = 0.01;
  Box region{{0, 0, 0}, {100, 100, 100}};
  double wall_thickness_m = 1.0;
  uint32_t vehicle_count = 10;
  VehicleProfile profile;
  PlacementConfig placement;
  bool physical_collisions = true;  ///< vehicle–vehicle contacts resolved (true) or only counted
  CommsConfig comms;
  SensingConfig sensing;
  TargetsConfig targets;
  /// the onboard collision avoidance every agent's guidance applies (the World only passes it on)
  AvoidanceConfig avoidance;
};

}  // namespace swarm3d::engine
