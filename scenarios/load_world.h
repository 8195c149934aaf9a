// The world's sections of a scenario file (region, wall_thickness, guidance, vehicles, comms,
// sensing, targets) into an engine::WorldConfig; the keys are listed in loader.cpp's schema.
#pragma once

#include "engine/world_config.h"
#include "scenarios/yaml_section.h"

namespace swarm3d::scenarios {

/// Reads the world's sections of root into world (seed, trial and dt are read before, by the
/// loader); every error is a LoadError at the key.
void LoadWorld(const yaml_reader::Section& root, engine::WorldConfig& world);

}  // namespace swarm3d::scenarios
