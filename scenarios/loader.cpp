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
//   algorithm.name                        a registered algorithm       rendezvous
//   algorithm.<param>                     per the algorithm's schema (`swarm3d algorithms`)
//   stop.max_rounds                       integer >= 1                 1000
//   stop.max_seconds                      number > 0 simulated s       600
//   stop.no_progress_s                    number >= 0 simulated s      1800 (0: never; stops a
//                                         run whose Algorithm::Progress has not grown so long)
//   output.dir                            folder                       out/<name>/
//   output.metrics                        bool (write metrics.csv)     true
//   render.enabled                        bool                         false
//   render.size                           [w, h] pixels in [16, 8192]  [1280, 720]
//   render.every_rounds                   integer >= 0 (0: by time)    1
//   render.every_seconds                  number >= 0 s (0: by round)  0; setting it alone
//                                                                      switches every_rounds off
//   render.camera                         fixed | orbit | follow       orbit
//   render.orbit_speed                    number, deg per sim second   2
//   render.sensing, .links, .grid, .trails, .video   bool     true, true, true, true, false
//   render.trail_length                   integer in [1, 100000]       60
//   render.plot                           bool (metrics.png, gnuplot)  false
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
#include "scenarios/runner.h"
#include "scenarios/yaml_section.h"

namespace swarm3d::scenarios {
namespace {

using engine::Vec3;
using namespace yaml_reader;  // the checked reader: Section, Range, the conversions

constexpr double kHalfPi = 1.57079632679489661923;

// --set: parse "a.b.c=value" and graft the value into the tree before validation

void ApplySet(const Context& ctx, YAML::Node& root, const std::string& text,
              std::vector<std::string>& set_paths) {
  SetOverride set;
  try {
    set = ParseSet(text);
  } catch (const UsageError& e) {
    throw LoadError(ctx.file + ":" + kSetLine + ": " + e.what());
  }
  YAML::Node value;
  try {
    value = YAML::Load(set.value);
  } catch (const YAML::Exception& e) {
    throw LoadError(ctx.file + ":" + kSetLine + ": " + set.key + ": cannot read value '" +
                    set.value + "': " + e.msg);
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
      throw LoadError(ctx.file + ":" + kSetLine + ": " + set.key + ": " + path +
                      " is not a section" + Got(child));
    }
    cursor.reset(child);
  }
  cursor[segments.back()] = value;
  set_paths.push_back(set.key);
}

// sections of the schema, in file order

engine::Box LoadRegion(const Section& root) {
  const Section s = root.Child("region", {"size", "min", "max"});
  engine::Box box{{0, 0, 0}, {100, 100, 100}};
  if (s.Has("size")) {
    if (s.Has("min") || s.Has("max")) s.Fail("size", "give either size or min and max, not both");
    const Vec3 size = s.Point("size", {});
    for (int a = 0; a < 3; ++a) {
      if (!(size[a] > 0)) s.Fail("size", "every side must be > 0" + Got(s.Value("size")));
    }
    return {{0, 0, 0}, size};
  }
  if (s.Has("min") != s.Has("max")) {
    s.Fail(s.Has("min") ? "max" : "min", "missing (region needs both min and max)");
  }
  if (!s.Has("min")) return box;
  box.min = s.Point("min", {});
  box.max = s.Point("max", {});
  for (int a = 0; a < 3; ++a) {
    if (!(box.max[a] > box.min[a])) {
      s.Fail("max", "must exceed region.min on every axis" + Got(s.Value("max")));
    }
  }
  return box;
}

/// The box reduced by margin_m on every side (a degenerate box collapses to its centre).
engine::Box Shrink(const engine::Box& box, double margin_m) {
  engine::Box out = box;
  const Vec3 c = box.Center();
  auto shrink = [&](double& lo, double& hi, double mid) {
    lo = std::min(lo + margin_m, mid);
    hi = std::max(hi - margin_m, mid);
  };
  shrink(out.min.x, out.max.x, c.x);
  shrink(out.min.y, out.max.y, c.y);
  shrink(out.min.z, out.max.z, c.z);
  return out;
}

std::vector<Vec3> LoadPositions(const Section& s, const std::string& key,
                                const engine::Box& inside, const std::string& inside_what) {
  const YAML::Node node = s.Value(key);
  if (!node.IsSequence()) s.Fail(key, "expected a list of [x, y, z]" + Got(node));
  std::vector<Vec3> positions;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string path = s.PathOf(key) + "[" + std::to_string(i) + "]";
    const Vec3 p = ToVec3(s.ctx(), node[i], path);
    if (!inside.Contains(p)) s.ctx().Fail(node[i].Mark(), path, "must be " + inside_what);
    positions.push_back(p);
  }
  return positions;
}

void LoadGuidance(const Section& root, engine::WorldConfig& world) {
  const Section s = root.Child("guidance", {"avoidance", "separation_margin", "time_horizon"});
  engine::AvoidanceConfig& a = world.avoidance;
  a.enabled = s.Bool("avoidance", true);
  a.separation_margin_m = s.Number("separation_margin", a.separation_margin_m, NonNegative());
  a.time_horizon_s = s.Has("time_horizon") ? s.Number("time_horizon", 1.0, Positive()) : 0.0;
}

// the vehicles need the guidance's separation margin: LoadGuidance runs first
void LoadVehicles(const Section& root, engine::WorldConfig& world) {
  const Section s = root.Child(
      "vehicles", {"count", "profile", "radius", "mass", "v_min", "v_max", "q_max", "r_max",
                   "u_max", "a_max", "pitch_limit", "placement", "physical_collisions"});
  // profile, then per-field overrides
  std::vector<std::string> profiles;
  for (const auto& p : engine::BuiltinProfiles()) profiles.push_back(p.name);
  const std::string name = s.Choice("profile", "quadrotor", profiles);
  engine::VehicleProfile profile = *engine::FindProfile(name);
  profile.radius_m = s.Number("radius", profile.radius_m, Positive());
  profile.mass_kg = s.Number("mass", profile.mass_kg, Positive());
  profile.v_min_m_s = s.Number("v_min", profile.v_min_m_s, NonNegative());
  profile.v_max_m_s = s.Number("v_max", profile.v_max_m_s, Positive());
  profile.q_max_rad_s = s.Number("q_max", profile.q_max_rad_s, Positive());
  profile.r_max_rad_s = s.Number("r_max", profile.r_max_rad_s, Positive());
  profile.u_max_rad_s = s.Number("u_max", profile.u_max_rad_s, Positive());
  profile.a_max_m_s2 = s.Number("a_max", profile.a_max_m_s2, Positive());
  profile.pitch_limit_rad =
      s.Number("pitch_limit", profile.pitch_limit_rad, {0.0, kHalfPi, true, false});
  if (profile.v_min_m_s > profile.v_max_m_s) {
    const std::string key = s.Has("v_min") ? "v_min" : "v_max";
    s.Fail(key, "v_min must be <= v_max (v_min " + Short(profile.v_min_m_s) + ", v_max " +
                    Short(profile.v_max_m_s) + ")");
  }
  const engine::Vec3 region_size = world.region.Size();
  const double smallest_side = std::min({region_size.x, region_size.y, region_size.z});
  if (2.0 * profile.radius_m >= smallest_side) {
    s.Fail("radius", "a vehicle must fit in the region (diameter " +
                         Short(2.0 * profile.radius_m) + " m)");
  }
  world.profile = profile;
  const double safety_m = 2.0 * profile.radius_m + world.avoidance.separation_margin_m;
  world.physical_collisions = s.Bool("physical_collisions", true);

  // placement
  const Section p =
      s.Child("placement", {"kind", "box", "positions", "min_spacing", "heading"});
  auto& placement = world.placement;
  const bool has_list = p.Has("positions");
  const std::string kind = p.Choice("kind", has_list ? "list" : "uniform", {"uniform", "list"});
  const engine::Box free_space = Shrink(world.region, profile.radius_m);
  constexpr uint64_t kMaxVehicles = 1000000;
  if (kind == "list") {
    if (!has_list) p.Fail("positions", "missing (kind: list needs positions)");
    if (p.Has("box") || p.Has("min_spacing")) {
      p.Fail(p.Has("box") ? "box" : "min_spacing", "only used with kind: uniform");
    }
    placement.kind = engine::PlacementConfig::Kind::kList;
    placement.positions_m =
        LoadPositions(p, "positions", free_space, "inside the region, a radius from the walls");
    const uint64_t listed = placement.positions_m.size();
    if (listed == 0) p.Fail("positions", "must list at least one vehicle");
    world.vehicle_count = static_cast<uint32_t>(s.Count("count", listed, 1, kMaxVehicles));
    if (listed != world.vehicle_count) {
      p.Fail("positions", "has " + std::to_string(listed) + " entries but vehicles.count is " +
                              std::to_string(world.vehicle_count));
    }
    for (size_t i = 0; i < listed; ++i) {
      for (size_t j = i + 1; j < listed; ++j) {
        const double d = engine::Distance(placement.positions_m[i], placement.positions_m[j]);
        if (d < safety_m) {
          p.Fail("positions", "vehicles " + std::to_string(i) + " and " + std::to_string(j) +
                                  " start " + Short(d) + " m apart, closer than the safety "
                                  "distance 2·radius + guidance.separation_margin = " +
                                  Short(safety_m) + " m");
        }
      }
    }
  } else {
    if (has_list) p.Fail("positions", "only used with kind: list");
    world.vehicle_count = static_cast<uint32_t>(s.Count("count", 10, 1, kMaxVehicles));
    placement.kind = engine::PlacementConfig::Kind::kUniformBox;
    placement.box = free_space;
    if (p.Has("box")) {
      const Section b = p.Child("box", {"min", "max"});
      if (!b.Has("min") || !b.Has("max")) b.Fail(b.Has("min") ? "max" : "min", "missing");
      placement.box.min = b.Point("min", {});
      placement.box.max = b.Point("max", {});
      for (int a = 0; a < 3; ++a) {
        if (placement.box.max[a] < placement.box.min[a]) {
          b.Fail("max", "must be >= box.min on every axis" + Got(b.Value("max")));
        }
      }
      if (!world.region.Contains(placement.box.min) || !world.region.Contains(placement.box.max)) {
        b.Fail(world.region.Contains(placement.box.min) ? "max" : "min",
               "the placement box must lie inside the region");
      }
    }
    placement.min_spacing_m = p.Number("min_spacing", safety_m, NonNegative());
    if (placement.min_spacing_m < safety_m) {
      p.Fail("min_spacing", "must be at least the safety distance 2·radius + "
                            "guidance.separation_margin = " + Short(safety_m) + " m" +
                                Got(p.Value("min_spacing")));
    }
    // random sequential packing in 3D jams near 38 % volume fraction; warn well before
    const double volume = placement.box.Volume();
    const double spheres = world.vehicle_count * 0.5235987755982988 *
                           std::pow(placement.min_spacing_m, 3);
    if (placement.min_spacing_m > 0 && volume > 0 && spheres > 0.25 * volume) {
      root.ctx().Warn(p.PathOf("min_spacing") + ": " + std::to_string(world.vehicle_count) +
                      " vehicles this far apart barely fit the placement box");
    }
  }
  const YAML::Node heading = p.Value("heading");
  placement.random_heading = true;
  if (heading.IsDefined() && !(heading.IsScalar() && heading.Scalar() == "random")) {
    if (!IsPlainScalar(heading)) p.Fail("heading", "expected random or a yaw in radians" + Got(heading));
    placement.random_heading = false;
    placement.yaw_rad = ToNumber(root.ctx(), heading, p.PathOf("heading"));
  }
}

void LoadComms(const Section& root, engine::WorldConfig& world) {
  const Section s = root.Child("comms", {"range", "loss", "failures"});
  world.comms.range_m = s.Number("range", 100.0, Positive());
  world.comms.loss = s.Number("loss", 0.0, Closed(0.0, 1.0));
  if (world.comms.loss == 1.0) {
    root.ctx().Warn(s.PathOf("loss") + ": 1 loses every message; no vehicle hears another");
  }
  const Section f = s.Child("failures", {"at", "random_rate", "random_max"});
  auto& failures = world.comms.failures;
  const YAML::Node at = f.Value("at");
  if (at.IsDefined() && !at.IsNull()) {
    if (!at.IsSequence()) f.Fail("at", "expected a list of {id, time}" + Got(at));
    for (size_t i = 0; i < at.size(); ++i) {
      const Section e(root.ctx(), at[i], f.PathOf("at") + "[" + std::to_string(i) + "]",
                      at[i].Mark(), {"id", "time"});
      if (!e.Has("id")) e.Fail("id", "missing");
      if (!e.Has("time")) e.Fail("time", "missing");
      const uint64_t id = e.Count("id", 0, 0, world.vehicle_count - 1);
      const double time_s = e.Number("time", 0.0, NonNegative());
      failures.at.push_back({engine::VehicleId{static_cast<uint32_t>(id)}, time_s});
    }
  }
  failures.random_rate_per_s = f.Number("random_rate", 0.0, NonNegative());
  failures.random_max = static_cast<uint32_t>(f.Count("random_max", 0, 0, world.vehicle_count));
  if (failures.random_rate_per_s > 0 && failures.random_max == 0) {
    root.ctx().Warn(f.PathOf("random_rate") +
                    ": has no effect while failures.random_max is 0");
  }
}

void LoadSensing(const Section& root, engine::WorldConfig& world) {
  const Section s =
      root.Child("sensing", {"range", "detect", "proximity_range", "proximity_noise"});
  world.sensing.range_m = s.Number("range", 10.0, Positive());
  const double safety_m = 2.0 * world.profile.radius_m + world.avoidance.separation_margin_m;
  world.sensing.proximity_range_m = s.Number(
      "proximity_range",
      engine::DefaultProximityRange(world.profile, world.avoidance.separation_margin_m),
      Positive());
  if (world.sensing.proximity_range_m < safety_m) {
    s.Fail("proximity_range", "must be at least the safety distance 2·radius + "
                              "guidance.separation_margin = " + Short(safety_m) + " m" +
                                  Got(s.Value("proximity_range")));
  }
  world.sensing.proximity_noise_m = s.Number("proximity_noise", 0.0, NonNegative());
  world.sensing.detect = s.Choice("detect", "along_path", {"along_path", "at_vertices"}) ==
                                 "along_path"
                             ? engine::DetectMode::kAlongPath
                             : engine::DetectMode::kAtVertices;
}

void LoadTargets(const Section& root, engine::WorldConfig& world) {
  const Section s = root.Child("targets", {"static", "moving", "intruders"});
  auto& t = world.targets;
  constexpr uint64_t kMaxTargets = 1000000;

  const Section st = s.Child("static", {"count", "layout", "clusters", "spread", "positions"});
  const bool has_list = st.Has("positions");
  const std::string layout =
      st.Choice("layout", has_list ? "list" : "uniform", {"uniform", "clustered", "list"});
  if (layout == "list") {
    if (!has_list) st.Fail("positions", "missing (layout: list needs positions)");
    t.layout = engine::TargetsConfig::Layout::kList;
    t.positions_m = LoadPositions(st, "positions", world.region, "inside the region");
    t.static_count = static_cast<uint32_t>(st.Count("count", t.positions_m.size(), 0, kMaxTargets));
    if (t.static_count != t.positions_m.size()) {
      st.Fail("positions", "has " + std::to_string(t.positions_m.size()) +
                               " entries but targets.static.count is " +
                               std::to_string(t.static_count));
    }
  } else {
    if (has_list) st.Fail("positions", "only used with layout: list");
    t.layout = layout == "uniform" ? engine::TargetsConfig::Layout::kUniform
                                   : engine::TargetsConfig::Layout::kClustered;
    t.static_count = static_cast<uint32_t>(st.Count("count", 0, 0, kMaxTargets));
  }
  t.clusters = static_cast<uint32_t>(st.Count("clusters", 1, 1, kMaxTargets));
  t.cluster_spread_m = st.Number("spread", 5.0, NonNegative());
  if (layout == "clustered" && t.clusters > t.static_count) {
    root.ctx().Warn(st.PathOf("clusters") + ": more clusters (" + std::to_string(t.clusters) +
                    ") than targets (" + std::to_string(t.static_count) + ")");
  }

  const Section mv = s.Child("moving", {"count", "speed", "step_mean", "step_sd"});
  t.moving_count = static_cast<uint32_t>(mv.Count("count", 0, 0, kMaxTargets));
  t.moving_speed_m_s = mv.Number("speed", 1.0, Positive());
  t.moving_step_mean_m = mv.Number("step_mean", 10.0, Positive());
  t.moving_step_sd_m = mv.Number("step_sd", 3.0, NonNegative());

  const Section in = s.Child("intruders", {"count", "speed"});
  t.intruder_count = static_cast<uint32_t>(in.Count("count", 0, 0, kMaxTargets));
  t.intruder_speed_m_s = in.Number("speed", 1.0, Positive());
}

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

void LoadAlgorithm(const Section& root, std::span<const controllers::AlgorithmInfo> algorithms,
                   Scenario& scenario) {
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
             "unknown algorithm '" + name + "'" + DidYouMean(name, names) +
                 (names.empty() ? "" : "; known: " + JoinChoices(names)));
  }
  std::vector<std::string> allowed{"name"};
  for (const auto& spec : info->params) allowed.push_back(spec.key);
  const Section s = root.Child("algorithm", allowed);

  scenario.algorithm.name = name;
  scenario.algorithm.params = controllers::DefaultParams(info->params);
  for (const auto& spec : info->params) {
    if (s.Has(spec.key)) scenario.algorithm.params.Set(spec.key, LoadParam(s, spec));
  }

  // build it once, so parameters wrong in context (e.g. against R_s) surface now
  controllers::RunContext run;
  run.world = scenario.world;
  const auto& t = scenario.world.targets;
  run.targets_total = t.static_count + t.moving_count + t.intruder_count;
  try {
    // a fresh algorithm's summary has every key a run's will have
    const std::unique_ptr<controllers::Algorithm> algorithm =
        info->make(scenario.algorithm.params, run);
    scenario.summary_prototype = CommonSummaryPrototype();
    if (algorithm != nullptr) {
      for (auto& entry : algorithm->Summarize()) scenario.summary_prototype.push_back(entry);
    }
  } catch (const controllers::ParamError& e) {
    s.Fail(e.key, e.what());
  } catch (const std::exception& e) {
    ctx.Fail(root.MarkOf("algorithm"), "algorithm", e.what());
  }
}

void LoadRender(const Section& root, RenderSpec& render) {
  const Section s = root.Child(
      "render", {"enabled", "size", "every_rounds", "every_seconds", "camera", "orbit_speed",
                 "sensing", "links", "grid", "trails", "trail_length", "video", "plot"});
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
  const std::string camera = s.Choice("camera", "orbit", {"fixed", "orbit", "follow"});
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
                      "vehicles", "comms", "sensing", "targets", "algorithm", "stop", "output",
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
  world.region = LoadRegion(root);
  world.wall_thickness_m = root.Number("wall_thickness", 1.0, Positive());
  LoadGuidance(root, world);
  LoadVehicles(root, world);
  LoadComms(root, world);
  LoadSensing(root, world);
  LoadTargets(root, world);

  LoadAlgorithm(root, algorithms, scenario);

  const Section stop = root.Child("stop", {"max_rounds", "max_seconds", "no_progress_s"});
  scenario.stop.max_rounds = stop.Count("max_rounds", scenario.stop.max_rounds, 1);
  scenario.stop.max_seconds = stop.Number("max_seconds", scenario.stop.max_seconds, Positive());
  scenario.stop.no_progress_s =
      stop.Number("no_progress_s", scenario.stop.no_progress_s, NonNegative());
  if (scenario.stop.max_seconds < world.dt_s) {
    stop.Fail("max_seconds", "must be at least one tick (dt = " + Short(world.dt_s) + " s)");
  }

  const Section output = root.Child("output", {"dir", "metrics"});
  scenario.output.dir = output.String("dir", "");
  scenario.output.metrics = output.Bool("metrics", true);

  LoadRender(root, scenario.render);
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
