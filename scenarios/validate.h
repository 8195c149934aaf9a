// The loader's cross-key checks that need physics, after every section is read: the work a run
// asks for (vehicles × ticks within limits:), vehicles that can get going within the run and
// cannot jump past each other between two ticks, and a placement that exists.
#pragma once

#include <yaml-cpp/yaml.h>

#include "scenarios/scenario.h"
#include "scenarios/yaml_section.h"

namespace swarm3d::scenarios {

/// Throws LoadError ("file:line: key: reason") for the first check the scenario fails; doc is
/// the file's tree (with --set applied), for the lines.
void CheckPhysics(const yaml_reader::Context& ctx, const YAML::Node& doc, const Scenario& scenario);

}  // namespace swarm3d::scenarios
