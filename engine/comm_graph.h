// Neighbour search on a uniform grid: UniformGrid (counting-sorted cells over a point set) and
// CommGraph (every pair within a range, as sorted neighbour lists), both O(N) per build and
// allocation-free once their buffers have grown.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "engine/types.h"
#include "engine/worker_pool.h"

namespace swarm3d::engine {

/// Points bucketed into cubic cells (x fastest), each cell's points in ascending index order.
class UniformGrid {
 public:
  /// Buckets points[i] for every i with include[i] != 0 (an empty include means all) into cells
  /// of at least cell_m; the cell grows when the points' bounds would need more than ~2N cells.
  void Build(std::span<const Vec3> points, std::span<const uint8_t> include, double cell_m);

  /// Calls f(index, squared_distance) for every bucketed point within radius_m of p (inclusive).
  template <typename F>
  void ForEachWithin(const Vec3& p, double radius_m, F&& f) const;

  /// Writes the index of every bucketed point within radius_m of p (inclusive) into
  /// buffer[used, ...), growing buffer when needed (its size is a capacity, not a count);
  /// returns the new count of used entries.
  size_t AppendWithin(const Vec3& p, double radius_m, std::vector<uint32_t>& buffer,
                      size_t used) const;

  /// Writes the index of every bucketed point after slot k of cell order that is within
  /// radius_m of the point in slot k into buffer[used, ...), as AppendWithin; over all slots
  /// this lists every pair of points within radius_m exactly once (a half shell of cells).
  size_t AppendLaterWithin(size_t k, double radius_m, std::vector<uint32_t>& buffer,
                           size_t used) const;

  /// Number of points bucketed by the last Build.
  size_t size() const { return index_.size(); }
  /// Indices of the bucketed points in cell order (neighbouring points close together).
  std::span<const uint32_t> cell_order() const { return index_; }
  /// Their positions, in the same order.
  std::span<const Vec3> cell_positions() const { return position_; }

 private:
  static constexpr size_t kAll = ~size_t{0};
  int64_t CellCoord(double v, double origin) const;
  // calls f(begin, end) for each run of cell order that may hold points within radius_m of p;
  // with later_than = slot k of p, only the runs after k (its own row from k + 1, later rows)
  template <typename F>
  void ForEachRunWithin(const Vec3& p, double radius_m, F&& f, size_t later_than = kAll) const;
  // appends the points of [begin, end) within r2 of p to buffer[used, ...), branch-free
  size_t AppendRun(const Vec3& p, double r2, uint32_t begin, uint32_t end,
                   std::vector<uint32_t>& buffer, size_t used) const;

  Vec3 origin_;
  double inv_cell_ = 1.0;
  int64_t dims_[3] = {0, 0, 0};
  std::vector<uint32_t> cell_start_;  // cells + 1 prefix offsets into index_/position_
  std::vector<uint32_t> index_;       // point indices in cell order
  std::vector<Vec3> position_;        // their positions, in the same order (cache locality)
  std::vector<uint32_t> cell_of_;     // scratch: cell of each input point (or ~0 when excluded)
};

/// The communication graph: i and j are neighbours when both are included and |p_i − p_j| ≤ R.
class CommGraph {
 public:
  CommGraph() = default;
  // Neighbours point into the graph's own buffers: a copy would point into the original's
  CommGraph(const CommGraph&) = delete;
  CommGraph& operator=(const CommGraph&) = delete;
  CommGraph(CommGraph&&) = default;
  CommGraph& operator=(CommGraph&&) = default;

  /// Builds the graph with a uniform grid of cell R (counting sort into CSR), O(N).
  void Build(std::span<const Vec3> positions, std::span<const uint8_t> include, double range_m);
  /// The same graph as Build, from candidate lists (pairs within R + skin_m, built with the
  /// grid) that are reused while no point has moved more than skin_m/2 since they were built:
  /// a cheap O(N) filter on most calls when the points move little between calls. When links
  /// is given, it also receives the edges as Links would write them (in the same pass).
  /// With a pool, its per-point passes run on the pool's threads (the same graph for any count).
  /// closest: also find each point's closest neighbour (ClosestSquared).
  void Update(std::span<const Vec3> positions, std::span<const uint8_t> include, double range_m,
              double skin_m, std::vector<std::pair<uint32_t, uint32_t>>* links = nullptr,
              WorkerPool* pool = nullptr, bool closest = false);
  /// Builds the same graph by checking every pair, O(N²); for tests and benchmarks.
  void BuildBruteForce(std::span<const Vec3> positions, std::span<const uint8_t> include,
                       double range_m);

  /// Neighbours of point i, sorted by index (empty for an excluded point).
  std::span<const uint32_t> Neighbours(uint32_t i) const {
    return {lists_ + list_begin_[i], list_count_[i]};
  }
  /// Squared distance from point i to its closest neighbour (+∞ without one), at the positions
  /// the graph was last built or updated at; after an Update only when it was asked for
  /// (closest = true), +∞ otherwise.
  double ClosestSquared(uint32_t i) const { return closest2_[i]; }
  /// Number of points the graph was built over (included or not).
  uint32_t size() const { return static_cast<uint32_t>(list_begin_.size()); }
  /// Number of undirected edges.
  size_t edge_count() const { return edges_; }
  /// Writes every edge once as (i, j) with i < j, in ascending order, into links (reusing it).
  void Links(std::vector<std::pair<uint32_t, uint32_t>>& links) const;

 private:
  // builds sorted CSR lists of every pair within range_m with the grid
  void BuildLists(std::span<const Vec3> positions, std::span<const uint8_t> include, double range_m,
                  std::vector<uint32_t>& offsets, std::vector<uint32_t>& adjacency);

  // points Neighbours(i) at Build's CSR lists, with each point's closest neighbour at positions
  void UseCsr(std::span<const Vec3> positions);

  UniformGrid grid_;
  // Neighbours(i) = lists_[list_begin_[i], + list_count_[i]): Build's CSR (adjacency_), or the
  // lists Update's filter packed in place (kept_)
  const uint32_t* lists_ = nullptr;
  std::vector<uint32_t> list_begin_;
  std::vector<uint32_t> list_count_;
  std::vector<double> closest2_;
  size_t edges_ = 0;
  std::vector<uint32_t> offsets_;  // Build's CSR: adjacency_[offsets_[i], offsets_[i+1])
  std::vector<uint32_t> adjacency_;
  std::vector<uint32_t> scratch_;        // each pair once: later neighbours of each cell slot
  std::vector<uint32_t> scratch_start_;  // where cell slot k's list starts in scratch_
  std::vector<uint32_t> unsorted_;       // CSR lists in the order the pairs were found
  std::vector<uint32_t> cursor_;         // fill position of each list
  // Update's candidates: pairs within range + skin at the positions built_at_
  std::vector<uint32_t> candidate_offsets_;
  std::vector<uint32_t> candidates_;
  std::vector<Vec3> built_at_;
  std::vector<uint8_t> built_include_;
  std::vector<uint32_t> slot_index_;       // point index of each cell slot of the candidates' grid
  std::vector<uint32_t> point_slot_;       // cell slot of each point (~0 when not in the grid)
  std::vector<uint32_t> slot_offsets_;     // the candidate lists by cell slot (CSR) ...
  std::vector<uint32_t> slot_candidates_;  // ... naming cell slots, each list sorted by index
  // a point in cell order: what the filter reads of a candidate, in one cache line
  struct SlotPoint {
    Vec3 position;     // current
    uint32_t index;    // point index
    uint32_t include;  // currently included (1) or not (0)
  };
  std::vector<SlotPoint> slot_points_;
  std::vector<uint32_t> kept_;          // filtered lists (point indices), at slot_offsets_
  std::vector<uint32_t> kept_count_;    // length of each filtered list
  std::vector<uint32_t> later_count_;   // of them, the indices after the slot's own point
  std::vector<double> slot_closest2_;   // squared distance to the closest kept one
  std::vector<uint32_t> link_offsets_;  // where each point's links (j > i) start
  double built_range_m_ = -1.0;
  double built_skin_m_ = 0.0;
};

template <typename F>
void UniformGrid::ForEachRunWithin(const Vec3& p, double radius_m, F&& f, size_t later_than) const {
  if (index_.empty()) return;
  const double r2 = radius_m * radius_m;
  const double cell = 1.0 / inv_cell_;
  int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    const double o = a == 0 ? origin_.x : (a == 1 ? origin_.y : origin_.z);
    lo[a] = CellCoord(p[a] - radius_m, o);
    hi[a] = CellCoord(p[a] + radius_m, o);
    if (hi[a] < 0 || lo[a] >= dims_[a]) return;
    if (lo[a] < 0) lo[a] = 0;
    if (hi[a] >= dims_[a]) hi[a] = dims_[a] - 1;
  }
  // the row of slot later_than: rows before it are skipped, its own row starts after the slot
  int64_t own_row = -1;
  if (later_than != kAll) {
    own_row = (std::min(CellCoord(p.z, origin_.z), dims_[2] - 1) * dims_[1] +
               std::min(CellCoord(p.y, origin_.y), dims_[1] - 1)) *
              dims_[0];
  }
  // slice the ball row by row: a row of x cells is contiguous in cell order, and only the x
  // cells the ball reaches in that row are scanned
  for (int64_t z = lo[2]; z <= hi[2]; ++z) {
    const double z0 = origin_.z + static_cast<double>(z) * cell;
    const double dz = std::max({0.0, z0 - p.z, p.z - (z0 + cell)});
    for (int64_t y = lo[1]; y <= hi[1]; ++y) {
      const int64_t row = (z * dims_[1] + y) * dims_[0];
      if (row < own_row) continue;
      const double y0 = origin_.y + static_cast<double>(y) * cell;
      const double dy = std::max({0.0, y0 - p.y, p.y - (y0 + cell)});
      const double rest2 = r2 - dy * dy - dz * dz;
      if (rest2 < 0.0) continue;
      const double half_x = std::sqrt(rest2);
      const int64_t x_lo = std::max(lo[0], CellCoord(p.x - half_x, origin_.x));
      const int64_t x_hi = std::min(hi[0], CellCoord(p.x + half_x, origin_.x));
      if (x_lo > x_hi) continue;
      const uint32_t end = cell_start_[static_cast<size_t>(row + x_hi + 1)];
      const uint32_t begin = row == own_row ? static_cast<uint32_t>(later_than + 1)
                                            : cell_start_[static_cast<size_t>(row + x_lo)];
      if (begin < end) f(begin, end);
    }
  }
}

template <typename F>
void UniformGrid::ForEachWithin(const Vec3& p, double radius_m, F&& f) const {
  const double r2 = radius_m * radius_m;
  ForEachRunWithin(p, radius_m, [&](uint32_t begin, uint32_t end) {
    for (uint32_t k = begin; k < end; ++k) {
      const double d2 = SquaredNorm(position_[k] - p);
      if (d2 <= r2) f(index_[k], d2);
    }
  });
}

inline size_t UniformGrid::AppendRun(const Vec3& p, double r2, uint32_t begin, uint32_t end,
                                     std::vector<uint32_t>& buffer, size_t used) const {
  if (buffer.size() < used + (end - begin)) buffer.resize(2 * (used + (end - begin)));
  // branch-free: write every candidate, keep it only when it is within range
  uint32_t* dst = buffer.data();
  for (uint32_t k = begin; k < end; ++k) {
    dst[used] = index_[k];
    used += SquaredNorm(position_[k] - p) <= r2 ? 1 : 0;
  }
  return used;
}

inline size_t UniformGrid::AppendWithin(const Vec3& p, double radius_m,
                                        std::vector<uint32_t>& buffer, size_t used) const {
  const double r2 = radius_m * radius_m;
  ForEachRunWithin(p, radius_m, [&](uint32_t begin, uint32_t end) {
    used = AppendRun(p, r2, begin, end, buffer, used);
  });
  return used;
}

inline size_t UniformGrid::AppendLaterWithin(size_t k, double radius_m,
                                             std::vector<uint32_t>& buffer, size_t used) const {
  const double r2 = radius_m * radius_m;
  const Vec3 p = position_[k];
  ForEachRunWithin(
      p, radius_m,
      [&](uint32_t begin, uint32_t end) { used = AppendRun(p, r2, begin, end, buffer, used); }, k);
  return used;
}

inline int64_t UniformGrid::CellCoord(double v, double origin) const {
  const double c = (v - origin) * inv_cell_;
  // clamp far outside values before converting, so the cast is always defined
  if (c < -1.0) return -1;
  if (c > 1.0e15) return static_cast<int64_t>(1.0e15);
  // floor without a libm call: truncate, then step down for negative fractions
  const auto t = static_cast<int64_t>(c);
  return t - (c < static_cast<double>(t) ? 1 : 0);
}

}  // namespace swarm3d::engine
