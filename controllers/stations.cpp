#include "controllers/stations.h"

#include <algorithm>
#include <array>
#include <tuple>
#include <vector>

namespace swarm3d::controllers {

using engine::Vec3;

namespace {

// lattice offsets -3..3 per axis: 343 stations, enough for every vehicle of a scenario to share
// one point in a 7³ block
constexpr int kHalfWidth = 3;
constexpr int kWidth = 2 * kHalfWidth + 1;
constexpr size_t kStations = kWidth * kWidth * kWidth;

// the lattice points ordered by distance from the centre, ties by (z, y, x)
const std::array<std::array<int, 3>, kStations>& LatticeOrder() {
  static const auto kOrder = [] {
    std::array<std::array<int, 3>, kStations> points{};
    size_t n = 0;
    for (int z = -kHalfWidth; z <= kHalfWidth; ++z)
      for (int y = -kHalfWidth; y <= kHalfWidth; ++y)
        for (int x = -kHalfWidth; x <= kHalfWidth; ++x) points[n++] = {x, y, z};
    std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
      const int da = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
      const int db = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
      return std::tie(da, a[2], a[1], a[0]) < std::tie(db, b[2], b[1], b[0]);
    });
    return points;
  }();
  return kOrder;
}

}  // namespace

Vec3 StationPoint(const Vec3& base_m, int32_t index, double spacing_m, bool can_hover,
                  const engine::Box& allowed) {
  if (index <= 0) return base_m;
  // the index-th candidate inside `allowed`; past the last, the stations repeat
  int32_t seen = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t k = 1; k < kStations; ++k) {
      Vec3 offset;
      if (can_hover) {
        const auto& p = LatticeOrder()[k];
        offset = Vec3{static_cast<double>(p[0]), static_cast<double>(p[1]),
                      static_cast<double>(p[2])} * spacing_m;
      } else {
        // loiter circles stacked: 1 above, 2 below, 3 two above, ...
        const double layer = static_cast<double>((k + 1) / 2);
        offset = {0.0, 0.0, (k % 2 == 1 ? 1.0 : -1.0) * layer * spacing_m};
      }
      const Vec3 station = base_m + offset;
      if (!allowed.Contains(station)) continue;
      if (++seen == index) return station;
    }
    if (seen == 0) break;
    index = (index - 1) % seen + 1;
    seen = 0;
  }
  return base_m;
}

int32_t FreeStation(const engine::Observation& o, const Vec3& base_m, double spacing_m,
                    bool can_hover, const engine::Box& allowed, double keep_out_m) {
  constexpr int32_t kTried = 64;
  for (int32_t k = 0; k < kTried; ++k) {
    const Vec3 station = StationPoint(base_m, k, spacing_m, can_hover, allowed);
    const Vec3 from_self = station - o.self.pose.position_m;
    const bool taken = std::any_of(o.proximity.begin(), o.proximity.end(), [&](const auto& s) {
      return Distance(s.relative_position_m, from_self) < keep_out_m;
    });
    if (!taken) return k;
  }
  return 0;
}

int32_t AssignStation(uint32_t self_id, int32_t held, std::span<const StationClaim> others) {
  if (others.empty()) return 0;
  // every holder, self included, in id order (a holder heard twice counts once)
  std::vector<StationClaim> holders(others.begin(), others.end());
  holders.push_back({self_id, held});
  std::sort(holders.begin(), holders.end(),
            [](const StationClaim& a, const StationClaim& b) { return a.id < b.id; });
  holders.erase(std::unique(holders.begin(), holders.end(),
                            [](const StationClaim& a, const StationClaim& b) { return a.id == b.id; }),
                holders.end());
  // first pass: keepers; second pass: the rest take the lowest free stations
  std::vector<int32_t> taken;
  std::vector<uint8_t> keeps(holders.size(), 0);
  for (size_t k = 0; k < holders.size(); ++k) {
    const int32_t s = holders[k].index;
    if (s < 0 || std::find(taken.begin(), taken.end(), s) != taken.end()) continue;
    taken.push_back(s);
    keeps[k] = 1;
  }
  int32_t next = 0;
  for (size_t k = 0; k < holders.size(); ++k) {
    int32_t s = holders[k].index;
    if (!keeps[k]) {
      while (std::find(taken.begin(), taken.end(), next) != taken.end()) ++next;
      s = next;
      taken.push_back(s);
    }
    if (holders[k].id == self_id) return s;
  }
  return 0;
}

}  // namespace swarm3d::controllers
