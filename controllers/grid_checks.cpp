#include "controllers/grid_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "controllers/avoidance.h"

namespace swarm3d::controllers {
namespace {

using engine::kPi;
/// VertexKey holds 21 bits per coordinate, signed.
constexpr double kMaxVerticesPerAxis = double(1 << 20);

/// A number as a message shows it (%g, or 3 significant digits).
std::string Num(double v, int digits = 6) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

/// How many distinct values the vertices' coordinate takes along axis (0, 1, 2).
size_t DistinctAlong(const Lattice& lattice, const std::vector<VertexIndex>& vertices, int axis,
                     double resolution_m) {
  std::vector<double> values;
  values.reserve(vertices.size());
  for (const VertexIndex& v : vertices) values.push_back(lattice.Position(v)[axis]);
  std::sort(values.begin(), values.end());
  size_t distinct = values.empty() ? 0 : 1;
  for (size_t i = 1; i < values.size(); ++i) {
    if (values[i] - values[i - 1] > resolution_m) ++distinct;
  }
  return distinct;
}

}  // namespace

double GridCellVolume(GridKind kind, double sensing_range_m) {
  const double r = sensing_range_m;
  return Lattice(kind, r).VolumetricQuotient() * 4.0 / 3.0 * kPi * r * r * r;
}

double EstimatedGridVertices(GridKind kind, const engine::WorldConfig& world) {
  const double r = world.sensing.range_m;
  const engine::Vec3 size = world.region.Size();
  return (size.x + 2.0 * r) * (size.y + 2.0 * r) * (size.z + 2.0 * r) / GridCellVolume(kind, r);
}

void RequireSpanningNeighbourhood(GridKind kind, Neighbourhood neighbourhood) {
  if (Lattice(kind, 1.0).NeighbourhoodSpansSpace(neighbourhood)) return;
  throw ParamError("neighbourhood",
                   "the " + std::string(GridName(kind)) +
                       " grid's nearest neighbours are only the vertex above and the one below "
                       "(1.155 R_s, closer than the in-layer 1.414 R_s), so vehicles could never "
                       "leave their column; use face (its 8 neighbours) or index27");
}

void RequireUsableGrid(GridKind kind, const RunContext& run) {
  const engine::WorldConfig& w = run.world;
  const std::string grid(GridName(kind));
  const Lattice probe(kind, w.sensing.range_m, GridFrame{w.region.Center()});
  const double spacing_m = probe.VertexSpacing();
  RequireSafeSpacing("grid", "the grid's vertices (sensing.range R_s sets their spacing)",
                     spacing_m, w);
  const double estimate = EstimatedGridVertices(kind, w);
  if (!(estimate <= static_cast<double>(run.max_grid_vertices))) {
    throw ParamError("sensing.range",
                     "the " + grid + " grid of R_s = " + Num(w.sensing.range_m) + " m has about " +
                         Num(estimate, 3) + " vertices in the region, more than " +
                         "limits.grid_vertices = " + Num(double(run.max_grid_vertices), 3) +
                         "; raise sensing.range, shrink the region or raise the limit");
  }
  const engine::Vec3 size = w.region.Size();
  static constexpr const char* kAxes[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    if (size[axis] / spacing_m > kMaxVerticesPerAxis) {
      throw ParamError("sensing.range", "the grid's vertices, " + Num(spacing_m) +
                                            " m apart, are more than 2^20 along the region's " +
                                            kAxes[axis] + " side (" + Num(size[axis]) +
                                            " m); raise sensing.range or shrink the region");
    }
  }
  const std::vector<VertexIndex> inside = probe.VerticesIn(w.region, VertexSet::kInside);
  for (int axis = 0; axis < 3; ++axis) {
    if (DistinctAlong(probe, inside, axis, 1e-6 * spacing_m) < 2) {
      throw ParamError("sensing.range", "the " + grid + " grid's vertices are " + Num(spacing_m) +
                                            " m apart: fewer than two fit inside the region " +
                                            "along " + kAxes[axis] + " (" + Num(size[axis]) +
                                            " m); lower sensing.range or enlarge the region");
    }
  }
}

std::optional<ParamWarning> ConnectivityRemark(GridKind kind, const engine::WorldConfig& world) {
  const Lattice probe(kind, world.sensing.range_m);
  const double ratio = world.comms.range_m / world.sensing.range_m;
  if (ratio >= probe.RequiredCommRatio()) return std::nullopt;
  return ParamWarning{
      "comms.range",
      "R_c/R_s = " + Num(ratio, 4) + " is below the " + Num(probe.RequiredCommRatio(), 4) +
          " the " + std::string(GridName(kind)) +
          " grid needs for neighbouring vertices to be in range: the network may not connect"};
}

}  // namespace swarm3d::controllers
