// What a vehicle's proximity sensor reports every tick: the other vehicles and the region walls
// within its short proximity range, relative to itself. The onboard collision avoidance reads it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>
#include <vector>

#include "engine/types.h"
#include "engine/vehicle_profile.h"

namespace swarm3d::engine {

/// Another vehicle within proximity range, as this vehicle senses it (world axes).
struct ProximitySighting {
  Vec3 relative_position_m;    ///< p_j − p_i, from this vehicle's centre to the other's
  Vec3 relative_velocity_m_s;  ///< v_j − v_i
  double radius_m = 0.0;       ///< the other's collision radius
};

/// The other vehicles one vehicle's proximity sensor sees, in id order: a range of
/// ProximitySighting values. Either stored (noisy sensing, whose draws follow one seeded stream;
/// a span a test builds), or worked out on access from the positions and velocities the sensor
/// read, with the same values: p_j − p_i and v_j − v_i in double precision. The World hands out
/// the second kind, so a tick does not write and read back ~56 bytes per pair for agents that
/// never look. Valid while the sensed positions and velocities stay as they were (in the World:
/// until the read-back after the physics step of the tick it was sensed in).
class ProximityView {
  // where the sightings come from: stored ones, or ids with the sensed positions and velocities
  struct Source {
    const ProximitySighting* stored = nullptr;
    const uint32_t* ids = nullptr;
    const Vec3* positions = nullptr;
    const Vec3* velocities = nullptr;
    double radius_m = 0.0;
    uint32_t self = 0;

    ProximitySighting At(size_t k) const {
      if (stored != nullptr) return stored[k];
      const uint32_t j = ids[k];
      return {positions[j] - positions[self], velocities[j] - velocities[self], radius_m};
    }
  };

 public:
  /// An input iterator yielding sightings by value (it holds its own copy of the source).
  class Iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = ProximitySighting;
    using difference_type = std::ptrdiff_t;
    using reference = ProximitySighting;
    using pointer = void;

    Iterator() = default;
    Iterator(const Source& source, uint32_t k) : source_(source), k_(k) {}
    ProximitySighting operator*() const { return source_.At(k_); }
    Iterator& operator++() {
      ++k_;
      return *this;
    }
    Iterator operator++(int) {
      Iterator before = *this;
      ++k_;
      return before;
    }
    friend bool operator==(const Iterator& a, const Iterator& b) { return a.k_ == b.k_; }

   private:
    Source source_;
    uint32_t k_ = 0;
  };

  ProximityView() = default;
  /// Stored sightings, which must outlive the view.
  ProximityView(std::span<const ProximitySighting> stored)  // NOLINT: implicit, as a span is
      : count_(static_cast<uint32_t>(stored.size())) {
    source_.stored = stored.data();
  }
  ProximityView(const std::vector<ProximitySighting>& stored)  // NOLINT: implicit, as a span is
      : ProximityView(std::span<const ProximitySighting>(stored)) {}
  /// The vehicles ids[0 .. count) as vehicle self senses them, each of radius_m, from the sensed
  /// positions and velocities (indexed by vehicle id).
  ProximityView(const uint32_t* ids, uint32_t count, uint32_t self, const Vec3* positions,
                const Vec3* velocities, double radius_m)
      : source_{nullptr, ids, positions, velocities, radius_m, self}, count_(count) {}

  size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  ProximitySighting operator[](size_t k) const { return source_.At(k); }
  Iterator begin() const { return {source_, 0}; }
  Iterator end() const { return {source_, count_}; }

 private:
  Source source_;
  uint32_t count_ = 0;
};

/// A region wall within proximity range.
struct WallSighting {
  Vec3 inward_normal;       ///< unit normal of the wall, pointing into the region
  double distance_m = 0.0;  ///< from this vehicle's centre to the wall's face (< 0 beyond it)
};

/// Onboard collision avoidance, as every agent's guidance applies it (see controllers/avoidance.h).
struct AvoidanceConfig {
  bool enabled = true;               ///< false: commands go to the vehicle unfiltered
  double separation_margin_m = 0.3;  ///< kept between two vehicles' surfaces, m
  double time_horizon_s = 0.0;       ///< ORCA's horizon τ; 0 = AvoidanceHorizon(profile)
};

/// The time a vehicle needs to get out of another's way: to brake from v_max when it can hover,
/// to turn about when it cannot stop (v_min > 0); at least 1 s.
inline double AvoidanceHorizon(const VehicleProfile& p) {
  constexpr double kHalfTurn = 3.14159265358979323846;
  const double turn_rate = std::min(p.r_max_rad_s, p.u_max_rad_s);
  const double horizon =
      p.v_min_m_s > 0.0 ? kHalfTurn / turn_rate : (p.v_max_m_s - p.v_min_m_s) / p.a_max_m_s2;
  return std::max(1.0, horizon);
}

/// The default proximity range: what two vehicles close at v_max within the avoidance horizon,
/// plus the safety distance 2·radius + margin, and never below four body diameters.
inline double DefaultProximityRange(const VehicleProfile& p, double separation_margin_m) {
  const double safety_m = 2.0 * p.radius_m + separation_margin_m;
  return std::max(8.0 * p.radius_m, 2.0 * p.v_max_m_s * AvoidanceHorizon(p) + safety_m);
}

}  // namespace swarm3d::engine
