#include "scenarios/load_world.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/vehicle_profile.h"

namespace swarm3d::scenarios {
namespace {

using engine::Vec3;
using namespace yaml_reader;  // the checked reader: Section, Range, the conversions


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
      s.Number("pitch_limit", profile.pitch_limit_rad, {0.0, engine::kPi / 2.0, true, false});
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
      s.Child("placement",
              {"kind", "box", "positions", "min_spacing", "connected_within", "heading"});
  auto& placement = world.placement;
  const bool has_list = p.Has("positions");
  const std::string kind = p.Choice("kind", has_list ? "list" : "uniform", {"uniform", "list"});
  const engine::Box free_space = Shrink(world.region, profile.radius_m);
  constexpr uint64_t kMaxVehicles = 1000000;
  if (kind == "list") {
    if (!has_list) p.Fail("positions", "missing (kind: list needs positions)");
    for (const char* key : {"box", "min_spacing", "connected_within"}) {
      if (p.Has(key)) p.Fail(key, "only used with kind: uniform");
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
    if (p.Has("connected_within")) {
      placement.connected_within_m = p.Number("connected_within", 0.0, Positive());
      if (placement.connected_within_m < placement.min_spacing_m) {
        p.Fail("connected_within", "must be at least min_spacing = " +
                                       Short(placement.min_spacing_m) + " m" +
                                       Got(p.Value("connected_within")));
      }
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

  const Section in = s.Child("intruders", {"count", "speed", "enter"});
  t.intruder_count = static_cast<uint32_t>(in.Count("count", 0, 0, kMaxTargets));
  t.intruder_speed_m_s = in.Number("speed", 1.0, Positive());
  // after_coverage: they wait outside until the coverage is full (thesis ch. 2: the covering
  // network detects what enters it)
  t.intruders_wait = in.Choice("enter", "at_start", {"at_start", "after_coverage"}) ==
                     "after_coverage";
}

}  // namespace

void LoadWorld(const Section& root, engine::WorldConfig& world) {
  world.region = LoadRegion(root);
  world.wall_thickness_m = root.Number("wall_thickness", 1.0, Positive());
  LoadGuidance(root, world);
  LoadVehicles(root, world);
  LoadComms(root, world);
  LoadSensing(root, world);
  LoadTargets(root, world);
}

}  // namespace swarm3d::scenarios
