// Formation configurations of thesis ch. 6: the slot offsets (X_i, Y_i, Z_i) in the formation
// frame (x along the agreed heading, z up), the configuration graph g of ch. 6.4, and the frame.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "controllers/params.h"
#include "engine/rng.h"
#include "engine/types.h"

namespace swarm3d::controllers {

/// An undirected edge (i < j) of the configuration graph g.
using SlotEdge = std::pair<uint32_t, uint32_t>;

/// The slots of a configuration C and its (connected) configuration graph g.
struct FormationConfig {
  std::vector<engine::Vec3> slots_m;             ///< (X_i, Y_i, Z_i) in the formation frame, metres
  std::vector<SlotEdge> edges;                   ///< g, each edge i < j, sorted
  std::vector<std::vector<uint32_t>> adjacency;  ///< neighbours of each slot, ascending
};

/// An orthonormal frame whose x axis is a heading (yaw ψ, pitch θ): x = c(ψ, θ) (eq. 2),
/// y = (−sinψ, cosψ, 0) (the unit B of eq. 18), z = x × y (up for level flight).
struct FormationFrame {
  engine::Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};

  static FormationFrame FromHeading(double yaw_rad, double pitch_rad);
  /// World vector of frame components.
  engine::Vec3 ToWorld(const engine::Vec3& local) const {
    return x * local.x + y * local.y + z * local.z;
  }
  /// Frame components of a world vector.
  engine::Vec3 ToLocal(const engine::Vec3& world) const {
    return {engine::Dot(world, x), engine::Dot(world, y), engine::Dot(world, z)};
  }
};

/// `edge` configuration: n slots on a line abreast (along the frame's y), centred, spacing apart.
std::vector<engine::Vec3> LineSlots(uint32_t n, double spacing_m);
/// Regular tetrahedron of the given edge length, centred on its centroid, one face level.
std::vector<engine::Vec3> TetrahedronSlots(double edge_m);
/// n points uniform in a centred cube of side extent_m, each at least min_spacing_m from the
/// others (rejection sampling); empty when that many attempts all fail.
std::vector<engine::Vec3> RandomSlots(uint32_t n, double min_spacing_m, double extent_m,
                                      engine::Rng& rng);

/// Edges between slots closer than radius_m, sorted.
std::vector<SlotEdge> EdgesWithin(const std::vector<engine::Vec3>& slots_m, double radius_m);
/// The smallest radius that makes EdgesWithin connected (the longest edge of a minimum
/// spanning tree), slightly enlarged so that edge is included; 0 for fewer than two slots.
double ConnectingRadius(const std::vector<engine::Vec3>& slots_m);
/// True when the graph on n vertices is connected (n ≤ 1 counts as connected).
bool IsConnected(uint32_t n, const std::vector<SlotEdge>& edges);
/// True when slot_of assigns each of the n slots to exactly one vehicle.
bool IsPermutation(const std::vector<uint32_t>& slot_of, uint32_t n);

/// The parameter specs of a configuration (configuration, slots, spacing_m, random_extent_m,
/// graph_edges, graph_radius_m), shared by the formation algorithm's schema.
std::vector<ParamSpec> FormationConfigParams();
/// Builds the configuration for n vehicles from validated params; the random one draws from
/// Rng(seed, trial, StreamKind::kScenario, 0). Throws ParamError naming the wrong key.
FormationConfig BuildFormationConfig(const ParamSet& params, uint32_t n, uint64_t seed,
                                     uint64_t trial);

}  // namespace swarm3d::controllers
