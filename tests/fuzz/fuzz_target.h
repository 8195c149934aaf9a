// One fuzz input through the loader (and, when it loads, a few ticks of the runner): what the
// libFuzzer target and the mutation driver share. An input is scenario YAML; its lines that
// start with "#@set " are --set overrides (YAML comments, so the text itself stays YAML).
#pragma once

#include <string>
#include <string_view>

namespace swarm3d::fuzz {

enum class Outcome { kLoaded, kRefused, kRan };

/// Loads the input (and runs it for two rounds when run is set and it is small); aborts with a
/// message on anything a user must never see: an exception that is not a one-line LoadError
/// naming the file, or a run-time failure of a scenario the loader accepted.
Outcome CheckOneInput(std::string_view input, bool run);

}  // namespace swarm3d::fuzz
