// Load-time checks shared by the algorithms that work on a grid of ch. 2 (coverage, shapes,
// grid and Lévy search): the grid their R_s builds over the region must be one the vehicles can
// hold, one the run can afford, and one whose network can connect.
#pragma once

#include <optional>

#include "controllers/algorithm.h"
#include "controllers/lattice.h"
#include "controllers/params.h"

namespace swarm3d::controllers {

/// The volume of one Voronoi cell of the grid of R_s, m³.
double GridCellVolume(GridKind kind, double sensing_range_m);

/// The number of vertices a grid of R_s has in (about) the region: its volume grown by R_s on
/// every side over one Voronoi cell's volume.
double EstimatedGridVertices(GridKind kind, const engine::WorldConfig& world);

/// Throws ParamError when the grid of the run's R_s over its region
///  - has vertices closer than the vehicles' safety distance (key grid);
///  - has more vertices than run.max_grid_vertices (key sensing.range; the limit is
///    limits.grid_vertices), or more than a vertex key can index along an axis;
///  - has fewer than two vertices inside the region along an axis (key sensing.range): one
///    vertex is not a grid, and a goal on it is met at once.
void RequireUsableGrid(GridKind kind, const RunContext& run);

/// Throws ParamError (key neighbourhood) when moves to the neighbourhood's vertices cannot reach
/// every vertex: the hexagonal prism's nearest shell is its vertical pair only.
void RequireSpanningNeighbourhood(GridKind kind, Neighbourhood neighbourhood);

/// A remark when R_c/R_s is below what the grid needs for neighbouring vertices to be in range
/// (the thesis's connectivity condition), else nothing.
std::optional<ParamWarning> ConnectivityRemark(GridKind kind, const engine::WorldConfig& world);

}  // namespace swarm3d::controllers
