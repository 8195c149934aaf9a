#include "scenarios/validate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/vehicle.h"

namespace swarm3d::scenarios {
namespace {

using namespace yaml_reader;  // Context, FailAtPath, Short

/// Ticks are counted in a uint64_t and compared with doubles: beyond 2^53 they stop being exact.
constexpr double kMaxTicks = 9007199254740992.0;

/// Whether the file (or a --set) gives the dotted key.
bool Given(const YAML::Node& doc, const std::string& path) {
  YAML::Node cursor = doc;
  size_t begin = 0;
  while (begin <= path.size()) {
    if (!cursor.IsMap()) return false;
    const size_t end = std::min(path.find('.', begin), path.size());
    const YAML::Node& map = cursor;  // const: operator[] must not add the key
    const YAML::Node next = map[path.substr(begin, end - begin)];
    if (!next.IsDefined()) return false;
    cursor.reset(next);
    begin = end + 1;
  }
  return true;
}

void CheckWork(const Context& ctx, const YAML::Node& doc, const Scenario& s) {
  const double ticks = std::ceil(s.stop.max_seconds / s.world.dt_s);
  if (!(ticks <= kMaxTicks)) {
    FailAtPath(ctx, doc, "stop.max_seconds",
               Short(s.stop.max_seconds) + " s is " + Short(ticks) + " ticks of dt = " +
                   Short(s.world.dt_s) + " s, more than a run can count (2^53)");
  }
  const double work = ticks * s.world.vehicle_count;
  if (s.limits.vehicle_ticks > 0.0 && work > s.limits.vehicle_ticks) {
    FailAtPath(ctx, doc, "stop.max_seconds",
               "asks for " + std::to_string(s.world.vehicle_count) + " vehicles × " +
                   Short(ticks) + " ticks (max_seconds / dt) = " + Short(work) +
                   " vehicle-ticks, more than limits.vehicle_ticks = " +
                   Short(s.limits.vehicle_ticks) +
                   "; lower stop.max_seconds or vehicles.count, or raise the limit");
  }
}

void CheckMotion(const Context& ctx, const YAML::Node& doc, const Scenario& s) {
  const engine::WorldConfig& w = s.world;
  const engine::VehicleProfile& p = w.profile;
  const double safety_m = 2.0 * p.radius_m + w.avoidance.separation_margin_m;
  // two vehicles closing at v_max each must not swap sides between two ticks unseen
  const double step_m = p.v_max_m_s * w.dt_s;
  if (!(2.0 * step_m < safety_m)) {
    // point at the key the user changed: a --set first, then v_max if the file gives it
    const char* key = ctx.FromSet("dt")               ? "dt"
                      : ctx.FromSet("vehicles.v_max") ? "vehicles.v_max"
                      : Given(doc, "vehicles.v_max")  ? "vehicles.v_max"
                                                      : "dt";
    FailAtPath(ctx, doc, key,
               "at v_max = " + Short(p.v_max_m_s) + " m/s a vehicle moves " + Short(step_m) +
                   " m a tick (v_max·dt); two closing vehicles would cross the safety distance " +
                   Short(safety_m) + " m (2·radius + guidance.separation_margin) in one tick; "
                   "lower dt or vehicles.v_max");
  }
  if (!(p.v_max_m_s / p.a_max_m_s2 <= s.stop.max_seconds)) {
    FailAtPath(ctx, doc, "vehicles.a_max",
               "reaching v_max takes v_max/a_max = " + Short(p.v_max_m_s / p.a_max_m_s2) +
                   " s, longer than the whole run (stop.max_seconds = " +
                   Short(s.stop.max_seconds) + " s)");
  }
  const struct {
    const char* key;
    double rate;
  } rates[] = {{"vehicles.q_max", p.q_max_rad_s},
               {"vehicles.r_max", p.r_max_rad_s},
               {"vehicles.u_max", p.u_max_rad_s}};
  for (const auto& r : rates) {
    if (std::isfinite(r.rate) && !(r.rate * w.dt_s <= engine::kPi / 2.0)) {
      FailAtPath(ctx, doc, r.key,
                 "turns " + Short(r.rate * w.dt_s) +
                     " rad a tick (rate·dt), more than a quarter turn; lower it or dt");
    }
  }
}

void CheckPlacement(const Context& ctx, const YAML::Node& doc, const Scenario& s) {
  const engine::PlacementConfig& p = s.world.placement;
  if (p.connected_within_m > s.world.comms.range_m) {
    ctx.Warn("vehicles.placement.connected_within: " + Short(p.connected_within_m) +
             " m is more than comms.range = " + Short(s.world.comms.range_m) +
             " m; the vehicles' network may start disconnected");
  }
  try {
    (void)engine::PlaceVehicles(s.world);
  } catch (const std::invalid_argument&) {
    if (p.connected_within_m > 0.0) {
      FailAtPath(ctx, doc, "vehicles.placement.connected_within",
                 "no vehicle " + Short(p.min_spacing_m) + " m from the others and within " +
                     Short(p.connected_within_m) + " m of one of them could be drawn (trial " +
                     std::to_string(s.world.trial) + "); raise it or lower min_spacing");
    }
    const engine::Vec3 box = s.world.placement.box.Size();
    FailAtPath(ctx, doc,
               Given(doc, "vehicles.placement.min_spacing") ? "vehicles.placement.min_spacing"
                                                            : "vehicles.count",
               std::to_string(s.world.vehicle_count) + " vehicles " +
                   Short(s.world.placement.min_spacing_m) +
                   " m apart do not fit the placement box (" + Short(box.x) + " × " +
                   Short(box.y) + " × " + Short(box.z) + " m; random placement of trial " +
                   std::to_string(s.world.trial) +
                   " failed); lower vehicles.count or min_spacing, or enlarge the region");
  }
}

}  // namespace

void CheckPhysics(const Context& ctx, const YAML::Node& doc, const Scenario& scenario) {
  CheckWork(ctx, doc, scenario);
  CheckMotion(ctx, doc, scenario);
  CheckPlacement(ctx, doc, scenario);
}

}  // namespace swarm3d::scenarios
