// The contract between the World and the onboard controllers: what an agent observes, what it
// decides, the messages it exchanges and how rounds end. controllers/ implements it.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "engine/proximity.h"
#include "engine/rng.h"
#include "engine/types.h"
#include "engine/vehicle_profile.h"

namespace swarm3d::engine {

/// Base of every algorithm's message. Broadcast messages are immutable and shared by receivers.
struct MessagePayload {
  virtual ~MessagePayload() = default;
};

/// A message received from a neighbour: sent at the previous round boundary.
struct Message {
  VehicleId from;
  std::shared_ptr<const MessagePayload> payload;
};

/// A target the vehicle's own sensor sees this tick (within R_s).
struct TargetSighting {
  TargetId id;
  Vec3 position_m;
};

/// What the agent knows when it decides: local information only.
struct Observation {
  double time_s = 0.0;
  uint64_t tick = 0;
  uint64_t round = 0;        ///< index of the current round (starts at 0)
  bool round_start = false;  ///< true on the first tick of a round: inbox is filled, broadcast now
  VehicleState self;
  std::span<const Message> inbox;             ///< messages sent at the previous round boundary
  std::span<const TargetSighting> sightings;  ///< targets within R_s of this vehicle now
  ProximityView proximity;                       ///< other vehicles within proximity range now
  std::span<const WallSighting> walls;           ///< region walls within proximity range now
};

/// What the agent asks for: a command every tick, a broadcast at round starts.
struct Decision {
  Command command;
  bool at_goal = true;  ///< arrival rounds end when every live agent is at its goal
  bool done = false;    ///< the agent's own stop rule is met (search algorithms)
  std::shared_ptr<const MessagePayload> broadcast;  ///< read at round starts; null = silent
};

/// Fixed facts a vehicle knows about itself and its deployment.
struct AgentContext {
  VehicleId id;
  uint32_t vehicle_count = 0;
  VehicleProfile profile;
  Box region;
  double sensing_range_m = 0.0;
  double comm_range_m = 0.0;
  double dt_s = 0.01;
  uint64_t seed = 0;
  uint64_t trial = 0;
  AvoidanceConfig avoidance;  ///< the collision avoidance its guidance applies
  /// this agent's own random stream, derived from (seed, trial, vehicle id)
  Rng Stream() const {
    return Rng(seed, trial, StreamKind::kAgent, id.value);
  }
};

/// One vehicle's controller. Memory is member state, cleared by Reset.
class Agent {
 public:
  virtual ~Agent() = default;
  /// Clears all memory and binds the agent to its vehicle.
  virtual void Reset(const AgentContext& context) = 0;
  /// Called every tick for a live vehicle, in id order.
  virtual Decision Step(const Observation& observation) = 0;
};

/// How rounds (communication instants) are delimited.
struct RoundRule {
  enum class Kind {
    kArrival,   ///< a round ends when every live agent is at its goal, or after timeout_s
    kPeriodic,  ///< a round every period_s (the formation law's comm_period)
  };
  Kind kind = Kind::kArrival;
  double period_s = 0.01;
  double timeout_s = 60.0;
};

}  // namespace swarm3d::engine
