#include "engine/targets.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm3d::engine {

namespace {
// heading redraws for one step length before the length is redrawn too
constexpr int kHeadingsPerLength = 32;
// step lengths tried before falling back to a leg toward a uniform point of the region
constexpr int kLengthsPerStep = 32;
}  // namespace

Targets::Targets(const TargetsConfig& config, const Box& region, uint64_t seed, uint64_t trial)
    : config_(config), region_(region), rng_(seed, trial, StreamKind::kTargets, 0) {
  auto add = [&](TargetKind kind, const Vec3& p) {
    TargetState t;
    t.id = TargetId{static_cast<uint32_t>(states_.size())};
    t.kind = kind;
    t.position_m = p;
    t.inside = region_.Contains(p);
    states_.push_back(t);
    legs_.push_back({});
  };

  // static targets: listed, clustered about uniform centres (clamped into M), or uniform in M
  if (config.layout == TargetsConfig::Layout::kList) {
    for (const Vec3& p : config.positions_m) add(TargetKind::kStatic, region_.Clamp(p));
  } else if (config.layout == TargetsConfig::Layout::kClustered) {
    if (config.clusters == 0 && config.static_count > 0) {
      throw std::invalid_argument("targets: clustered layout needs at least one cluster");
    }
    std::vector<Vec3> centres(config.clusters);
    for (Vec3& c : centres) c = rng_.InBox(region_);
    for (uint32_t k = 0; k < config.static_count; ++k) {
      const Vec3& c = centres[k % config.clusters];
      const double dx = rng_.Normal(0.0, config.cluster_spread_m);
      const double dy = rng_.Normal(0.0, config.cluster_spread_m);
      const double dz = rng_.Normal(0.0, config.cluster_spread_m);
      add(TargetKind::kStatic, region_.Clamp(c + Vec3{dx, dy, dz}));
    }
  } else {
    for (uint32_t k = 0; k < config.static_count; ++k)
      add(TargetKind::kStatic, rng_.InBox(region_));
  }

  // moving targets start uniform in M with a first step drawn
  for (uint32_t k = 0; k < config.moving_count; ++k) {
    add(TargetKind::kMoving, rng_.InBox(region_));
    legs_.back().speed_m_s = config.moving_speed_m_s;
    DrawStep(states_.back(), legs_.back());
  }

  // intruders start just outside a uniform face and fly toward a uniform point of M (so the
  // line crosses M), then keep straight on
  const Vec3 size = region_.Size();
  const double offset_m = std::min(1.0, 0.05 * std::min({size.x, size.y, size.z}));
  for (uint32_t k = 0; k < config.intruder_count; ++k) {
    const int face = static_cast<int>(rng_.UniformInt(6));
    const int axis = face / 2;
    Vec3 p = rng_.InBox(region_);
    const double lo = region_.min[axis] - offset_m;
    const double hi = region_.max[axis] + offset_m;
    const double v = face % 2 == 0 ? lo : hi;
    p = {axis == 0 ? v : p.x, axis == 1 ? v : p.y, axis == 2 ? v : p.z};
    const Vec3 aim = rng_.InBox(region_);
    add(TargetKind::kIntruder, p);
    states_.back().active = !config.intruders_wait;
    legs_.back().direction = Normalized(aim - p);
    legs_.back().speed_m_s = config.intruder_speed_m_s;
  }
}

void Targets::DrawStep(TargetState& target, Leg& leg) {
  // eq. movingt: direction uniform on the unit sphere, length λ ~ N(mean, sd) redrawn if ≤ 0;
  // a step whose end would leave M gets a new heading
  for (int l = 0; l < kLengthsPerStep; ++l) {
    double length_m = rng_.Normal(config_.moving_step_mean_m, config_.moving_step_sd_m);
    for (int redraw = 0; length_m <= 0.0 && redraw < kLengthsPerStep; ++redraw) {
      length_m = rng_.Normal(config_.moving_step_mean_m, config_.moving_step_sd_m);
    }
    if (length_m <= 0.0) break;
    for (int h = 0; h < kHeadingsPerLength; ++h) {
      const Vec3 d = rng_.UnitSphere();
      if (region_.Contains(target.position_m + d * length_m)) {
        leg.direction = d;
        leg.remaining_m = length_m;
        return;
      }
    }
  }
  // steps longer than M allows: a leg to a uniform point of M, which stays inside (M is convex)
  const Vec3 aim = rng_.InBox(region_);
  leg.direction = Normalized(aim - target.position_m);
  leg.remaining_m = Distance(aim, target.position_m);
}

void Targets::ReleaseIntruders() {
  for (TargetState& t : states_) {
    if (t.kind == TargetKind::kIntruder) t.active = true;
  }
}

void Targets::Move(double dt_s, double end_time_s) {
  for (size_t k = 0; k < states_.size(); ++k) {
    TargetState& t = states_[k];
    Leg& leg = legs_[k];
    if (t.kind == TargetKind::kStatic || !t.active) continue;
    double travel_m = leg.speed_m_s * dt_s;
    if (t.kind == TargetKind::kIntruder) {
      t.position_m += leg.direction * travel_m;
      t.inside = region_.Contains(t.position_m);
      if (t.inside && t.entry_time_s < 0.0) t.entry_time_s = end_time_s;
      continue;
    }
    // a moving target walks its legs, drawing the next one when a step is used up
    for (int legs = 0; travel_m > 0.0 && legs < 4; ++legs) {
      const double move_m = std::min(travel_m, leg.remaining_m);
      t.position_m = region_.Clamp(t.position_m + leg.direction * move_m);
      leg.remaining_m -= move_m;
      travel_m -= move_m;
      if (leg.remaining_m <= 0.0) DrawStep(t, leg);
    }
    t.inside = region_.Contains(t.position_m);
  }
}

}  // namespace swarm3d::engine
