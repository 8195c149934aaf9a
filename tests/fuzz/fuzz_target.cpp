#include "tests/fuzz/fuzz_target.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/loader.h"
#include "scenarios/runner.h"

namespace swarm3d::fuzz {
namespace {

constexpr char kFile[] = "fuzz.yaml";
constexpr char kSetPrefix[] = "#@set ";

[[noreturn]] void Finding(const std::string& what, std::string_view input) {
  std::fprintf(stderr, "swarm3d_fuzz: FINDING: %s\n--- input ---\n%.*s\n--- end ---\n",
               what.c_str(), static_cast<int>(std::min<size_t>(input.size(), 4000)), input.data());
  std::abort();
}

}  // namespace

Outcome CheckOneInput(std::string_view input, bool run) {
  const std::string text(input);
  std::vector<std::string> sets;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(kSetPrefix, 0) == 0) sets.push_back(line.substr(sizeof kSetPrefix - 1));
  }
  scenarios::Scenario scenario;
  try {
    scenarios::Warnings warnings;
    scenario = scenarios::LoadScenarioString(text, kFile, sets, &warnings);
    for (const std::string& w : warnings) {
      if (w.find('\n') != std::string::npos) Finding("a warning of more than one line: " + w, input);
    }
  } catch (const scenarios::LoadError& e) {
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos) Finding("an error of more than one line: " + what, input);
    if (what.rfind(kFile, 0) != 0) Finding("an error that does not name the file: " + what, input);
    if (what.size() > 1000) Finding("an error longer than 1000 bytes: " + what.substr(0, 200), input);
    return Outcome::kRefused;
  } catch (const std::exception& e) {
    Finding(std::string("an exception that is not a LoadError: ") + e.what(), input);
  }
  // a scenario the loader took must run: two rounds (or 50 ticks), no frames, small fleets only
  if (!run || scenario.world.vehicle_count > 200) return Outcome::kLoaded;
  scenario.stop.max_rounds = std::min<uint64_t>(scenario.stop.max_rounds, 2);
  scenario.stop.max_seconds = std::min(scenario.stop.max_seconds, 50 * scenario.world.dt_s);
  scenario.render.enabled = false;
  scenarios::RunOptions options;
  options.allow_frames = false;
  try {
    scenarios::RunScenario(scenario, options);
  } catch (const std::exception& e) {
    Finding(std::string("a loaded scenario failed at run time: ") + e.what(), input);
  }
  return Outcome::kRan;
}

}  // namespace swarm3d::fuzz

// the libFuzzer entry point (clang -fsanitize=fuzzer; SWARM3D_LIBFUZZER=ON)
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  swarm3d::fuzz::CheckOneInput(
      std::string_view(reinterpret_cast<const char*>(data), size), /*run=*/size % 4 == 0);
  return 0;
}
