// Forming a given 3D shape on grid vertices (thesis ch. 2.4): St1 consensus on the grid origin
// and frame (eqs. cons1, cons2, "common"), St2 a move to the closest grid vertex inside the
// shape, St3 random spreading (eq. "random coverage") inside it.
#pragma once

#include <memory>
#include <vector>

#include "controllers/coverage.h"
#include "controllers/lattice.h"
#include "controllers/registry.h"

namespace swarm3d::controllers {

enum class ShapeKind { kSphere, kCuboid, kTorus, kEllipsoid };

/// A shape in the agreed frame: centred on the grid origin, axes along the lattice axes.
struct ShapeSpec {
  ShapeKind kind = ShapeKind::kSphere;
  double radius_m = 20.0;                   ///< sphere: x² + y² + z² ≤ r²
  engine::Vec3 half_extents_m{20, 15, 10};  ///< cuboid: |x| ≤ a, |y| ≤ b, |z| ≤ c
  double major_radius_m = 20.0;             ///< solid torus: (√(x²+y²) − c)² + z² ≤ a²
  double minor_radius_m = 8.0;
  engine::Vec3 semi_axes_m{25, 18, 12};  ///< ellipsoid: x²/a² + y²/b² + z²/c² ≤ 1
};

/// Whether a point given in the shape's frame (relative to its centre) is inside the shape.
bool InsideShape(const ShapeSpec& shape, const engine::Vec3& local_m);
/// The vertices of lattice inside the shape centred on the lattice's origin, in its frame.
std::vector<VertexIndex> ShapeVertices(const Lattice& lattice, const ShapeSpec& shape);

/// The run-level shape algorithm: coverage's evaluator with the shape's success rule.
class ShapeAlgorithm : public CoverageAlgorithm {
 public:
  ShapeAlgorithm(const SpreadParams& params, const ShapeSpec& shape, const RunContext& run);
  Summary Summarize() const override;
  /// Occupancy over rounds; the thesis gives no step count for shapes to mark.
  Headline HeadlineMetric() const override;

 protected:
  /// Every vehicle on a distinct vertex inside the shape, or, with more vehicles than shape
  /// vertices, every shape vertex held.
  bool Full(const SpreadMeasures& m) const override;

 private:
  ShapeSpec shape_;
};

/// Name, parameter schema and factory of "shape".
AlgorithmInfo ShapeAlgorithmInfo();

}  // namespace swarm3d::controllers
