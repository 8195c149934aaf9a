// Loads a scenario YAML file into validated scenarios::Scenario structs (the only yaml-cpp user).
// Every mistake is a LoadError of one line: "scenarios/x.yaml:12: comms.range: must be > 0 (got -3)".
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/registry.h"
#include "scenarios/scenario.h"

namespace swarm3d::scenarios {

/// A scenario that cannot be loaded; what() is "FILE:LINE: KEY: message" on one line
/// (LINE is "<--set>" when the offending value came from a --set override).
struct LoadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Non-fatal remarks about a scenario, as "FILE: warning: ..." lines.
using Warnings = std::vector<std::string>;

/// Reads and validates a scenario file; sets are "key.path=value" overrides applied before
/// validation. Warnings go to `warnings`, or to stderr when it is null.
Scenario LoadScenarioFile(const std::string& path, const std::vector<std::string>& sets,
                          Warnings* warnings = nullptr);
/// The same from YAML text; display_name stands for the file in messages.
Scenario LoadScenarioString(const std::string& text, const std::string& display_name,
                            const std::vector<std::string>& sets, Warnings* warnings = nullptr);
/// The same against an explicit algorithm list instead of the registry (for tests and tools).
Scenario LoadScenarioString(const std::string& text, const std::string& display_name,
                            const std::vector<std::string>& sets,
                            std::span<const controllers::AlgorithmInfo> algorithms,
                            Warnings* warnings = nullptr);

/// The scenario file's YAML with the overrides applied (comments dropped), after checking that it
/// loads; for writing a tuned scenario. Throws LoadError like LoadScenarioFile.
std::string ScenarioYamlWithSets(const std::string& path, const std::vector<std::string>& sets);

}  // namespace swarm3d::scenarios
