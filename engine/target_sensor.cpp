#include "engine/target_sensor.h"

#include <algorithm>

namespace swarm3d::engine {

namespace {
// up to this many targets, detection scans them all rather than building a grid
constexpr size_t kTargetsScannedDirectly = 32;
}  // namespace

TargetSensor::TargetSensor(double range_m, DetectMode mode, uint32_t vehicle_count, unsigned chunks)
    : range_m_(range_m),
      mode_(mode),
      offsets_(vehicle_count + 1, 0),
      chunk_sightings_(chunks),
      chunk_first_(chunks, 0) {}

void TargetSensor::Sense(std::span<TargetState> states, std::span<const Vec3> positions,
                         std::span<const uint8_t> alive, std::span<const uint8_t> at_goal,
                         double time_s, uint64_t round, WorkerPool& pool) {
  sightings_.clear();
  std::fill(offsets_.begin(), offsets_.end(), 0);
  if (states.empty()) return;

  positions_.resize(states.size());
  for (size_t k = 0; k < states.size(); ++k) positions_[k] = states[k].position_m;
  const double rs = range_m_;
  // a few targets are scanned directly; many go into a grid
  const bool use_grid = states.size() > kTargetsScannedDirectly;
  if (use_grid) {
    grid_.Build(positions_, {}, rs);
  } else {
    for (int a = 0; a < 3; ++a) {
      axes_[a].resize(states.size());
      for (size_t k = 0; k < states.size(); ++k) axes_[a][k] = positions_[k][a];
    }
  }

  // each vehicle's sightings sorted by target id, appended to its chunk's buffer (chunks in id
  // order, so the joined buffer is the one-thread one)
  const bool at_vertices = mode_ == DetectMode::kAtVertices;
  const double rs2 = rs * rs;
  const unsigned chunks = pool.ForRanges(
      alive.size(),
      [&](unsigned chunk, size_t first, size_t last) {
        std::vector<TargetSighting>& out = chunk_sightings_[chunk];
        out.clear();
        chunk_first_[chunk] = static_cast<uint32_t>(first);
        std::array<double, kTargetsScannedDirectly> d2{};
        for (size_t i = first; i < last; ++i) {
          offsets_[i] = static_cast<uint32_t>(out.size());  // within the chunk, for now
          if (!alive[i] || (at_vertices && !at_goal[i])) continue;
          const size_t begin = out.size();
          const Vec3 p = positions[i];
          if (use_grid) {
            grid_.ForEachWithin(p, rs, [&](uint32_t k, double) {
              if (states[k].active) out.push_back({TargetId{k}, positions_[k]});
            });
            std::sort(out.begin() + static_cast<std::ptrdiff_t>(begin), out.end(),
                      [](const auto& x, const auto& y) { return x.id < y.id; });
          } else {
            // all squared distances first (one array per axis, so the loop vectorizes), then the
            // hits
            const auto count = static_cast<uint32_t>(positions_.size());
            const double* tx = axes_[0].data();
            const double* ty = axes_[1].data();
            const double* tz = axes_[2].data();
            for (uint32_t k = 0; k < count; ++k) {
              const double dx = tx[k] - p.x, dy = ty[k] - p.y, dz = tz[k] - p.z;
              d2[k] = dx * dx + dy * dy + dz * dz;
            }
            for (uint32_t k = 0; k < count; ++k) {
              if (d2[k] <= rs2 && states[k].active) out.push_back({TargetId{k}, positions_[k]});
            }
          }
        }
      },
      kMinParallelCheap);

  // join the chunks; then, in vehicle id order, the first to see a target finds it
  const size_t n = alive.size();
  for (unsigned c = 0; c < chunks; ++c) {
    const size_t first = chunk_first_[c];
    const size_t last = c + 1 < chunks ? chunk_first_[c + 1] : n;
    const auto base = static_cast<uint32_t>(sightings_.size());
    for (size_t i = first; i < last; ++i) offsets_[i] += base;
    sightings_.insert(sightings_.end(), chunk_sightings_[c].begin(), chunk_sightings_[c].end());
  }
  offsets_[n] = static_cast<uint32_t>(sightings_.size());
  for (uint32_t i = 0; i < n; ++i) {
    for (uint32_t s = offsets_[i]; s < offsets_[i + 1]; ++s) {
      TargetState& t = states[sightings_[s].id.value];
      if (t.found) continue;
      t.found = true;
      t.first_detect_time_s = time_s;
      t.first_detect_round = round;
      t.found_by = VehicleId{i};
    }
  }
}

}  // namespace swarm3d::engine
