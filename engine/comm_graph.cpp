#include "engine/comm_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm3d::engine {

namespace {
constexpr uint32_t kExcluded = std::numeric_limits<uint32_t>::max();

bool Included(std::span<const uint8_t> include, size_t i) {
  return include.empty() || include[i] != 0;
}

// insertion sort for the short neighbour lists, std::sort for long ones
void SortSmall(std::vector<uint32_t>::iterator first, std::vector<uint32_t>::iterator last) {
  if (last - first > 48) {
    std::sort(first, last);
    return;
  }
  for (auto it = first; it != last; ++it) {
    const uint32_t v = *it;
    auto hole = it;
    for (; hole != first && *(hole - 1) > v; --hole) *hole = *(hole - 1);
    *hole = v;
  }
}
}  // namespace

void UniformGrid::Build(std::span<const Vec3> points, std::span<const uint8_t> include,
                        double cell_m) {
  index_.clear();
  position_.clear();
  cell_of_.assign(points.size(), kExcluded);

  // bounds of the included points
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -lo;
  size_t n = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!Included(include, i)) continue;
    const Vec3& p = points[i];
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    ++n;
  }
  if (n == 0) {
    cell_start_.assign(1, 0);
    dims_[0] = dims_[1] = dims_[2] = 0;
    return;
  }

  // cell size: cell_m, grown so the grid has at most ~2N cells
  origin_ = lo;
  const Vec3 extent = hi - lo;
  double cell = cell_m > 0.0 ? cell_m : 1.0;
  const double max_cells = std::max(64.0, 2.0 * static_cast<double>(n));
  for (;;) {
    const double cells = (std::floor(extent.x / cell) + 1) * (std::floor(extent.y / cell) + 1) *
                         (std::floor(extent.z / cell) + 1);
    if (cells <= max_cells) break;
    cell *= std::max(1.01, std::cbrt(cells / max_cells));
  }
  inv_cell_ = 1.0 / cell;
  for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int64_t>(std::floor(extent[a] * inv_cell_)) + 1;
  const size_t cell_count = static_cast<size_t>(dims_[0] * dims_[1] * dims_[2]);

  // counting sort: count per cell, prefix sums, then place points in ascending index order
  cell_start_.assign(cell_count + 1, 0);
  for (size_t i = 0; i < points.size(); ++i) {
    if (!Included(include, i)) continue;
    int64_t c[3];
    for (int a = 0; a < 3; ++a) {
      const double o = a == 0 ? origin_.x : (a == 1 ? origin_.y : origin_.z);
      c[a] = std::min(CellCoord(points[i][a], o), dims_[a] - 1);
    }
    const uint32_t cell_index = static_cast<uint32_t>((c[2] * dims_[1] + c[1]) * dims_[0] + c[0]);
    cell_of_[i] = cell_index;
    ++cell_start_[cell_index + 1];
  }
  for (size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
  index_.resize(n);
  position_.resize(n);
  // cell_start_[c] is used as the fill cursor of cell c, then shifted back
  for (size_t i = 0; i < points.size(); ++i) {
    if (cell_of_[i] == kExcluded) continue;
    const uint32_t slot = cell_start_[cell_of_[i]]++;
    index_[slot] = static_cast<uint32_t>(i);
    position_[slot] = points[i];
  }
  for (size_t c = cell_count; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
}

void CommGraph::Build(std::span<const Vec3> positions, std::span<const uint8_t> include,
                      double range_m) {
  BuildLists(positions, include, range_m, offsets_, adjacency_);
  built_range_m_ = -1.0;  // any candidate lists of Update are stale now
}

void CommGraph::Update(std::span<const Vec3> positions, std::span<const uint8_t> include,
                       double range_m, double skin_m) {
  const size_t n = positions.size();
  // the candidates stay valid while no included point has moved skin/2 since they were built
  // and no point has joined: then every pair within R now was within R + skin then
  bool valid = built_range_m_ == range_m && built_skin_m_ == skin_m && built_at_.size() == n;
  const double limit2 = 0.25 * skin_m * skin_m;
  for (size_t i = 0; valid && i < n; ++i) {
    if (!Included(include, i)) continue;
    valid = built_include_[i] != 0 && SquaredNorm(positions[i] - built_at_[i]) <= limit2;
  }
  if (!valid) {
    BuildLists(positions, include, range_m + skin_m, candidate_offsets_, candidates_);
    built_at_.assign(positions.begin(), positions.end());
    built_include_.resize(n);
    for (size_t i = 0; i < n; ++i) built_include_[i] = Included(include, i) ? 1 : 0;
    built_range_m_ = range_m;
    built_skin_m_ = skin_m;
  }

  // exact graph: the candidates (sorted) filtered by the current distances and inclusion
  const double r2 = range_m * range_m;
  offsets_.resize(n + 1);
  offsets_[0] = 0;
  adjacency_.resize(candidates_.size());
  uint32_t* out = adjacency_.data();
  size_t m = 0;
  for (size_t i = 0; i < n; ++i) {
    if (Included(include, i)) {
      const Vec3 p = positions[i];
      for (uint32_t c = candidate_offsets_[i]; c < candidate_offsets_[i + 1]; ++c) {
        const uint32_t j = candidates_[c];
        out[m] = j;
        m += (Included(include, j) && SquaredNorm(positions[j] - p) <= r2) ? 1 : 0;
      }
    }
    offsets_[i + 1] = static_cast<uint32_t>(m);
  }
  adjacency_.resize(m);
}

void CommGraph::BuildLists(std::span<const Vec3> positions, std::span<const uint8_t> include,
                           double range_m, std::vector<uint32_t>& offsets,
                           std::vector<uint32_t>& adjacency) {
  grid_.Build(positions, include, range_m);
  const size_t n = positions.size();
  scratch_start_.resize(n + 1);
  offsets.assign(n + 1, 0);

  // query in cell order (cache friendly), each list sorted by index; scratch_ is a buffer
  // whose first `used` entries are filled
  const std::span<const uint32_t> order = grid_.cell_order();
  const std::span<const Vec3> ordered = grid_.cell_positions();
  size_t used = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    const uint32_t i = order[k];
    const size_t begin = used;
    used = grid_.AppendWithin(ordered[k], range_m, scratch_, used);
    // the list holds i itself (distance 0): sort, then drop it
    const auto first = scratch_.begin() + static_cast<std::ptrdiff_t>(begin);
    const auto last = scratch_.begin() + static_cast<std::ptrdiff_t>(used);
    SortSmall(first, last);
    std::copy(std::lower_bound(first, last, i) + 1, last, std::lower_bound(first, last, i));
    --used;
    scratch_start_[i] = static_cast<uint32_t>(begin);
    offsets[i + 1] = static_cast<uint32_t>(used - begin);
  }

  // CSR in index order: prefix sums of the degrees, then copy each list
  for (size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  adjacency.resize(offsets[n]);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t degree = offsets[i + 1] - offsets[i];
    std::copy_n(scratch_.begin() + scratch_start_[i], degree, adjacency.begin() + offsets[i]);
  }
}

void CommGraph::BuildBruteForce(std::span<const Vec3> positions, std::span<const uint8_t> include,
                                double range_m) {
  const double r2 = range_m * range_m;
  built_range_m_ = -1.0;
  offsets_.resize(positions.size() + 1);
  adjacency_.clear();
  offsets_[0] = 0;
  for (size_t i = 0; i < positions.size(); ++i) {
    if (Included(include, i)) {
      for (size_t j = 0; j < positions.size(); ++j) {
        if (j != i && Included(include, j) && SquaredNorm(positions[j] - positions[i]) <= r2) {
          adjacency_.push_back(static_cast<uint32_t>(j));
        }
      }
    }
    offsets_[i + 1] = static_cast<uint32_t>(adjacency_.size());
  }
}

void CommGraph::Links(std::vector<std::pair<uint32_t, uint32_t>>& links) const {
  links.clear();
  for (uint32_t i = 0; i < size(); ++i) {
    for (uint32_t j : Neighbours(i)) {
      if (j > i) links.emplace_back(i, j);
    }
  }
}

}  // namespace swarm3d::engine
