// Controllers' view of the World's agent contract (engine/agent.h): one Agent per vehicle, seeing
// only local information (its own state, the time, the region bounds, its own sensor, and last
// round's messages from neighbours within R_c). The names are brought into swarm3d::controllers.
#pragma once

#include "engine/agent.h"
#include "engine/types.h"

namespace swarm3d::controllers {

using engine::Command;
using engine::TargetId;
using engine::Vec3;
using engine::VehicleId;

using engine::Agent;
using engine::AgentContext;
using engine::Decision;
using engine::Message;
using engine::MessagePayload;
using engine::Observation;
using engine::RoundRule;
using engine::TargetSighting;

}  // namespace swarm3d::controllers
