#include "engine/comm_graph.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>

namespace swarm3d::engine {

namespace {
constexpr uint32_t kExcluded = std::numeric_limits<uint32_t>::max();

bool Included(std::span<const uint8_t> include, size_t i) {
  return include.empty() || include[i] != 0;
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
  for (int a = 0; a < 3; ++a)
    dims_[a] = static_cast<int64_t>(std::floor(extent[a] * inv_cell_)) + 1;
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
  UseCsr(positions);
}

void CommGraph::UseCsr(std::span<const Vec3> positions) {
  const size_t n = offsets_.empty() ? 0 : offsets_.size() - 1;
  lists_ = adjacency_.data();
  list_begin_.resize(n);
  list_count_.resize(n);
  closest2_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    list_begin_[i] = offsets_[i];
    list_count_[i] = offsets_[i + 1] - offsets_[i];
    double closest2 = std::numeric_limits<double>::infinity();
    for (uint32_t a = offsets_[i]; a < offsets_[i + 1]; ++a)
      closest2 = std::min(closest2, SquaredNorm(positions[adjacency_[a]] - positions[i]));
    closest2_[i] = closest2;
  }
  edges_ = adjacency_.size() / 2;
}

void CommGraph::Update(std::span<const Vec3> positions, std::span<const uint8_t> include,
                       double range_m, double skin_m,
                       std::vector<std::pair<uint32_t, uint32_t>>* links, WorkerPool* pool,
                       bool closest) {
  // the per-point passes below write only their own slots: on the pool's threads when given
  auto each = [pool](size_t count, auto&& range) {
    if (pool == nullptr || count < kMinParallelCheap) {
      range(0, count);
    } else {
      pool->ForRanges(count, [&](unsigned, size_t begin, size_t end) { range(begin, end); });
    }
  };
  const size_t n = positions.size();
  // the candidates stay valid while no included point has moved skin/2 since they were built
  // and no point has joined: then every pair within R now was within R + skin then
  bool valid = built_range_m_ == range_m && built_skin_m_ == skin_m && built_at_.size() == n;
  if (valid) {
    const double limit2 = 0.25 * skin_m * skin_m;
    std::atomic<bool> moved{false};
    each(n, [&](size_t begin, size_t end) {
      for (size_t i = begin; i < end && !moved.load(std::memory_order_relaxed); ++i) {
        if (!Included(include, i)) continue;
        if (built_include_[i] == 0 || SquaredNorm(positions[i] - built_at_[i]) > limit2) {
          moved.store(true, std::memory_order_relaxed);
        }
      }
    });
    valid = !moved.load();
  }
  if (!valid) {
    BuildLists(positions, include, range_m + skin_m, candidate_offsets_, candidates_);
    built_at_.assign(positions.begin(), positions.end());
    built_include_.resize(n);
    for (size_t i = 0; i < n; ++i) built_include_[i] = Included(include, i) ? 1 : 0;
    built_range_m_ = range_m;
    built_skin_m_ = skin_m;
    // the candidate lists again, in cell order and naming cell slots, so the filter below
    // reads them in sequence and the neighbours' positions close together
    const std::span<const uint32_t> order = grid_.cell_order();
    slot_index_.assign(order.begin(), order.end());
    point_slot_.assign(n, kExcluded);
    for (uint32_t k = 0; k < slot_index_.size(); ++k) point_slot_[slot_index_[k]] = k;
    slot_offsets_.resize(slot_index_.size() + 1);
    slot_candidates_.resize(candidates_.size());
    uint32_t c = 0;
    for (size_t k = 0; k < slot_index_.size(); ++k) {
      slot_offsets_[k] = c;
      const uint32_t i = slot_index_[k];
      for (uint32_t d = candidate_offsets_[i]; d < candidate_offsets_[i + 1]; ++d) {
        slot_candidates_[c++] = point_slot_[candidates_[d]];
      }
    }
    slot_offsets_[slot_index_.size()] = c;
  }

  // gather the current positions and inclusion into cell order: one random read per point
  const size_t slots = slot_index_.size();
  slot_points_.resize(slots);
  each(slots, [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k) {
      const uint32_t i = slot_index_[k];
      slot_points_[k] = {positions[i], i, Included(include, i) ? 1u : 0u};
    }
  });

  // exact graph: each point's candidates (sorted by index) filtered by the current distances
  // and inclusion, swept in cell order; the kept ones are packed at the front of each list,
  // and those after the point itself (its links, j > i) and the closest one found on the way
  const double r2 = range_m * range_m;
  constexpr double kNone = std::numeric_limits<double>::infinity();
  kept_.resize(slot_candidates_.size());
  kept_count_.resize(slots);
  later_count_.resize(slots);
  slot_closest2_.resize(slots);
  // (the closest only when asked: its running minimum is a chain of dependent instructions
  // through every candidate, a third of the filter's time)
  auto filter = [&](auto with_closest, size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k) {
      uint32_t kept = 0, later = 0;
      uint64_t closest_bits = ~uint64_t{0};
      const SlotPoint self = slot_points_[k];
      if (self.include != 0) {
        const uint32_t base = slot_offsets_[k];
        for (uint32_t c = base; c < slot_offsets_[k + 1]; ++c) {
          const SlotPoint& other = slot_points_[slot_candidates_[c]];
          kept_[base + kept] = other.index;
          const double d2 = SquaredNorm(other.position - self.position);
          const uint32_t keep = (other.include != 0 && d2 <= r2) ? 1 : 0;
          kept += keep;
          later += other.index > self.index ? keep : 0;
          if constexpr (decltype(with_closest)::value) {
            // as unsigned integers, squared distances (≥ 0) order as the doubles do; a
            // candidate not kept counts as all ones. An integer minimum is a short chain
            const uint64_t bits = std::bit_cast<uint64_t>(d2) | (uint64_t{0} - (1 - keep));
            closest_bits = std::min(closest_bits, bits);
          }
        }
      }
      kept_count_[k] = kept;
      later_count_[k] = later;
      slot_closest2_[k] =
          closest_bits == ~uint64_t{0} ? kNone : std::bit_cast<double>(closest_bits);
    }
  };
  each(slots, [&](size_t begin, size_t end) {
    if (closest) {
      filter(std::true_type{}, begin, end);
    } else {
      filter(std::false_type{}, begin, end);
    }
  });

  // each point's list stays where the filter packed it; only where it starts, its length and
  // (for the links) the prefix sums of the later counts are written, in index order
  lists_ = kept_.data();
  list_begin_.resize(n);
  list_count_.resize(n);
  closest2_.resize(n);
  if (links != nullptr) link_offsets_.resize(n + 1);
  size_t m = 0, e = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t k = point_slot_[i];
    const bool in_grid = k != kExcluded;
    list_begin_[i] = in_grid ? slot_offsets_[k] : 0;
    list_count_[i] = in_grid ? kept_count_[k] : 0;
    closest2_[i] = in_grid ? slot_closest2_[k] : kNone;
    m += list_count_[i];
    if (links != nullptr) {
      link_offsets_[i] = static_cast<uint32_t>(e);
      e += in_grid ? later_count_[k] : 0;
    }
  }
  edges_ = m / 2;
  if (links == nullptr) return;
  link_offsets_[n] = static_cast<uint32_t>(e);
  links->resize(e);
  each(n, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const uint32_t first = link_offsets_[i], count = link_offsets_[i + 1] - first;
      const uint32_t* tail = lists_ + list_begin_[i] + list_count_[i] - count;
      auto out = links->begin() + first;
      for (uint32_t t = 0; t < count; ++t) *out++ = {static_cast<uint32_t>(i), tail[t]};
    }
  });
}

void CommGraph::BuildLists(std::span<const Vec3> positions, std::span<const uint8_t> include,
                           double range_m, std::vector<uint32_t>& offsets,
                           std::vector<uint32_t>& adjacency) {
  grid_.Build(positions, include, range_m);
  const size_t n = positions.size();
  const std::span<const uint32_t> order = grid_.cell_order();

  // each pair once, in cell order (cache friendly): the later points of each slot's half shell
  scratch_start_.resize(order.size() + 1);
  size_t used = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    scratch_start_[k] = static_cast<uint32_t>(used);
    used = grid_.AppendLaterWithin(k, range_m, scratch_, used);
  }
  scratch_start_[order.size()] = static_cast<uint32_t>(used);

  // degrees, then their prefix sums as the CSR offsets
  offsets.assign(n + 1, 0);
  for (size_t k = 0; k < order.size(); ++k) {
    offsets[order[k] + 1] += scratch_start_[k + 1] - scratch_start_[k];
    for (uint32_t s = scratch_start_[k]; s < scratch_start_[k + 1]; ++s) ++offsets[scratch_[s] + 1];
  }
  for (size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];

  // both directions of every pair into unsorted lists; then the transpose of those lists,
  // filled in ascending sender order, holds every list sorted (the graph is symmetric)
  unsorted_.resize(offsets[n]);
  cursor_.assign(offsets.begin(), offsets.end() - 1);
  for (size_t k = 0; k < order.size(); ++k) {
    const uint32_t i = order[k];
    for (uint32_t s = scratch_start_[k]; s < scratch_start_[k + 1]; ++s) {
      const uint32_t j = scratch_[s];
      unsorted_[cursor_[i]++] = j;
      unsorted_[cursor_[j]++] = i;
    }
  }
  adjacency.resize(offsets[n]);
  std::copy(offsets.begin(), offsets.end() - 1, cursor_.begin());
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t s = offsets[j]; s < offsets[j + 1]; ++s) adjacency[cursor_[unsorted_[s]]++] = j;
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
  UseCsr(positions);
}

void CommGraph::Links(std::vector<std::pair<uint32_t, uint32_t>>& links) const {
  // the j > i part of each sorted list is its tail
  links.resize(edge_count());
  auto out = links.begin();
  for (uint32_t i = 0; i < size(); ++i) {
    const std::span<const uint32_t> list = Neighbours(i);
    for (auto j = std::upper_bound(list.begin(), list.end(), i); j != list.end(); ++j)
      *out++ = {i, *j};
  }
}

}  // namespace swarm3d::engine
