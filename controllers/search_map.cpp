// A search agent's map of the common grid: the vertex set it searches, the vertices it knows
// visited, and how maps from neighbours merge into it (thesis ch. 3, "visited" knowledge).
#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "controllers/grid_search.h"

namespace swarm3d::controllers {
namespace {

// origins closer than this fraction of R_s index the same vertices (no key conversion needed)
constexpr double kSameGridFraction = 0.1;

}  // namespace

bool GridPrecedes(uint32_t id_a, const Vec3& a, uint32_t id_b, const Vec3& b) {
  return std::tie(id_a, a.x, a.y, a.z) < std::tie(id_b, b.x, b.y, b.z);
}

void SearchAgent::FreezeGrid() {
  lattice_ = Lattice(config_.grid, context_.sensing_range_m, GridFrame{grid_seed_m_});
  region_keys_.clear();
  for (const VertexIndex& v : lattice_.VerticesIn(context_.region, config_.vertex_set)) {
    region_keys_.push_back(VertexKey(v));
  }
  std::sort(region_keys_.begin(), region_keys_.end());
  visited_.assign(region_keys_.size(), 0);
  visited_count_ = 0;
  gap_keys_.clear();
  gap_visited_.clear();
  widened_ = false;
  if (config_.vertex_set == VertexSet::kInside) {
    for (const VertexIndex& v : lattice_.VerticesIn(context_.region, VertexSet::kCovering)) {
      const uint64_t key = VertexKey(v);
      if (!std::binary_search(region_keys_.begin(), region_keys_.end(), key)) {
        gap_keys_.push_back(key);
      }
    }
    std::sort(gap_keys_.begin(), gap_keys_.end());
  }
  grid_fixed_ = true;
}

void SearchAgent::Widen() {
  // V ∩ M does not cover M: near the walls a point can be farther than R_s from every vertex
  // inside. Once those are all visited, the cells beyond them (visited at the point of the
  // region nearest their vertex) are searched too, so every point a target can be at is seen.
  std::vector<uint64_t> keys = region_keys_;
  keys.insert(keys.end(), gap_keys_.begin(), gap_keys_.end());
  std::sort(keys.begin(), keys.end());
  std::vector<uint8_t> visited(keys.size(), 0);
  size_t count = 0;
  for (size_t n = 0; n < keys.size(); ++n) {
    const auto old = RegionIndex(keys[n]);
    visited[n] = old ? visited_[*old] : static_cast<uint8_t>(gap_visited_.count(keys[n]));
    count += visited[n];
  }
  region_keys_ = std::move(keys);
  visited_ = std::move(visited);
  visited_count_ = count;
  gap_keys_.clear();
  gap_visited_.clear();
  widened_ = true;
}

void SearchAgent::Rebase(const Vec3& seed_m, uint32_t grid_id) {
  // the consensus ends within the agreement tolerance, not exactly: agents that froze a few
  // centimetres apart take the standing grid bit for bit, so every vertex set and goal agrees.
  // What the agent knows moves with it, vertex by vertex (the same point on the new grid).
  const Lattice before = lattice_;
  std::vector<uint64_t> known;
  for (size_t n = 0; n < region_keys_.size(); ++n) {
    if (visited_[n]) known.push_back(region_keys_[n]);
  }
  known.insert(known.end(), gap_visited_.begin(), gap_visited_.end());
  const bool widened = widened_;
  grid_seed_m_ = seed_m;
  grid_id_ = grid_id;
  FreezeGrid();
  if (widened) Widen();
  const auto moved = [&](uint64_t key) {
    return VertexKey(lattice_.Nearest(before.Position(VertexFromKey(key))));
  };
  for (uint64_t key : known) MarkVisited(moved(key));
  for (uint64_t& key : arrivals_) key = moved(key);
  current_ = lattice_.Nearest(before.Position(current_));
  goal_m_ = GoalFor(current_);
}

bool SearchAgent::Merge(const SearchMessage& message) {
  for (const KnownTarget& t : message.targets) known_targets_.emplace(t.id.value, t.position_m);
  if (!config_.use_grid || !grid_fixed_ || !message.grid_fixed) return false;
  const bool theirs_first =
      GridPrecedes(message.grid_id, message.grid_seed_m, grid_id_, grid_seed_m_);
  // the same grid up to a small offset, or shifted by a lattice vector: the standing one is
  // taken exactly, and then the sender's keys name this agent's vertices
  const Vec3 offset_m =
      message.grid_seed_m - lattice_.Position(lattice_.Nearest(message.grid_seed_m));
  if (Norm(offset_m) < kSameGridFraction * context_.sensing_range_m) {
    const Lattice theirs(config_.grid, context_.sensing_range_m, GridFrame{message.grid_seed_m});
    if (theirs_first) Rebase(message.grid_seed_m, message.grid_id);
    if (config_.share_visited) {
      for (uint64_t key : message.visited) {
        MarkVisited(VertexKey(lattice_.Nearest(theirs.Position(VertexFromKey(key)))));
      }
    }
    return false;
  }
  // another grid: the lower grid id (then the lower seed) stands, the other adopts it and
  // starts its visited map afresh from the sender's (snapping its own would mark cells nobody
  // searched)
  if (!theirs_first) return false;
  grid_seed_m_ = message.grid_seed_m;
  grid_id_ = message.grid_id;
  FreezeGrid();
  ++adoptions_;
  if (config_.share_visited) {
    for (uint64_t key : message.visited) MarkVisited(key);
  }
  return true;
}

std::optional<size_t> SearchAgent::RegionIndex(uint64_t key) const {
  auto it = std::lower_bound(region_keys_.begin(), region_keys_.end(), key);
  if (it == region_keys_.end() || *it != key) return std::nullopt;
  return static_cast<size_t>(it - region_keys_.begin());
}

void SearchAgent::MarkVisited(uint64_t key) {
  if (const auto n = RegionIndex(key); n && !visited_[*n]) {
    visited_[*n] = 1;
    ++visited_count_;
    if (visited_count_ == region_keys_.size() && !gap_keys_.empty()) Widen();
  } else if (!n && std::binary_search(gap_keys_.begin(), gap_keys_.end(), key)) {
    gap_visited_.insert(key);
  }
}

}  // namespace swarm3d::controllers
