// Scenario file schema. SI units (m, s, kg, rad) unless a key says otherwise; every key optional
// unless marked "required". Unknown keys are errors.
//
//   key                                   type / range                 default
//   name                                  [A-Za-z0-9_.-]+              the file's stem
//   seed                                  integer in [0, 2^63)         1
//   trial                                 integer >= 0                 0
//   dt                                    number in [1e-6, 1] s        0.01
//   region.size                           [x, y, z], each > 0          [100, 100, 100] (min = 0)
//   region.min, region.max                [x, y, z], max > min         (instead of size)
//   wall_thickness                        number > 0 m                 1
//   vehicles.count                        integer in [1, 1000000]      10 (or the list length)
//   vehicles.profile                      quadrotor | fixed_wing | hovering_auv | torpedo_auv
//                                                                      quadrotor
//   vehicles.radius, .mass                number > 0 (m, kg)           the profile's
//   vehicles.v_min                        number >= 0 m/s, <= v_max    the profile's
//   vehicles.v_max, .a_max                number > 0 (m/s, m/s²)       the profile's
//   vehicles.q_max, .r_max, .u_max        number > 0 rad/s             the profile's
//   vehicles.pitch_limit                  number in (0, π/2] rad       the profile's
//   vehicles.physical_collisions          bool                         true
//   vehicles.placement.kind               uniform | list               list when positions given
//   vehicles.placement.box.min, .max      [x, y, z] inside the region  the region less a radius
//   vehicles.placement.positions          [[x, y, z], ...], count long (kind list)
//   vehicles.placement.min_spacing        number >= the safety distance 2·radius + separation_margin
//                                                                      the safety distance
//   vehicles.placement.connected_within   number >= min_spacing m: each (none)
//                                         vehicle starts this near an earlier one
//   vehicles.placement.heading            random | yaw in rad          random
//   comms.range                           number > 0 m (R_c)           100
//   comms.loss                            number in [0, 1]             0
//   comms.failures.at                     [{id, time}, ...]; id < count, time >= 0 s
//   comms.failures.random_rate            number >= 0 per s            0
//   comms.failures.random_max             integer in [0, count]        0
//   sensing.range                         number > 0 m (R_s)           10
//   sensing.detect                        along_path | at_vertices     along_path
//   sensing.proximity_range               number > 0 m, >= the safety distance
//                                                                      2·v_max·τ + safety distance
//   sensing.proximity_noise               number >= 0 (σ, m and m/s)   0
//   guidance.avoidance                    bool (onboard collision avoidance)   true
//   guidance.separation_margin            number >= 0 m (gap kept between surfaces)   0.3
//   guidance.time_horizon                 number > 0 s (ORCA's τ)      per profile (AvoidanceHorizon)
//   targets.static.count                  integer >= 0                 0 (or the list length)
//   targets.static.layout                 uniform | clustered | list   list when positions given
//   targets.static.clusters               integer >= 1                 1
//   targets.static.spread                 number >= 0 m (sd)           5
//   targets.static.positions              [[x, y, z], ...] inside the region
//   targets.moving.count                  integer >= 0                 0
//   targets.moving.speed                  number > 0 m/s               1
//   targets.moving.step_mean, .step_sd    number > 0 / >= 0 m          10 / 3
//   targets.intruders.count, .speed       integer >= 0 / number > 0    0 / 1
//   targets.intruders.enter               at_start | after_coverage    at_start
//                                         (after_coverage: coverage and shape only)
//   algorithm.name                        a registered algorithm       rendezvous
//   algorithm.<param>                     per the algorithm's schema (`swarm3d algorithms`)
//   stop.max_rounds                       integer >= 1                 1000
//   stop.max_seconds                      number > 0 simulated s       600
//   stop.no_progress_s                    number >= 0 simulated s      1800 (0: never; stops a
//                                         run whose Algorithm::Progress has not grown so long)
//   limits.vehicle_ticks                  number >= 0 (0: none)        1e10 vehicles × max_seconds/dt
//   limits.grid_vertices                  integer >= 1                 1e6 (a grid algorithm's grid)
//   output.dir                            folder                       out/<name>/
//   output.metrics                        bool (write metrics.csv)     true
//   render.enabled                        bool                         false
//   render.size                           [w, h] pixels in [16, 8192]  [1280, 720]
//   render.every_rounds                   integer >= 0 (0: by time)    1
//   render.every_seconds                  number >= 0 s (0: by round)  0; setting it alone
//                                                                      switches every_rounds off
//   render.camera                         fixed | orbit | follow       orbit (formation: follow)
//   render.orbit_speed                    number, deg per sim second   2
//   render.sensing, .links, .grid, .trails, .video   bool     true, true, true, true, false
//   render.trail_length                   integer in [1, 100000]       60
//   render.plot                           bool (metrics.png, gnuplot)  false
//   render.contact_sheet                  bool (frames.png; implies    false
//                                         render.enabled)
//   expect.*                              what `swarm3d check` requires of the runs (expect_schema.cpp)
#include "scenarios/loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <system_error>

#include "engine/vehicle_profile.h"
#include "scenarios/cli.h"
#include "scenarios/expect_schema.h"
#include "scenarios/load_world.h"
#include "scenarios/validate.h"
#include "scenarios/runner.h"
#include "scenarios/yaml_section.h"

namespace swarm3d::scenarios {
namespace {

using engine::Vec3;
using namespace yaml_reader;  // the checked reader: Section, Range, the conversions

// --set: parse "a.b.c=value" and graft the value into the tree before validation

/// How often node occurs in the tree below root: more than once when a YAML alias (*name)
/// shares it, and then changing it would change every copy.
int Occurrences(const YAML::Node& root, const YAML::Node& node, int depth = 0) {
  if (root.is(node)) return 1;  // an alias of itself is not followed into
  if (depth > 64) return 0;     // deeper than a scenario may nest (refused after the sets)
  int count = 0;
  if (root.IsMap()) {
    for (const auto& pair : root) count += Occurrences(pair.second, node, depth + 1);
  } else if (root.IsSequence()) {
    for (const auto& item : root) count += Occurrences(item, node, depth + 1);
  }
  return count;
}

void ApplySet(const Context& ctx, YAML::Node& root, const std::string& text,
              std::vector<std::string>& set_paths) {
  SetOverride set;
  try {
    set = ParseSet(text);
  } catch (const UsageError& e) {
    throw LoadError(ctx.file + ":" + kSetLine + ": " + Printable(e.what(), 200));
  }
  YAML::Node value;
  try {
    value = YAML::Load(set.value);
  } catch (const YAML::Exception& e) {
    throw LoadError(ctx.file + ":" + kSetLine + ": " + Printable(set.key) + ": cannot read value '" +
                    Printable(set.value) + "': " + Printable(e.msg, 120));
  }
  std::vector<std::string> segments;
  std::stringstream keys(set.key);
  for (std::string segment; std::getline(keys, segment, '.');) segments.push_back(segment);

  YAML::Node cursor = root;
  std::string path;
  for (size_t i = 0; i + 1 < segments.size(); ++i) {
    path += (i ? "." : "") + segments[i];
    YAML::Node child = cursor[segments[i]];
    if (!child.IsDefined() || child.IsNull()) {
      child = YAML::Node(YAML::NodeType::Map);
    } else if (!child.IsMap()) {
      throw LoadError(ctx.file + ":" + kSetLine + ": " + Printable(set.key) + ": " +
                      Printable(path) + " is not a section" + Got(child));
    } else if (Occurrences(root, child) > 1) {
      throw LoadError(ctx.file + ":" + std::to_string(child.Mark().line + 1) + ": " +
                      Printable(path) + ": shared through a YAML alias, so --set " +
                      Printable(set.key) + " would change every copy; write the section out");
    }
    cursor.reset(child);
  }
  // a fresh node, not an assignment into the old one: that may be shared by an alias
  cursor.remove(segments.back());
  cursor[segments.back()] = value;
  set_paths.push_back(set.key);
}

// sections of the schema, in file order (the world's are in load_world.cpp)

/// One parameter value from YAML, checked against its spec.
controllers::ParamValue LoadParam(const Section& s, const controllers::ParamSpec& spec) {
  using controllers::ParamKind;
  const YAML::Node node = s.Value(spec.key);
  const std::string path = s.PathOf(spec.key);
  const Range range{spec.min, spec.max, spec.min_exclusive, spec.max_exclusive};
  switch (spec.kind) {
    case ParamKind::kBool:
      return ToBool(s.ctx(), node, path);
    case ParamKind::kInt: {
      const int64_t v = ToInt(s.ctx(), node, path);
      CheckRange(s.ctx(), node, path, static_cast<double>(v), range);
      return v;
    }
    case ParamKind::kNumber: {
      const double v = ToNumber(s.ctx(), node, path);
      CheckRange(s.ctx(), node, path, v, range);
      return v;
    }
    case ParamKind::kChoice:
      return s.Choice(spec.key, "", spec.choices);
    case ParamKind::kNumberList: {
      const std::vector<double> v = ToNumberList(s.ctx(), node, path);
      for (size_t i = 0; i < v.size(); ++i) {
        CheckRange(s.ctx(), node[i], path + "[" + std::to_string(i) + "]", v[i], range);
      }
      return v;
    }
  }
  return spec.default_value;
}

/// Fails at a key an algorithm named: a scenario key when it has a dot ("sensing.range"), else
/// one of its parameters.
[[noreturn]] void FailAtParam(const Section& params, const YAML::Node& doc, const std::string& key,
                              const std::string& message) {
  if (key.find('.') != std::string::npos) FailAtPath(params.ctx(), doc, key, message);
  params.Fail(key, message);
}

void LoadAlgorithm(const Section& root, const YAML::Node& doc,
                   std::span<const controllers::AlgorithmInfo> algorithms, Scenario& scenario) {
  const Context& ctx = root.ctx();
  // the name decides which keys are allowed, so read it before the section
  const YAML::Node node = root.Value("algorithm");
  const YAML::Node name_node = node.IsMap() ? node["name"] : YAML::Node(YAML::NodeType::Undefined);
  std::string name = scenario.algorithm.name;
  if (name_node.IsDefined()) name = ToString(ctx, name_node, "algorithm.name");
  const controllers::AlgorithmInfo* info = nullptr;
  std::vector<std::string> names;
  for (const auto& a : algorithms) {
    names.push_back(a.name);
    if (a.name == name) info = &a;
  }
  if (info == nullptr) {
    const YAML::Mark mark = name_node.IsDefined() ? name_node.Mark() : root.MarkOf("algorithm");
    ctx.Fail(mark, "algorithm.name",
             "unknown algorithm '" + Printable(name) + "'" + DidYouMean(name, names) +
                 (names.empty() ? "" : "; known: " + JoinChoices(names)));
  }
  std::vector<std::string> allowed{"name"};
  for (const auto& spec : info->params) allowed.push_back(spec.key);
  const Section s = root.Child("algorithm", allowed);

  scenario.algorithm.name = name;
  if (scenario.world.targets.intruders_wait && name != "coverage" && name != "shape") {
    FailAtPath(ctx, doc, "targets.intruders.enter",
               "after_coverage needs a coverage or shape algorithm (this one is " + name + ")");
  }
  scenario.algorithm.params = controllers::DefaultParams(info->params);
  for (const auto& spec : info->params) {
    if (s.Has(spec.key)) scenario.algorithm.params.Set(spec.key, LoadParam(s, spec));
  }

  // build it once, so parameters wrong in context (e.g. against R_s) surface now, and say once
  // what is legal but doubtful
  const controllers::RunContext run = RunContextOf(scenario);
  try {
    // a fresh algorithm's summary has every key a run's will have
    const std::unique_ptr<controllers::Algorithm> algorithm =
        info->make(scenario.algorithm.params, run);
    scenario.summary_prototype = CommonSummaryPrototype();
    if (algorithm != nullptr) {
      for (auto& entry : algorithm->Summarize()) scenario.summary_prototype.push_back(entry);
    }
    if (info->remarks) {
      for (const controllers::ParamWarning& w : info->remarks(scenario.algorithm.params, run)) {
        const bool scenario_key = w.key.find('.') != std::string::npos;
        ctx.Warn((scenario_key ? w.key : s.PathOf(w.key)) + ": " + w.message);
      }
    }
  } catch (const controllers::ParamError& e) {
    FailAtParam(s, doc, e.key, e.what());
  } catch (const std::exception& e) {
    ctx.Fail(root.MarkOf("algorithm"), "algorithm", e.what());
  }
}

// the camera's default: a formation flies off across a region it is a speck in, so its frames
// follow it; everything else is framed by the region
void LoadRender(const Section& root, const std::string& algorithm, RenderSpec& render) {
  const Section s = root.Child(
      "render", {"enabled", "size", "every_rounds", "every_seconds", "camera", "orbit_speed",
                 "sensing", "links", "grid", "trails", "trail_length", "video", "plot",
                 "contact_sheet"});
  render.enabled = s.Bool("enabled", render.enabled);
  if (s.Has("size")) {
    const std::vector<double> size = ToNumberList(s.ctx(), s.Value("size"), s.PathOf("size"), 2);
    for (int i = 0; i < 2; ++i) {
      if (size[i] != std::floor(size[i]) || size[i] < 16 || size[i] > 8192) {
        s.Fail("size", "each side must be a whole number of pixels in [16, 8192]" +
                           Got(s.Value("size")[i]));
      }
    }
    render.width = static_cast<int>(size[0]);
    render.height = static_cast<int>(size[1]);
  }
  // setting only every_seconds switches the round cadence off
  render.every_seconds = s.Number("every_seconds", render.every_seconds, NonNegative());
  const uint64_t rounds_default = s.Has("every_seconds") && render.every_seconds > 0 ? 0 : 1;
  render.every_rounds = s.Count("every_rounds", rounds_default);
  if (render.every_rounds > 0 && render.every_seconds > 0) {
    s.Fail("every_seconds", "set only one of every_rounds and every_seconds");
  }
  if (render.every_rounds == 0 && render.every_seconds == 0) {
    s.Fail("every_rounds", "one of every_rounds and every_seconds must be > 0");
  }
  const std::string camera = s.Choice("camera", algorithm == "formation" ? "follow" : "orbit",
                                      {"fixed", "orbit", "follow"});
  render.camera = camera == "fixed"   ? RenderSpec::Camera::kFixed
                  : camera == "orbit" ? RenderSpec::Camera::kOrbit
                                      : RenderSpec::Camera::kFollow;
  render.orbit_deg_per_s = s.Number("orbit_speed", render.orbit_deg_per_s);
  render.show_sensing = s.Bool("sensing", render.show_sensing);
  render.show_links = s.Bool("links", render.show_links);
  render.show_grid = s.Bool("grid", render.show_grid);
  render.show_trails = s.Bool("trails", render.show_trails);
  render.trail_length = static_cast<int>(s.Count("trail_length", 60, 1, 100000));
  render.video = s.Bool("video", render.video);
  render.plot = s.Bool("plot", render.plot);
  // a contact sheet is made of the frames, so asking for one turns them on
  render.contact_sheet = s.Bool("contact_sheet", render.contact_sheet);
  if (render.contact_sheet) render.enabled = true;
}

bool IsSafeName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

Scenario LoadTree(const Context& ctx, const YAML::Node& doc,
                  std::span<const controllers::AlgorithmInfo> algorithms) {
  Scenario scenario;
  YAML::Mark top;  // line 1
  const Section root(ctx, doc, "", top,
                     {"name", "seed", "trial", "dt", "region", "wall_thickness", "guidance",
                      "vehicles", "comms", "sensing", "targets", "algorithm", "stop", "limits", "output",
                      "render", "expect"});
  std::string stem = std::filesystem::path(ctx.file).stem().string();
  if (!IsSafeName(stem)) stem = scenario.name;
  scenario.name = root.String("name", stem);
  if (!IsSafeName(scenario.name)) {
    root.Fail("name", "must be letters, digits, '_', '-' or '.' (it names the output folder)" +
                          Got(root.Value("name")));
  }
  auto& world = scenario.world;
  world.seed = root.Count("seed", 1);
  world.trial = root.Count("trial", 0);
  // a microsecond tick is far finer than any vehicle here needs; below it a run of minutes has
  // more ticks than a 64-bit counter (and years of wall time)
  world.dt_s = root.Number("dt", 0.01, Closed(1e-6, 1.0));
  LoadWorld(root, world);

  const Section stop = root.Child("stop", {"max_rounds", "max_seconds", "no_progress_s"});
  scenario.stop.max_rounds = stop.Count("max_rounds", scenario.stop.max_rounds, 1);
  scenario.stop.max_seconds = stop.Number("max_seconds", scenario.stop.max_seconds, Positive());
  scenario.stop.no_progress_s =
      stop.Number("no_progress_s", scenario.stop.no_progress_s, NonNegative());
  if (scenario.stop.max_seconds < world.dt_s) {
    stop.Fail("max_seconds", "must be at least one tick (dt = " + Short(world.dt_s) + " s)");
  }
  const Section limits = root.Child("limits", {"vehicle_ticks", "grid_vertices"});
  scenario.limits.vehicle_ticks =
      limits.Number("vehicle_ticks", scenario.limits.vehicle_ticks, NonNegative());
  scenario.limits.grid_vertices = limits.Count("grid_vertices", scenario.limits.grid_vertices, 1);
  CheckPhysics(ctx, doc, scenario);

  LoadAlgorithm(root, doc, algorithms, scenario);

  const Section output = root.Child("output", {"dir", "metrics"});
  scenario.output.dir = output.String("dir", "");
  scenario.output.metrics = output.Bool("metrics", true);

  LoadRender(root, scenario.algorithm.name, scenario.render);
  scenario.expect = LoadExpect(root, scenario.algorithm.name, scenario.summary_prototype);
  return scenario;
}

}  // namespace

Scenario LoadScenarioString(const std::string& text, const std::string& display_name,
                            const std::vector<std::string>& sets,
                            std::span<const controllers::AlgorithmInfo> algorithms,
                            Warnings* warnings) {
  Context ctx;
  ctx.file = display_name;
  ctx.warnings = warnings;
  YAML::Node doc = yaml_reader::ReadSingleDocument(ctx, text);
  if (!doc.IsMap()) {
    throw LoadError(display_name + ":" + std::to_string(doc.Mark().line + 1) +
                    ": expected a mapping of keys at the top level" + Got(doc));
  }
  for (const auto& set : sets) ApplySet(ctx, doc, set, ctx.set_paths);
  yaml_reader::RefuseTagsAndDeepNesting(ctx, doc, "");
  Scenario scenario = LoadTree(ctx, doc, algorithms);
  return scenario;
}

Scenario LoadScenarioString(const std::string& text, const std::string& display_name,
                            const std::vector<std::string>& sets, Warnings* warnings) {
  return LoadScenarioString(text, display_name, sets, controllers::Algorithms(), warnings);
}

Scenario LoadScenarioFile(const std::string& path, const std::vector<std::string>& sets,
                          Warnings* warnings) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw LoadError(path + ": is a folder, not a scenario file");
  }
  // a device or a pipe would be read forever, and no scenario is megabytes long
  constexpr std::uintmax_t kMaxBytes = 16u << 20;
  if (!std::filesystem::exists(path, ec)) throw LoadError(path + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw LoadError(path + ": not a regular file (a scenario is a YAML file)");
  }
  if (std::filesystem::file_size(path, ec) > kMaxBytes) {
    throw LoadError(path + ": larger than 16 MiB; not a scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw LoadError(path + ": cannot read the file");
  Scenario scenario = LoadScenarioString(text.str(), path, sets, warnings);
  scenario.source_path = path;
  return scenario;
}

std::string ScenarioYamlWithSets(const std::string& path, const std::vector<std::string>& sets) {
  // validate first, so a scenario file is only ever written from a loadable scenario
  Warnings warnings;
  const Scenario scenario = LoadScenarioFile(path, sets, &warnings);
  Context ctx;
  ctx.file = path;
  YAML::Node doc = YAML::LoadFile(path);
  if (doc.IsNull()) doc = YAML::Node(YAML::NodeType::Map);
  std::vector<std::string> set_paths;
  for (const auto& set : sets) ApplySet(ctx, doc, set, set_paths);
  // the name would otherwise default to the new file's stem
  doc["name"] = scenario.name;
  YAML::Emitter out;
  out << doc;
  std::string text = "# Written by swarm3d from " + path + " with";
  for (const auto& set : sets) text += " --set " + set;
  if (sets.empty()) text += " no overrides";
  return text + ".\n" + out.c_str() + "\n";
}

}  // namespace swarm3d::scenarios
