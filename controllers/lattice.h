// The four space-filling grids of thesis ch. 2 (after Alam & Haas): truncated octahedral (BCC),
// cubic, hexagonal-prism and rhombic-dodecahedral (FCC), each sized so that its Voronoi cell's
// circumradius is R_s, placed by an origin and an orientation (yaw, pitch).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "engine/types.h"

namespace swarm3d::controllers {

enum class GridKind { kTruncatedOctahedron, kCube, kHexagonalPrism, kRhombicDodecahedron };
/// Which vertices count as neighbours: Voronoi face-adjacent cells (TO 14, cube 6, HP 8, RD 12),
/// only the closest shell (TO 8, cube 6, HP 2: the vertical pair, RD 12), or the 26-cell index
/// neighbourhood.
enum class Neighbourhood { kFace, kNearest, kIndex27 };
/// The thesis's V ∩ M (vertices inside the region), or every vertex whose cell meets the region.
enum class VertexSet { kInside, kCovering };

/// Where a grid sits: a vertex at origin, lattice axes rotated by yaw then pitch.
struct GridFrame {
  engine::Vec3 origin_m;
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
};

/// Integer lattice coordinates of a vertex.
struct VertexIndex {
  int32_t i = 0, j = 0, k = 0;
  friend bool operator==(const VertexIndex&, const VertexIndex&) = default;
  friend auto operator<=>(const VertexIndex&, const VertexIndex&) = default;
};

/// A 64-bit key of a vertex index (21 bits per coordinate), for hash sets and messages.
uint64_t VertexKey(const VertexIndex& v);
VertexIndex VertexFromKey(uint64_t key);

class Lattice {
 public:
  Lattice(GridKind kind, double sensing_range_m, const GridFrame& frame = {});

  GridKind kind() const { return kind_; }
  const GridFrame& frame() const { return frame_; }
  double sensing_range_m() const { return sensing_range_m_; }

  /// World position of a vertex.
  engine::Vec3 Position(const VertexIndex& v) const;
  /// Position of a vertex in the lattice's own frame (about its origin, before yaw and pitch):
  /// exact from the index alone, so every agent with the same R_s gets the same bits.
  engine::Vec3 LocalPosition(const VertexIndex& v) const;
  /// The vertex nearest p (exact, ties broken deterministically).
  VertexIndex Nearest(const engine::Vec3& p) const;
  /// Neighbours of v, in a fixed order.
  std::vector<VertexIndex> Neighbours(const VertexIndex& v, Neighbourhood n) const;
  /// Vertices of the region, in a fixed order (sorted by index).
  std::vector<VertexIndex> VerticesIn(const engine::Box& region, VertexSet set) const;

  /// Volume of one Voronoi cell / volume of the sphere of radius R_s.
  double VolumetricQuotient() const;
  /// Distance between the two closest vertices, m.
  double VertexSpacing() const;
  /// The smallest R_c/R_s for which neighbouring vertices (face-adjacent) are in range.
  double RequiredCommRatio() const;
  /// Number of neighbours of an interior vertex.
  int NeighbourCount(Neighbourhood n) const;
  /// Whether moves to neighbours can reach every vertex (three independent offsets): false only
  /// for the hexagonal prism's nearest shell, its vertical pair.
  bool NeighbourhoodSpansSpace(Neighbourhood n) const;

 private:
  GridKind kind_;
  double sensing_range_m_;
  GridFrame frame_;
  double rot_[3][3];  ///< lattice frame → world frame
};

/// One row of the grid comparison `swarm3d grids` prints (thesis Table comp1).
struct GridTableRow {
  GridKind kind = GridKind::kTruncatedOctahedron;
  uint64_t vertices = 0;
  double ratio_to_truncated_octahedron = 0.0;  ///< vertices / truncated-octahedral vertices
  double volumetric_quotient = 0.0;
  double required_comm_ratio = 0.0;  ///< R_c/R_s a connected network needs
  /// over the random offsets (when asked for): vertices' mean and standard deviation, and the
  /// mean of the per-offset ratio to the truncated octahedron's vertices
  double vertices_mean = 0.0, vertices_sd = 0.0, ratio_mean = 0.0;
};
/// The four grids over region, each axis-aligned with a vertex at the region's centre; with
/// offsets > 0 also over that many grid origins drawn uniformly in the region (as runs see the
/// grid: the agreed seed lands anywhere within a cell), the same origins for every grid.
std::vector<GridTableRow> CompareGrids(const engine::Box& region, double sensing_range_m,
                                       VertexSet set, uint32_t offsets = 0, uint64_t seed = 1);

std::string_view GridName(GridKind kind);
/// Parses "truncated_octahedron", "cube", "hexagonal_prism", "rhombic_dodecahedron".
bool ParseGridKind(std::string_view name, GridKind& kind);
bool ParseNeighbourhood(std::string_view name, Neighbourhood& n);  ///< face, nearest, index27

}  // namespace swarm3d::controllers
