// The `expect:` block of a scenario file: which summary keys a run must show and how, read into
// ExpectSpec with the loader's file:line: key errors. scenarios/expect.h checks runs against it.
#pragma once

#include "controllers/summary.h"
#include "scenarios/scenario.h"
#include "scenarios/yaml_section.h"

namespace swarm3d::scenarios {

/// Reads root's `expect:` section. `prototype` holds the entries a run of this scenario reports
/// (keys and value types); an expectation on any other key, or of the wrong type, is a LoadError.
ExpectSpec LoadExpect(const yaml_reader::Section& root, const std::string& algorithm,
                      const controllers::Summary& prototype);

}  // namespace swarm3d::scenarios
