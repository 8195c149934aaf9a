#include "controllers/shape_formation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "controllers/grid_checks.h"

namespace swarm3d::controllers {
namespace {

using engine::Vec3;

/// Radius of a ball about the centre that holds the whole shape.
double BoundingRadius(const ShapeSpec& s) {
  switch (s.kind) {
    case ShapeKind::kSphere:
      return s.radius_m;
    case ShapeKind::kCuboid:
      return Norm(s.half_extents_m);
    case ShapeKind::kTorus:
      return s.major_radius_m + s.minor_radius_m;
    case ShapeKind::kEllipsoid:
      return std::max({s.semi_axes_m.x, s.semi_axes_m.y, s.semi_axes_m.z});
  }
  return 0.0;
}

const char* ShapeName(ShapeKind k) {
  switch (k) {
    case ShapeKind::kSphere:
      return "sphere";
    case ShapeKind::kCuboid:
      return "cuboid";
    case ShapeKind::kTorus:
      return "torus";
    case ShapeKind::kEllipsoid:
      return "ellipsoid";
  }
  return "";
}

Vec3 ListToVec(const ParamSet& set, const std::string& key) {
  const std::vector<double>& v = set.List(key);
  if (v.size() != 3 || v[0] <= 0.0 || v[1] <= 0.0 || v[2] <= 0.0) {
    throw ParamError(key, "expected three positive numbers");
  }
  return {v[0], v[1], v[2]};
}

}  // namespace

bool InsideShape(const ShapeSpec& s, const Vec3& p) {
  switch (s.kind) {
    case ShapeKind::kSphere:
      // (1) sphere: x² + y² + z² ≤ r²
      return SquaredNorm(p) <= s.radius_m * s.radius_m;
    case ShapeKind::kCuboid:
      // (2) cuboid: c_x1 ≤ x ≤ c_x2, ... centred on the origin
      return std::abs(p.x) <= s.half_extents_m.x && std::abs(p.y) <= s.half_extents_m.y &&
             std::abs(p.z) <= s.half_extents_m.z;
    case ShapeKind::kTorus: {
      // (3) the solid torus of x = (c + a cosθ) cosφ, y = (c + a cosθ) sinφ, z = a sinθ
      const double ring = std::hypot(p.x, p.y) - s.major_radius_m;
      return ring * ring + p.z * p.z <= s.minor_radius_m * s.minor_radius_m;
    }
    case ShapeKind::kEllipsoid: {
      // (4) the solid ellipsoid x²/a² + y²/b² + z²/c² ≤ 1
      const Vec3& a = s.semi_axes_m;
      return (p.x * p.x) / (a.x * a.x) + (p.y * p.y) / (a.y * a.y) + (p.z * p.z) / (a.z * a.z) <=
             1.0;
    }
  }
  return false;
}

std::vector<VertexIndex> ShapeVertices(const Lattice& lattice, const ShapeSpec& shape) {
  // a cell wider than the shape's bounding ball: its surface vertices are not on the box's faces
  const double r = BoundingRadius(shape) + lattice.sensing_range_m();
  const Vec3 o = lattice.frame().origin_m;
  const engine::Box ball{o - Vec3{r, r, r}, o + Vec3{r, r, r}};
  std::vector<VertexIndex> out;
  for (const VertexIndex& v : lattice.VerticesIn(ball, VertexSet::kInside)) {
    // From the index, not the world position: agents whose agreed origins differ by millimetres
    // must still pick the same vertices on the shape's surface (a sphere of radius 20 m on a
    // truncated-octahedral grid of R_s = 5 m has vertices exactly 20 m from its centre). The
    // factor keeps those surface vertices inside (the shapes' "≤") whatever the rounding.
    if (InsideShape(shape, lattice.LocalPosition(v) * (1.0 - 1e-12))) out.push_back(v);
  }
  return out;
}

Headline ShapeAlgorithm::HeadlineMetric() const {
  Headline headline = CoverageAlgorithm::HeadlineMetric();
  headline.thesis_x = std::numeric_limits<double>::quiet_NaN();
  headline.thesis_label.clear();
  return headline;
}

ShapeAlgorithm::ShapeAlgorithm(const SpreadParams& params, const ShapeSpec& shape,
                               const RunContext& run)
    : CoverageAlgorithm(
          params,
          [shape](const Lattice& lattice, const engine::Box& region) {
            // the shape's vertices that the region's walls let a vehicle reach
            std::vector<VertexIndex> vs = ShapeVertices(lattice, shape);
            std::erase_if(
                vs, [&](const VertexIndex& v) { return !region.Contains(lattice.Position(v)); });
            return vs;
          },
          run),
      shape_(shape) {}

bool ShapeAlgorithm::Full(const SpreadMeasures& m) const {
  if (m.vertices == 0 || m.spreading != m.live) return false;
  if (m.live <= m.vertices) return m.off_target == 0 && m.shared == 0;
  return m.occupied == m.vertices;
}

Summary ShapeAlgorithm::Summarize() const {
  Summary s = CoverageAlgorithm::Summarize();
  s.push_back({"shape", std::string(ShapeName(shape_.kind))});
  s.push_back({"off_shape_vehicles", static_cast<int64_t>(last().off_target)});
  return s;
}

namespace {

/// The shape the parameters describe; ParamError for one that is not a shape.
ShapeSpec ShapeFrom(const ParamSet& set) {
  ShapeSpec shape;
  const std::string& name = set.Choice("shape");
  if (name == "sphere")
    shape.kind = ShapeKind::kSphere;
  else if (name == "cuboid")
    shape.kind = ShapeKind::kCuboid;
  else if (name == "torus")
    shape.kind = ShapeKind::kTorus;
  else if (name == "ellipsoid")
    shape.kind = ShapeKind::kEllipsoid;
  else
    throw ParamError("shape", "unknown shape");
  shape.radius_m = set.Number("radius_m");
  shape.half_extents_m = ListToVec(set, "half_extents_m");
  shape.major_radius_m = set.Number("major_radius_m");
  shape.minor_radius_m = set.Number("minor_radius_m");
  shape.semi_axes_m = ListToVec(set, "semi_axes_m");
  if (shape.kind == ShapeKind::kTorus && shape.minor_radius_m >= shape.major_radius_m) {
    throw ParamError("minor_radius_m", "must be below major_radius_m (a ring torus)");
  }
  return shape;
}

}  // namespace

AlgorithmInfo ShapeAlgorithmInfo() {
  AlgorithmInfo info;
  info.name = "shape";
  info.doc = "form a sphere, cuboid, solid torus or ellipsoid on grid vertices (ch. 2.4, St1-St3)";
  for (ParamSpec& p : SpreadParamSpecs()) {
    if (p.key != "set") info.params.push_back(std::move(p));
  }
  info.params.push_back(ChoiceSpec(
      "shape", "sphere", "the shape, centred on the agreed grid origin in the agreed frame",
      {"sphere", "cuboid", "torus", "ellipsoid"}));
  const auto positive = [](std::string key, double def, std::string doc) {
    return NumberSpec(std::move(key), ParamKind::kNumber, def, std::move(doc), 0.0, true);
  };
  const auto list = [](std::string key, std::vector<double> def, std::string doc) {
    return Spec(std::move(key), ParamKind::kNumberList, std::move(def), std::move(doc));
  };
  const ShapeSpec d;
  info.params.push_back(positive("radius_m", d.radius_m, "sphere radius, m"));
  info.params.push_back(list("half_extents_m", {20, 15, 10}, "cuboid half extents [a, b, c], m"));
  info.params.push_back(positive("major_radius_m", d.major_radius_m, "torus ring radius c, m"));
  info.params.push_back(positive("minor_radius_m", d.minor_radius_m, "torus tube radius a, m"));
  info.params.push_back(list("semi_axes_m", {25, 18, 12}, "ellipsoid semi-axes [a, b, c], m"));
  info.make = [](const ParamSet& set, const RunContext& run) -> std::unique_ptr<Algorithm> {
    ParamSet full = set;
    full.Set("set", std::string("inside"));
    SpreadParams params = SpreadParamsFrom(full);
    params.lossy_links = run.world.comms.loss > 0.0;
    params.agree_orientation = true;
    const ShapeSpec shape = ShapeFrom(set);
    RequireUsableGrid(params.grid, run);
    // the shape's vertices are enumerated over its bounding ball: it must fit the region, and
    // the ball's vertices the work limit
    const double r = BoundingRadius(shape);
    const double half_diagonal_m = 0.5 * Norm(run.world.region.Size());
    if (!(r <= half_diagonal_m)) {
      throw ParamError("shape", std::string("the ") + ShapeName(shape.kind) + " reaches " +
                                    std::to_string(r) +
                                    " m from its centre, beyond the region "
                                    "(half its diagonal is " +
                                    std::to_string(half_diagonal_m) + " m)");
    }
    const double rs = run.world.sensing.range_m;
    const double ball_vertices = std::pow(2.0 * (r + rs), 3) / GridCellVolume(params.grid, rs);
    if (!(ball_vertices <= static_cast<double>(run.max_grid_vertices))) {
      throw ParamError("sensing.range", "the shape's bounding ball holds about " +
                                            std::to_string(static_cast<long long>(ball_vertices)) +
                                            " grid vertices, more than limits.grid_vertices");
    }
    return std::make_unique<ShapeAlgorithm>(params, shape, run);
  };
  // remarks: the grid's network, and how many vertices the shape has for the vehicles
  info.remarks = [](const ParamSet& set, const RunContext& run) {
    const ShapeSpec shape = ShapeFrom(set);
    const engine::WorldConfig& w = run.world;
    std::vector<ParamWarning> remarks;
    ParamSet full = set;
    full.Set("set", std::string("inside"));
    const GridKind grid = SpreadParamsFrom(full).grid;
    if (auto remark = ConnectivityRemark(grid, w)) remarks.push_back(*remark);
    const Lattice probe(grid, w.sensing.range_m, GridFrame{w.placement.box.Center()});
    const size_t vertices = ShapeVertices(probe, shape).size();
    if (vertices < w.vehicle_count) {
      remarks.push_back({"shape", std::string("the ") + ShapeName(shape.kind) + " has about " +
                                      std::to_string(vertices) + " vertices for " +
                                      std::to_string(w.vehicle_count) +
                                      " vehicles; the extra vehicles cannot sit on distinct "
                                      "vertices inside it"});
    }
    return remarks;
  };
  return info;
}

}  // namespace swarm3d::controllers
