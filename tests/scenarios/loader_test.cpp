#include "scenarios/loader.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace swarm3d::scenarios {
namespace {

using controllers::AlgorithmInfo;
using controllers::ParamKind;
using controllers::ParamSpec;

/// The LoadError message of loading text (with sets) against the registry, or "" when it loads.
std::string ErrorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    LoadScenarioString(text, "scenarios/x.yaml", sets);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

/// An algorithm with one parameter of every kind, and a context check on "gain".
std::vector<AlgorithmInfo> FakeAlgorithms() {
  AlgorithmInfo info;
  info.name = "probe";
  info.doc = "test algorithm";
  const auto spec = [](std::string key, ParamKind kind, controllers::ParamValue value,
                       double min, double max, bool min_exclusive = false) {
    ParamSpec p;
    p.key = std::move(key);
    p.kind = kind;
    p.default_value = std::move(value);
    p.min = min;
    p.max = max;
    p.min_exclusive = min_exclusive;
    return p;
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const ParamSpec flag = spec("flag", ParamKind::kBool, false, -kInf, kInf);
  const ParamSpec steps = spec("steps", ParamKind::kInt, int64_t{3}, 1, 10);
  const ParamSpec gain = spec("gain", ParamKind::kNumber, 1.0, 0, 100, true);
  ParamSpec grid = spec("grid", ParamKind::kChoice, std::string("cube"), -kInf, kInf);
  grid.choices = {"cube", "truncated_octahedron", "hexagonal_prism"};
  const ParamSpec weights =
      spec("weights", ParamKind::kNumberList, std::vector<double>{1.0}, 0, 1);
  info.params = {flag, steps, gain, grid, weights};
  info.make = [](const controllers::ParamSet& set, const controllers::RunContext& run)
      -> std::unique_ptr<controllers::Algorithm> {
    if (set.Number("gain") > 5.0) throw controllers::ParamError("gain", "too high for this run");
    if (set.Int("steps") > run.world.vehicle_count) {
      throw controllers::ParamError("steps", "exceeds the vehicle count");
    }
    return nullptr;
  };
  return {info};
}

std::string ProbeErrorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  const std::vector<AlgorithmInfo> algorithms = FakeAlgorithms();
  try {
    LoadScenarioString(text, "probe.yaml", sets, algorithms);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

TEST(Loader, AFileWithOnlyANameGetsEveryDefault) {
  Warnings warnings;
  const Scenario s = LoadScenarioString("name: empty\n", "scenarios/empty.yaml", {}, &warnings);
  EXPECT_EQ(s.name, "empty");
  EXPECT_EQ(s.world.seed, 1u);
  EXPECT_EQ(s.world.trial, 0u);
  EXPECT_DOUBLE_EQ(s.world.dt_s, 0.01);
  EXPECT_EQ(s.world.region.max, (engine::Vec3{100, 100, 100}));
  EXPECT_EQ(s.world.vehicle_count, 10u);
  EXPECT_EQ(s.world.profile.name, "quadrotor");
  EXPECT_EQ(s.world.placement.kind, engine::PlacementConfig::Kind::kUniformBox);
  // the default placement box keeps a vehicle radius off the walls
  const double r = s.world.profile.radius_m;
  EXPECT_EQ(s.world.placement.box.min, (engine::Vec3{r, r, r}));
  EXPECT_TRUE(s.world.placement.random_heading);
  EXPECT_DOUBLE_EQ(s.world.comms.range_m, 100.0);
  EXPECT_DOUBLE_EQ(s.world.sensing.range_m, 10.0);
  EXPECT_EQ(s.algorithm.name, "rendezvous");
  // every schema key of the algorithm is filled with its default
  const auto* info = controllers::FindAlgorithm("rendezvous");
  ASSERT_NE(info, nullptr);
  for (const auto& spec : info->params) {
    ASSERT_TRUE(s.algorithm.params.Has(spec.key)) << spec.key;
    EXPECT_EQ(s.algorithm.params.values().at(spec.key), spec.default_value) << spec.key;
  }
  EXPECT_EQ(s.stop.max_rounds, 1000u);
  EXPECT_TRUE(s.output.dir.empty());
  EXPECT_FALSE(s.render.enabled);
  EXPECT_TRUE(warnings.empty());
}

TEST(Loader, ReadsEverySection) {
  const Scenario s = LoadScenarioString(R"(
name: demo
seed: 42
trial: 3
dt: 0.02
region: {min: [-10, -10, 0], max: [10, 10, 20]}
vehicles:
  count: 2
  profile: fixed_wing
  v_max: 6
  placement:
    positions: [[0, 0, 5], [3, 0, 5]]
    heading: 0.5
  physical_collisions: true
comms: {range: 30, loss: 0.1, failures: {at: [{id: 1, time: 2.5}], random_rate: 0.01, random_max: 1}}
sensing: {range: 4, detect: at_vertices}
targets:
  static: {layout: clustered, count: 6, clusters: 2, spread: 1.5}
  moving: {count: 1, speed: 0.5}
  intruders: {count: 2, speed: 2}
stop: {max_rounds: 50, max_seconds: 30}
output: {dir: /tmp/demo, metrics: false}
render: {enabled: true, size: [640, 480], every_seconds: 0.5, camera: follow, links: false}
)",
                                        "demo.yaml", {});
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.world.seed, 42u);
  EXPECT_EQ(s.world.trial, 3u);
  EXPECT_EQ(s.world.region.min, (engine::Vec3{-10, -10, 0}));
  EXPECT_EQ(s.world.profile.name, "fixed_wing");
  EXPECT_DOUBLE_EQ(s.world.profile.v_max_m_s, 6.0);
  EXPECT_DOUBLE_EQ(s.world.profile.v_min_m_s, 2.0);  // from the profile
  EXPECT_EQ(s.world.placement.kind, engine::PlacementConfig::Kind::kList);
  ASSERT_EQ(s.world.placement.positions_m.size(), 2u);
  EXPECT_EQ(s.world.placement.positions_m[1], (engine::Vec3{3, 0, 5}));
  EXPECT_FALSE(s.world.placement.random_heading);
  EXPECT_DOUBLE_EQ(s.world.placement.yaw_rad, 0.5);
  EXPECT_TRUE(s.world.physical_collisions);
  ASSERT_EQ(s.world.comms.failures.at.size(), 1u);
  EXPECT_EQ(s.world.comms.failures.at[0].id.value, 1u);
  EXPECT_DOUBLE_EQ(s.world.comms.failures.at[0].time_s, 2.5);
  EXPECT_EQ(s.world.sensing.detect, engine::DetectMode::kAtVertices);
  EXPECT_EQ(s.world.targets.layout, engine::TargetsConfig::Layout::kClustered);
  EXPECT_EQ(s.world.targets.static_count, 6u);
  EXPECT_EQ(s.world.targets.intruder_count, 2u);
  EXPECT_FALSE(s.world.targets.intruders_wait);  // they enter at the start unless told
  EXPECT_EQ(s.stop.max_rounds, 50u);
  EXPECT_EQ(s.output.dir, "/tmp/demo");
  EXPECT_FALSE(s.output.metrics);
  EXPECT_TRUE(s.render.enabled);
  EXPECT_EQ(s.render.width, 640);
  EXPECT_EQ(s.render.every_rounds, 0u);  // every_seconds alone switches the round cadence off
  EXPECT_DOUBLE_EQ(s.render.every_seconds, 0.5);
  EXPECT_EQ(s.render.camera, RenderSpec::Camera::kFollow);
  EXPECT_FALSE(s.render.show_links);
}

TEST(LoaderErrors, OutOfRangeNamesFileLineAndKey) {
  EXPECT_EQ(ErrorOf("seed: 1\ncomms:\n  range: -3\n"),
            "scenarios/x.yaml:3: comms.range: must be > 0 (got -3)");
  EXPECT_EQ(ErrorOf("comms: {loss: 1.5}"),
            "scenarios/x.yaml:1: comms.loss: must be in [0, 1] (got 1.5)");
  EXPECT_EQ(ErrorOf("\n\nvehicles:\n  count: 0\n"),
            "scenarios/x.yaml:4: vehicles.count: must be in [1, 1000000] (got 0)");
}

TEST(LoaderErrors, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(ErrorOf("comms:\n  rnage: 5\n"),
            "scenarios/x.yaml:2: comms.rnage: unknown key (did you mean 'range'?)");
  EXPECT_EQ(ErrorOf("vehicle: {count: 3}"),
            "scenarios/x.yaml:1: vehicle: unknown key (did you mean 'vehicles'?)");
  EXPECT_EQ(ErrorOf("comms:\n  colour: 5\n"), "scenarios/x.yaml:2: comms.colour: unknown key");
  EXPECT_EQ(ErrorOf("algorithm:\n  name: rendezvous\n  meet_radius: 3\n"),
            "scenarios/x.yaml:3: algorithm.meet_radius: unknown key (did you mean "
            "'meet_radius_m'?)");
  EXPECT_EQ(ErrorOf("algorithm: {name: rendezvus}"),
            "scenarios/x.yaml:1: algorithm.name: unknown algorithm 'rendezvus' (did you mean "
            "'rendezvous'?); known: " +
                [] {
                  std::string names;
                  for (const auto& a : controllers::Algorithms()) {
                    names += (names.empty() ? "" : (&a == &controllers::Algorithms().back()
                                                        ? " or "
                                                        : ", ")) +
                             a.name;
                  }
                  return names;
                }());
}

TEST(LoaderErrors, ANeighbourhoodThatCannotLeaveAColumnIsRefused) {
  // the hexagonal prism's nearest shell is its vertical pair: coverage and search refuse it
  for (const char* algorithm : {"coverage", "grid_search"}) {
    const std::string error =
        ErrorOf(std::string("algorithm:\n  name: ") + algorithm +
                "\n  grid: hexagonal_prism\n  neighbourhood: nearest\n");
    EXPECT_NE(error.find("scenarios/x.yaml:4: algorithm.neighbourhood: the hexagonal_prism "
                         "grid's nearest neighbours are only the vertex above"),
              std::string::npos)
        << algorithm << ": " << error;
    EXPECT_EQ(ErrorOf(std::string("algorithm:\n  name: ") + algorithm +
                      "\n  grid: truncated_octahedron\n  neighbourhood: nearest\n"),
              "")
        << algorithm;
  }
}

TEST(LoaderErrors, WrongTypes) {
  EXPECT_EQ(ErrorOf("seed: abc"), "scenarios/x.yaml:1: seed: expected a whole number (got abc)");
  EXPECT_EQ(ErrorOf("dt: \"0.1\""), "scenarios/x.yaml:1: dt: expected a number (got \"0.1\")");
  EXPECT_EQ(ErrorOf("vehicles:\n  physical_collisions: maybe"),
            "scenarios/x.yaml:2: vehicles.physical_collisions: expected true or false (got maybe)");
  EXPECT_EQ(ErrorOf("comms: 5"), "scenarios/x.yaml:1: comms: expected a mapping of keys (got 5)");
  EXPECT_EQ(ErrorOf("vehicles: {profile: blimp}"),
            "scenarios/x.yaml:1: vehicles.profile: must be quadrotor, fixed_wing, hovering_auv "
            "or torpedo_auv (got blimp)");
  EXPECT_EQ(ErrorOf("[1, 2]"),
            "scenarios/x.yaml:1: expected a mapping of keys at the top level (got [1, 2])");
  EXPECT_EQ(ErrorOf("comms: {range: 5, range: 6}"),
            "scenarios/x.yaml:1: comms.range: duplicate key");
}

TEST(LoaderErrors, BadListLengths) {
  EXPECT_EQ(ErrorOf("region:\n  size: [100, 100]\n"),
            "scenarios/x.yaml:2: region.size: expected [x, y, z] (got [100, 100])");
  EXPECT_EQ(ErrorOf("region: {size: [10, x, 10]}"),
            "scenarios/x.yaml:1: region.size[1]: expected a number (got x)");
  EXPECT_EQ(ErrorOf("vehicles:\n  count: 3\n  placement:\n    positions: [[1, 1, 1], [2, 2, 2]]\n"),
            "scenarios/x.yaml:4: vehicles.placement.positions: has 2 entries but vehicles.count "
            "is 3");
  EXPECT_EQ(ErrorOf("render: {size: [640]}"),
            "scenarios/x.yaml:1: render.size: expected a list of 2 numbers (got [640])");
}

TEST(LoaderErrors, MissingKeyPointsAtItsParent) {
  EXPECT_EQ(ErrorOf("vehicles:\n  count: 2\n  placement:\n    kind: list\n"),
            "scenarios/x.yaml:3: vehicles.placement.positions: missing (kind: list needs "
            "positions)");
  EXPECT_EQ(ErrorOf("comms:\n  failures:\n    at:\n      - {id: 1}\n"),
            "scenarios/x.yaml:4: comms.failures.at[0].time: missing");
  EXPECT_EQ(ErrorOf("region:\n  min: [0, 0, 0]\n"),
            "scenarios/x.yaml:1: region.max: missing (region needs both min and max)");
}

TEST(LoaderErrors, CrossChecks) {
  EXPECT_EQ(ErrorOf("vehicles: {count: 3}\ncomms: {failures: {at: [{id: 3, time: 1}]}}"),
            "scenarios/x.yaml:2: comms.failures.at[0].id: must be in [0, 2] (got 3)");
  EXPECT_EQ(ErrorOf("vehicles: {profile: fixed_wing, v_max: 1}"),
            "scenarios/x.yaml:1: vehicles.v_max: v_min must be <= v_max (v_min 2, v_max 1)");
  EXPECT_EQ(ErrorOf("vehicles:\n  placement:\n    positions:\n      - [1, 1, 1]\n      - [1, 1, 200]\n"),
            "scenarios/x.yaml:5: vehicles.placement.positions[1]: must be inside the region, a "
            "radius from the walls");
  EXPECT_EQ(ErrorOf("region: {min: [0, 0, 0], max: [10, 10, 0]}"),
            "scenarios/x.yaml:1: region.max: must exceed region.min on every axis (got [10, 10, 0])");
  EXPECT_EQ(ErrorOf("vehicles:\n  placement: {box: {min: [0, 0, 0], max: [50, 50, 150]}}"),
            "scenarios/x.yaml:2: vehicles.placement.box.max: the placement box must lie inside "
            "the region");
  EXPECT_EQ(ErrorOf("render: {every_rounds: 2, every_seconds: 1}"),
            "scenarios/x.yaml:1: render.every_seconds: set only one of every_rounds and "
            "every_seconds");
  // intruders that wait for full coverage wait for nothing in a search
  EXPECT_EQ(ErrorOf("algorithm: {name: grid_search}\ntargets:\n  intruders: {count: 1, enter: "
                    "after_coverage}\n"),
            "scenarios/x.yaml:3: targets.intruders.enter: after_coverage needs a coverage or "
            "shape algorithm (this one is grid_search)");
  EXPECT_EQ(ErrorOf("targets: {intruders: {count: 1, enter: later}}"),
            "scenarios/x.yaml:1: targets.intruders.enter: must be at_start or after_coverage "
            "(got later)");
  EXPECT_EQ(ErrorOf("name: ../escape"),
            "scenarios/x.yaml:1: name: must be letters, digits, '_', '-' or '.' (it names the "
            "output folder) (got ../escape)");
}

TEST(Loader, VehiclesArePhysicalAndAvoidByDefault) {
  const Scenario s = LoadScenarioString("name: x\n", "scenarios/x.yaml", {});
  EXPECT_TRUE(s.world.physical_collisions);
  EXPECT_TRUE(s.world.avoidance.enabled);
  EXPECT_DOUBLE_EQ(s.world.avoidance.separation_margin_m, 0.3);
  // a quadrotor's safety distance 2·0.3 + 0.3 is the default spacing of a uniform placement,
  // and the proximity range is derived from the profile
  EXPECT_DOUBLE_EQ(s.world.placement.min_spacing_m, 0.9);
  EXPECT_DOUBLE_EQ(s.world.sensing.proximity_range_m,
                   engine::DefaultProximityRange(s.world.profile, 0.3));
  const Scenario off = LoadScenarioString(
      "guidance: {avoidance: false, separation_margin: 0.5, time_horizon: 2}\n"
      "sensing: {proximity_range: 20, proximity_noise: 0.1}\n",
      "scenarios/x.yaml", {});
  EXPECT_FALSE(off.world.avoidance.enabled);
  EXPECT_DOUBLE_EQ(off.world.avoidance.separation_margin_m, 0.5);
  EXPECT_DOUBLE_EQ(off.world.avoidance.time_horizon_s, 2.0);
  EXPECT_DOUBLE_EQ(off.world.sensing.proximity_range_m, 20.0);
  EXPECT_DOUBLE_EQ(off.world.sensing.proximity_noise_m, 0.1);
}

TEST(LoaderErrors, PhysicallyImpossibleSpacingIsRefused) {
  EXPECT_EQ(ErrorOf("vehicles:\n  placement: {min_spacing: 0.5}\n"),
            "scenarios/x.yaml:2: vehicles.placement.min_spacing: must be at least the safety "
            "distance 2·radius + guidance.separation_margin = 0.9 m (got 0.5)");
  EXPECT_EQ(ErrorOf("vehicles:\n  placement:\n    positions: [[1, 1, 1], [1.5, 1, 1]]\n"),
            "scenarios/x.yaml:3: vehicles.placement.positions: vehicles 0 and 1 start 0.5 m "
            "apart, closer than the safety distance 2·radius + guidance.separation_margin = 0.9 m");
  EXPECT_EQ(ErrorOf("sensing: {proximity_range: 0.5}"),
            "scenarios/x.yaml:1: sensing.proximity_range: must be at least the safety distance "
            "2·radius + guidance.separation_margin = 0.9 m (got 0.5)");
  EXPECT_EQ(ErrorOf("vehicles:\n  placement: {min_spacing: 4, connected_within: 3}\n"),
            "scenarios/x.yaml:2: vehicles.placement.connected_within: must be at least "
            "min_spacing = 4 m (got 3)");
  EXPECT_EQ(ErrorOf("vehicles:\n  placement:\n    positions: [[1, 1, 1]]\n"
                    "    connected_within: 5\n"),
            "scenarios/x.yaml:4: vehicles.placement.connected_within: only used with kind: "
            "uniform");
  // a grid whose vertices are closer than two vehicles can be: R_s = 0.5 m gives 0.58 m cubes
  EXPECT_NE(ErrorOf("sensing: {range: 0.5}\nalgorithm: {name: coverage, grid: cube}\n"), "");
  EXPECT_NE(ErrorOf("sensing: {range: 0.5}\nalgorithm: {name: coverage, grid: cube}\n").find(
                "algorithm.grid: the grid's vertices"),
            std::string::npos);
  // formation slots 0.5 m apart
  EXPECT_NE(ErrorOf("vehicles: {count: 3, profile: fixed_wing, placement: {min_spacing: 5}}\n"
                    "region: {size: [200, 200, 200]}\n"
                    "algorithm: {name: formation, configuration: edge, spacing_m: 0.5}\n")
                .find("algorithm.spacing_m: the formation's closest slots are 0.5 m apart"),
            std::string::npos);
}

TEST(LoaderErrors, TicksFinerThanAMicrosecondAreRefused) {
  EXPECT_EQ(ErrorOf("dt: 1e-17\n"), "scenarios/x.yaml:1: dt: must be in [1e-06, 1] (got 1e-17)");
}

TEST(LoaderErrors, YamlSyntaxErrorHasItsLine) {
  const std::string e = ErrorOf("seed: 1\ncomms: {range: [1, 2\n");
  EXPECT_EQ(e.rfind("scenarios/x.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

// found by tests/fuzz: yaml-cpp 0.7's LoadAll loops for ever, allocating, on a stray ','
TEST(LoaderErrors, AStrayCommaIsASyntaxErrorNotAHang) {
  EXPECT_EQ(ErrorOf(","),
            "scenarios/x.yaml:1: YAML syntax error: a value cannot start with this character");
  EXPECT_NE(ErrorOf("name: a\n,\n").find("YAML syntax error"), std::string::npos);
}

// a --set through a YAML alias changed every copy of the value (issue 13)
TEST(LoaderErrors, SetsChangeOneCopyOfAnAliasedValueOrAreRefused) {
  const std::string text =
      "region: {min: &corner [0, 0, 0], max: [100, 100, 100]}\n"
      "vehicles: {count: 2, placement: {box: {min: *corner, max: [50, 50, 50]}}}\n";
  const Scenario s = LoadScenarioString(text, "x.yaml", {"region.min=[-10, -10, -10]"});
  EXPECT_EQ(s.world.region.min.x, -10.0);
  EXPECT_EQ(s.world.placement.box.min.x, 0.0);  // the alias keeps the anchor's value
  // a whole aliased section cannot be changed in one place
  const std::string two = "targets:\n  moving: &t {count: 1, speed: 2}\n  intruders: *t\n";
  EXPECT_EQ(ErrorOf(two), "");
  EXPECT_EQ(ErrorOf(two, {"targets.moving.count=3"}),
            "scenarios/x.yaml:2: targets.moving: shared through a YAML alias, so --set "
            "targets.moving.count would change every copy; write the section out");
}

// the whole file is read, or it is refused (issue 13)
TEST(LoaderErrors, EmptyAndCommentOnlyFilesAreRefused) {
  const std::string none =
      "scenarios/x.yaml:1: holds no scenario (the file is empty or only comments); write at "
      "least its name, e.g. name: my_run";
  EXPECT_EQ(ErrorOf(""), none);
  EXPECT_EQ(ErrorOf("# just a comment\n\n"), none);
  EXPECT_EQ(ErrorOf("", {"vehicles.count=3"}), none);
}

TEST(LoaderErrors, ASecondDocumentIsRefusedAtItsLine) {
  const std::string second = ": a second YAML document (after --- or ...); a scenario file holds one";
  EXPECT_EQ(ErrorOf("name: a\n---\nname: b\n"), "scenarios/x.yaml:2" + second);  // the ---
  EXPECT_EQ(ErrorOf("name: a\n...\nvehicles: {count: 3}\n"), "scenarios/x.yaml:3" + second);
  EXPECT_EQ(ErrorOf("---\nname: a\n...\n"), "");  // one document, marked
}

TEST(LoaderErrors, TagsAreRefusedInTheFileAndInSets) {
  EXPECT_EQ(ErrorOf("vehicles:\n  count: !!str 10\n"),
            "scenarios/x.yaml:2: vehicles.count: YAML tags are not read (got !!str); write the "
            "value alone");
  EXPECT_EQ(ErrorOf("comms: !mine {range: 3}\n"),
            "scenarios/x.yaml:1: comms: YAML tags are not read (got !mine); write the value alone");
  EXPECT_EQ(ErrorOf("name: x\n", {"seed=!!int 3"}),
            "scenarios/x.yaml:<--set>: seed: YAML tags are not read (got !!int); write the value "
            "alone");
  EXPECT_EQ(ErrorOf("name: \"quoted\"\n"), "");  // a quoted scalar is no tag
}

TEST(LoaderErrors, AKeyWithNoValueIsReportedAtTheKey) {
  EXPECT_EQ(ErrorOf("comms:\n  range:\n  loss: 0\n"),
            "scenarios/x.yaml:2: comms.range: needs a value (got nothing)");
  EXPECT_EQ(ErrorOf("name:\nseed: 3\n"), "scenarios/x.yaml:1: name: needs a value (got nothing)");
}

TEST(LoaderErrors, ValuesInErrorsAreEscapedAndCut) {
  const std::string e = ErrorOf("comms:\n  range: \"" + std::string(5000, 'x') + "\\n\\x1b[31m\"\n");
  EXPECT_LT(e.size(), 200u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_EQ(e.find('\x1b'), std::string::npos);
  EXPECT_NE(e.find("…"), std::string::npos) << e;
  const std::string ctl = ErrorOf("comms:\n  range: \"a\\nb\\x1bc\"\n");
  EXPECT_NE(ctl.find("(got \"a\\nb\\x1bc\")"), std::string::npos) << ctl;
  // found by tests/fuzz: an unknown algorithm's name and a --set's key and value were raw
  const std::string name = ErrorOf("algorithm: {name: \"a\\nb\"}\n");
  EXPECT_NE(name.find("unknown algorithm 'a\\nb'"), std::string::npos) << name;
  EXPECT_EQ(ErrorOf("name: a\n", {"seed=[\n"}).find('\n'), std::string::npos);
  // ... and so was a key of an expect: entry (every key path is escaped now)
  const std::string expect_key =
      ErrorOf("expect:\n  min_separation_m: {\"mi\\nk\": 1}\n");
  EXPECT_NE(expect_key.find("expect.min_separation_m.mi\\nk: unknown key"), std::string::npos)
      << expect_key;
  // a huge unknown key is cut too, and costs no edit distance
  const std::string key = ErrorOf(std::string(1000, 'k') + ": 1\n");
  EXPECT_LT(key.size(), 200u);
  EXPECT_NE(key.find("unknown key"), std::string::npos) << key;
}

TEST(LoaderErrors, DeepNestingIsRefused) {
  std::string deep = "comms: ";
  for (int i = 0; i < 40; ++i) deep += "[";
  for (int i = 0; i < 40; ++i) deep += "]";
  EXPECT_NE(ErrorOf(deep + "\n").find("nested too deeply"), std::string::npos);
  EXPECT_NE(ErrorOf("comms: [[[[[[\n").find("YAML syntax error: "), std::string::npos);
}

TEST(LoaderErrors, OnlyRegularFilesOfSaneSizeAreRead) {
  const std::string dir = ::testing::TempDir() + "swarm3d_loader_files_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string fifo = dir + "/fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto error = [](const std::string& path) {
    try {
      LoadScenarioFile(path, {});
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // these would block or read forever if opened
  EXPECT_EQ(error(fifo), fifo + ": not a regular file (a scenario is a YAML file)");
  EXPECT_EQ(error("/dev/zero"), "/dev/zero: not a regular file (a scenario is a YAML file)");
  EXPECT_EQ(error(dir + "/missing.yaml"), dir + "/missing.yaml: no such file");
  const std::string big = dir + "/big.yaml";
  std::ofstream(big) << "name: big\n";
  std::filesystem::resize_file(big, (16u << 20) + 1);  // sparse: no 16 MiB written
  EXPECT_EQ(error(big), big + ": larger than 16 MiB; not a scenario file");
  std::filesystem::remove_all(dir);
}

TEST(LoaderSet, OverridesApplyBeforeValidation) {
  const Scenario s = LoadScenarioString(
      "comms:\n  range: 10\nvehicles: {count: 4}\n", "x.yaml",
      {"comms.range=42", "vehicles.profile=hovering_auv", "region.size=[50, 60, 70]",
       "targets.static.count=3", "algorithm.meet_radius_m=2", "seed=99"});
  EXPECT_DOUBLE_EQ(s.world.comms.range_m, 42.0);
  EXPECT_EQ(s.world.profile.name, "hovering_auv");
  EXPECT_EQ(s.world.vehicle_count, 4u);
  EXPECT_EQ(s.world.region.max, (engine::Vec3{50, 60, 70}));
  EXPECT_EQ(s.world.targets.static_count, 3u);
  EXPECT_DOUBLE_EQ(s.algorithm.params.Number("meet_radius_m"), 2.0);
  EXPECT_EQ(s.world.seed, 99u);
}

TEST(LoaderSet, ErrorsNameTheSetKey) {
  EXPECT_EQ(ErrorOf("comms: {range: 10}", {"comms.range=-1"}),
            "scenarios/x.yaml:<--set>: comms.range: must be > 0 (got -1)");
  EXPECT_EQ(ErrorOf("name: x\n", {"comms.rnage=1"}),
            "scenarios/x.yaml:<--set>: comms.rnage: unknown key (did you mean 'range'?)");
  EXPECT_EQ(ErrorOf("name: x\n", {"comms.range"}),
            "scenarios/x.yaml:<--set>: --set comms.range: expected key.path=value");
  EXPECT_EQ(ErrorOf("seed: 3", {"seed.value=1"}),
            "scenarios/x.yaml:<--set>: seed.value: seed is not a section (got 3)");
  EXPECT_EQ(ErrorOf("name: x\n", {"region.size=[1, 2"}).rfind("scenarios/x.yaml:<--set>: region.size: "
                                                     "cannot read value '[1, 2'",
                                                     0),
            0u);
  EXPECT_EQ(ErrorOf("name: x\n", {"vehicles.placement.box.min=[0, 0, 0]"}),
            "scenarios/x.yaml:<--set>: vehicles.placement.box.max: missing");
  // a key of the file still points at its own line when a --set changed a sibling
  EXPECT_EQ(ErrorOf("comms:\n  loss: 2\n", {"comms.range=5"}),
            "scenarios/x.yaml:2: comms.loss: must be in [0, 1] (got 2)");
}

TEST(LoaderParams, EveryKindIsValidatedAgainstTheSchema) {
  const std::string head = "vehicles: {count: 4}\nalgorithm:\n  name: probe\n";
  EXPECT_EQ(ProbeErrorOf(head + "  steps: 2.5\n"),
            "probe.yaml:4: algorithm.steps: expected a whole number (got 2.5)");
  EXPECT_EQ(ProbeErrorOf(head + "  steps: 11\n"),
            "probe.yaml:4: algorithm.steps: must be in [1, 10] (got 11)");
  EXPECT_EQ(ProbeErrorOf(head + "  gain: 0\n"),
            "probe.yaml:4: algorithm.gain: must be in (0, 100] (got 0)");
  EXPECT_EQ(ProbeErrorOf(head + "  flag: 1\n"),
            "probe.yaml:4: algorithm.flag: expected true or false (got 1)");
  EXPECT_EQ(ProbeErrorOf(head + "  grid: cubic\n"),
            "probe.yaml:4: algorithm.grid: must be cube, truncated_octahedron or hexagonal_prism "
            "(got cubic) (did you mean 'cube'?)");
  EXPECT_EQ(ProbeErrorOf(head + "  weights: [0.5, x]\n"),
            "probe.yaml:4: algorithm.weights[1]: expected a number (got x)");
  EXPECT_EQ(ProbeErrorOf(head + "  weights: [0.5, 2]\n"),
            "probe.yaml:4: algorithm.weights[1]: must be in [0, 1] (got 2)");
  EXPECT_EQ(ProbeErrorOf(head + "  weights: 0.5\n"),
            "probe.yaml:4: algorithm.weights: expected a list of numbers (got 0.5)");
}

TEST(LoaderParams, ContextErrorsFromTheFactoryMapToTheKeyLine) {
  const std::string head = "vehicles: {count: 4}\nalgorithm:\n  name: probe\n";
  EXPECT_EQ(ProbeErrorOf(head + "  flag: true\n  gain: 7\n"),
            "probe.yaml:5: algorithm.gain: too high for this run");
  // a default that is wrong in context points at the algorithm section
  EXPECT_EQ(ProbeErrorOf("vehicles: {count: 2}\nalgorithm:\n  name: probe\n"),
            "probe.yaml:2: algorithm.steps: exceeds the vehicle count");
  EXPECT_EQ(ProbeErrorOf(head, {"algorithm.gain=9"}),
            "probe.yaml:<--set>: algorithm.gain: too high for this run");
}

TEST(LoaderParams, DefaultsFillAndValuesKeepTheirKinds) {
  const std::vector<AlgorithmInfo> algorithms = FakeAlgorithms();
  const Scenario s = LoadScenarioString(
      "vehicles: {count: 5}\nalgorithm: {name: probe, steps: 4, weights: [0.25, 1]}", "p.yaml",
      {}, algorithms);
  EXPECT_EQ(s.algorithm.params.Int("steps"), 4);
  EXPECT_EQ(s.algorithm.params.List("weights"), (std::vector<double>{0.25, 1}));
  EXPECT_DOUBLE_EQ(s.algorithm.params.Number("gain"), 1.0);
  EXPECT_EQ(s.algorithm.params.Choice("grid"), "cube");
  EXPECT_FALSE(s.algorithm.params.Bool("flag"));
}

TEST(LoaderWarnings, GoToTheSinkWithTheFileName) {
  Warnings warnings;
  LoadScenarioString("comms: {loss: 1, range: 200}", "w.yaml", {}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("w.yaml: warning: comms.loss:", 0), 0u) << warnings[0];

  warnings.clear();
  LoadScenarioString("targets: {static: {layout: clustered, count: 2, clusters: 3}}", "w.yaml", {},
                     &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "w.yaml: warning: targets.static.clusters: more clusters (3) than targets (2)");
}

TEST(LoaderFile, MissingFileAndTheShippedScenario) {
  try {
    LoadScenarioFile("no/such/file.yaml", {});
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), "no/such/file.yaml: no such file");
  }
  EXPECT_THROW(LoadScenarioFile("/tmp", {}), LoadError);
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  Warnings warnings;
  const Scenario s =
      LoadScenarioFile(std::string(root) + "/scenarios/rendezvous.yaml", {}, &warnings);
  EXPECT_EQ(s.name, "rendezvous");
  EXPECT_EQ(s.algorithm.name, "rendezvous");
  EXPECT_EQ(s.source_path, std::string(root) + "/scenarios/rendezvous.yaml");
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

}  // namespace
}  // namespace swarm3d::scenarios
