// The four space-filling grids of thesis ch. 2: lattice bases, exact nearest vertices, neighbour
// shells and region vertex sets, all computed in the lattice frame and rotated by the GridFrame.
#include "controllers/lattice.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include "engine/rng.h"

namespace swarm3d::controllers {
namespace {

using engine::Vec3;

using engine::kPi;
constexpr int64_t kKeyBias = int64_t{1} << 20;
constexpr uint64_t kKeyMask = (uint64_t{1} << 21) - 1;

/// Lattice basis in units of R_s: position = i·b[0] + j·b[1] + k·b[2] (lattice frame).
using Basis = std::array<Vec3, 3>;

Basis UnitBasis(GridKind kind) {
  switch (kind) {
    case GridKind::kTruncatedOctahedron: {
      // BCC after Alam & Haas: ((2a+c)d, (2b+c)d, c·d), d = 2R_s/√5 (thesis eq. of V_1)
      const double d = 2.0 / std::sqrt(5.0);
      return {Vec3{2 * d, 0, 0}, Vec3{0, 2 * d, 0}, Vec3{d, d, d}};
    }
    case GridKind::kCube: {
      const double s = 2.0 / std::sqrt(3.0);
      return {Vec3{s, 0, 0}, Vec3{0, s, 0}, Vec3{0, 0, s}};
    }
    case GridKind::kHexagonalPrism: {
      // triangular layers: hexagon circumradius √(2/3) R_s, spacing √2 R_s, layer height 2R_s/√3
      const double a = std::sqrt(2.0);
      return {Vec3{a, 0, 0}, Vec3{a / 2, a * std::sqrt(3.0) / 2, 0},
              Vec3{0, 0, 2.0 / std::sqrt(3.0)}};
    }
    case GridKind::kRhombicDodecahedron:
      // FCC of cube side 2R_s, primitive basis of nearest neighbours at √2 R_s
      return {Vec3{1, 1, 0}, Vec3{1, 0, 1}, Vec3{0, 1, 1}};
  }
  return {};
}

Vec3 Combine(const Basis& b, double i, double j, double k) {
  return b[0] * i + b[1] * j + b[2] * k;
}

/// Rows of the inverse basis, so fractional index = (rows · p).
Basis InverseRows(const Basis& b) {
  const Vec3 c0 = Cross(b[1], b[2]);
  const Vec3 c1 = Cross(b[2], b[0]);
  const Vec3 c2 = Cross(b[0], b[1]);
  const double det = Dot(b[0], c0);
  return {c0 / det, c1 / det, c2 / det};
}

double Determinant(const Basis& b) { return Dot(b[0], Cross(b[1], b[2])); }

/// Largest face-neighbour distance in units of R_s: the Voronoi-relevant shell.
double FaceShellRadius(GridKind kind) {
  switch (kind) {
    case GridKind::kTruncatedOctahedron:
      return 4.0 / std::sqrt(5.0);
    case GridKind::kCube:
      return 2.0 / std::sqrt(3.0);
    case GridKind::kHexagonalPrism:
      return std::sqrt(2.0);
    case GridKind::kRhombicDodecahedron:
      return std::sqrt(2.0);
  }
  return 0.0;
}

struct Offsets {
  std::vector<VertexIndex> face, nearest, index27;
};

/// Neighbour offsets of one grid, sorted by (distance, index) so the order is fixed.
Offsets BuildOffsets(GridKind kind) {
  const Basis b = UnitBasis(kind);
  struct Candidate {
    double dist;
    VertexIndex v;
  };
  std::vector<Candidate> all;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = -2; k <= 2; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        all.push_back({Norm(Combine(b, i, j, k)), VertexIndex{i, j, k}});
      }
  std::sort(all.begin(), all.end(), [](const Candidate& x, const Candidate& y) {
    if (std::abs(x.dist - y.dist) > 1e-9) return x.dist < y.dist;
    return x.v < y.v;
  });
  Offsets out;
  const double face_r = FaceShellRadius(kind) + 1e-9;
  const double nearest_r = all.front().dist + 1e-9;
  for (const Candidate& c : all) {
    if (c.dist <= face_r) out.face.push_back(c.v);
    // the closest shell; the hexagonal prism's is its 2 vertical neighbours (layer height
    // 2R_s/√3 ≈ 1.155 R_s, closer than the in-layer √2 R_s)
    if (c.dist <= nearest_r) out.nearest.push_back(c.v);
    if (std::abs(c.v.i) <= 1 && std::abs(c.v.j) <= 1 && std::abs(c.v.k) <= 1) {
      out.index27.push_back(c.v);
    }
  }
  std::sort(out.index27.begin(), out.index27.end());
  return out;
}

const Offsets& OffsetsOf(GridKind kind) {
  static const std::array<Offsets, 4> table = {
      BuildOffsets(GridKind::kTruncatedOctahedron), BuildOffsets(GridKind::kCube),
      BuildOffsets(GridKind::kHexagonalPrism), BuildOffsets(GridKind::kRhombicDodecahedron)};
  return table[static_cast<size_t>(kind)];
}

/// Nearest point of the cubic lattice side·Z³ + shift (per-coordinate rounding is exact there).
Vec3 RoundCoset(const Vec3& p, double side, const Vec3& shift) {
  auto r = [&](double v, double s) { return std::round((v - s) / side) * side + s; };
  return {r(p.x, shift.x), r(p.y, shift.y), r(p.z, shift.z)};
}

/// The nearest among cubic cosets; the first coset wins ties.
Vec3 NearestOfCosets(const Vec3& p, double side, std::span<const Vec3> shifts) {
  Vec3 best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const Vec3& s : shifts) {
    const Vec3 c = RoundCoset(p, side, s);
    const double d2 = SquaredNorm(c - p);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return best;
}

VertexIndex RoundIndex(const Basis& inv, const Vec3& p) {
  return {static_cast<int32_t>(std::lround(Dot(inv[0], p))),
          static_cast<int32_t>(std::lround(Dot(inv[1], p))),
          static_cast<int32_t>(std::lround(Dot(inv[2], p)))};
}

/// Exact nearest vertex in the lattice frame, p in units of R_s.
VertexIndex NearestLocal(GridKind kind, const Vec3& p) {
  const Basis b = UnitBasis(kind);
  const Basis inv = InverseRows(b);
  switch (kind) {
    case GridKind::kTruncatedOctahedron: {
      // BCC = two cubic cosets of side 2d
      const double d = 2.0 / std::sqrt(5.0);
      const std::array<Vec3, 2> shifts = {Vec3{0, 0, 0}, Vec3{d, d, d}};
      return RoundIndex(inv, NearestOfCosets(p, 2 * d, shifts));
    }
    case GridKind::kCube:
      return RoundIndex(inv, p);
    case GridKind::kHexagonalPrism: {
      // a product lattice: nearest layer times the nearest point of the triangular lattice,
      // found among the 3×3 index cells around the rounded fractional position
      const double u = Dot(inv[0], p), v = Dot(inv[1], p);
      const int32_t k = static_cast<int32_t>(std::lround(Dot(inv[2], p)));
      const int32_t i0 = static_cast<int32_t>(std::lround(u));
      const int32_t j0 = static_cast<int32_t>(std::lround(v));
      VertexIndex best{i0, j0, k};
      double best_d2 = std::numeric_limits<double>::infinity();
      for (int32_t di = -1; di <= 1; ++di)
        for (int32_t dj = -1; dj <= 1; ++dj) {
          const Vec3 q = b[0] * (i0 + di) + b[1] * (j0 + dj);
          const double dx = q.x - p.x, dy = q.y - p.y;
          const double d2 = dx * dx + dy * dy;
          if (d2 < best_d2) {
            best_d2 = d2;
            best = {i0 + di, j0 + dj, k};
          }
        }
      return best;
    }
    case GridKind::kRhombicDodecahedron: {
      // FCC = four cubic cosets of side 2
      const std::array<Vec3, 4> shifts = {Vec3{0, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 0, 1},
                                          Vec3{0, 1, 1}};
      return RoundIndex(inv, NearestOfCosets(p, 2.0, shifts));
    }
  }
  return {};
}

/// Squared distance from p to the box (0 inside).
double SquaredDistanceToBox(const engine::Box& box, const Vec3& p) {
  return SquaredNorm(p - box.Clamp(p));
}

/// Whether the convex set {x : n_m·x ≤ c_m} (unit normals, metres) has a point, by enumerating
/// the corners of three planes (exact for bounded sets; ours are, the box being among them).
bool Feasible(std::span<const Vec3> n, std::span<const double> c, double tol_m) {
  const size_t count = n.size();
  for (size_t p = 0; p < count; ++p)
    for (size_t q = p + 1; q < count; ++q) {
      const Vec3 pq = Cross(n[p], n[q]);
      for (size_t r = q + 1; r < count; ++r) {
        const double det = Dot(pq, n[r]);
        if (std::abs(det) < 1e-9) continue;
        // cramer's rule for the corner where the three planes meet
        const Vec3 x = (Cross(n[q], n[r]) * c[p] + Cross(n[r], n[p]) * c[q] + pq * c[r]) / det;
        bool ok = true;
        for (size_t m = 0; m < count && ok; ++m) ok = Dot(n[m], x) <= c[m] + tol_m;
        if (ok) return true;
      }
    }
  return false;
}

}  // namespace

uint64_t VertexKey(const VertexIndex& v) {
  const auto pack = [](int32_t x) { return static_cast<uint64_t>(x + kKeyBias) & kKeyMask; };
  return (pack(v.i) << 42) | (pack(v.j) << 21) | pack(v.k);
}

VertexIndex VertexFromKey(uint64_t key) {
  const auto unpack = [](uint64_t x) {
    return static_cast<int32_t>(static_cast<int64_t>(x & kKeyMask) - kKeyBias);
  };
  return {unpack(key >> 42), unpack(key >> 21), unpack(key)};
}

Lattice::Lattice(GridKind kind, double sensing_range_m, const GridFrame& frame)
    : kind_(kind), sensing_range_m_(sensing_range_m), frame_(frame) {
  // R = Rz(yaw)·Ry(pitch): the lattice x axis becomes the centreline of (yaw, pitch), eq. 2
  const double cy = std::cos(frame.yaw_rad), sy = std::sin(frame.yaw_rad);
  const double cp = std::cos(frame.pitch_rad), sp = std::sin(frame.pitch_rad);
  const double r[3][3] = {{cy * cp, -sy, cy * sp}, {sy * cp, cy, sy * sp}, {-sp, 0.0, cp}};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) rot_[a][b] = r[a][b];
}

Vec3 Lattice::LocalPosition(const VertexIndex& v) const {
  return Combine(UnitBasis(kind_), v.i, v.j, v.k) * sensing_range_m_;
}

Vec3 Lattice::Position(const VertexIndex& v) const {
  const Vec3 l = LocalPosition(v);
  return frame_.origin_m + Vec3{rot_[0][0] * l.x + rot_[0][1] * l.y + rot_[0][2] * l.z,
                                rot_[1][0] * l.x + rot_[1][1] * l.y + rot_[1][2] * l.z,
                                rot_[2][0] * l.x + rot_[2][1] * l.y + rot_[2][2] * l.z};
}

VertexIndex Lattice::Nearest(const Vec3& p) const {
  const Vec3 d = (p - frame_.origin_m) / sensing_range_m_;
  // world → lattice frame is the transpose of rot_
  const Vec3 l{rot_[0][0] * d.x + rot_[1][0] * d.y + rot_[2][0] * d.z,
               rot_[0][1] * d.x + rot_[1][1] * d.y + rot_[2][1] * d.z,
               rot_[0][2] * d.x + rot_[1][2] * d.y + rot_[2][2] * d.z};
  return NearestLocal(kind_, l);
}

std::vector<VertexIndex> Lattice::Neighbours(const VertexIndex& v, Neighbourhood n) const {
  const Offsets& o = OffsetsOf(kind_);
  const std::vector<VertexIndex>& offs =
      n == Neighbourhood::kFace ? o.face : (n == Neighbourhood::kNearest ? o.nearest : o.index27);
  std::vector<VertexIndex> out;
  out.reserve(offs.size());
  for (const VertexIndex& d : offs) out.push_back({v.i + d.i, v.j + d.j, v.k + d.k});
  return out;
}

bool Lattice::NeighbourhoodSpansSpace(Neighbourhood n) const {
  // three linearly independent offsets among the neighbours (their Gram determinant ≠ 0)
  const std::vector<VertexIndex> offsets = Neighbours(VertexIndex{}, n);
  for (size_t a = 0; a < offsets.size(); ++a)
    for (size_t b = a + 1; b < offsets.size(); ++b)
      for (size_t c = b + 1; c < offsets.size(); ++c) {
        const Vec3 x = Position(offsets[a]) - Position(VertexIndex{});
        const Vec3 y = Position(offsets[b]) - Position(VertexIndex{});
        const Vec3 z = Position(offsets[c]) - Position(VertexIndex{});
        if (std::abs(Dot(x, Cross(y, z))) > 1e-9 * Norm(x) * Norm(y) * Norm(z)) return true;
      }
  return false;
}

int Lattice::NeighbourCount(Neighbourhood n) const {
  return static_cast<int>(Neighbours(VertexIndex{}, n).size());
}

std::vector<VertexIndex> Lattice::VerticesIn(const engine::Box& region, VertexSet set) const {
  const double rs = sensing_range_m_;
  const double margin = set == VertexSet::kCovering ? rs : 0.0;
  // index bounds: the index is linear in position, so its extremes over the (grown) box are at
  // the box's corners
  const Basis inv = InverseRows(UnitBasis(kind_));
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::numeric_limits<double>::infinity();
    hi[a] = -lo[a];
  }
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 w{(corner & 1) ? region.max.x + margin : region.min.x - margin,
                 (corner & 2) ? region.max.y + margin : region.min.y - margin,
                 (corner & 4) ? region.max.z + margin : region.min.z - margin};
    const Vec3 d = (w - frame_.origin_m) / rs;
    const Vec3 l{rot_[0][0] * d.x + rot_[1][0] * d.y + rot_[2][0] * d.z,
                 rot_[0][1] * d.x + rot_[1][1] * d.y + rot_[2][1] * d.z,
                 rot_[0][2] * d.x + rot_[1][2] * d.y + rot_[2][2] * d.z};
    for (int a = 0; a < 3; ++a) {
      const double f = Dot(inv[a], l);
      lo[a] = std::min(lo[a], f);
      hi[a] = std::max(hi[a], f);
    }
  }
  // the cell's half-spaces (x − v)·e ≤ |e|²/2 over the face neighbours e, in world units
  std::vector<Vec3> cell_normals;
  for (const VertexIndex& e : Neighbours(VertexIndex{}, Neighbourhood::kFace)) {
    cell_normals.push_back(Position(e) - frame_.origin_m);
  }
  const double eps = 1e-7 * rs;
  std::vector<VertexIndex> out;
  for (int32_t i = static_cast<int32_t>(std::floor(lo[0])) - 1;
       i <= static_cast<int32_t>(std::ceil(hi[0])) + 1; ++i)
    for (int32_t j = static_cast<int32_t>(std::floor(lo[1])) - 1;
         j <= static_cast<int32_t>(std::ceil(hi[1])) + 1; ++j)
      for (int32_t k = static_cast<int32_t>(std::floor(lo[2])) - 1;
           k <= static_cast<int32_t>(std::ceil(hi[2])) + 1; ++k) {
        const VertexIndex v{i, j, k};
        const Vec3 p = Position(v);
        if (set == VertexSet::kInside) {
          // V ∩ M with M closed (a vertex on the boundary counts)
          if (region.Contains(p, -eps)) out.push_back(v);
          continue;
        }
        const double d2 = SquaredDistanceToBox(region, p);
        if (d2 == 0.0) {
          out.push_back(v);
          continue;
        }
        // a cell lies inside the ball of its circumradius R_s, so farther vertices cannot meet M
        if (d2 > rs * rs * (1.0 + 1e-9)) continue;
        // exact: does the cell meet the box in more than a face (both shrunk by eps)?
        std::vector<Vec3> normals;
        std::vector<double> offsets;
        const auto add = [&](const Vec3& unit, double offset_m) {
          normals.push_back(unit);
          offsets.push_back(offset_m - eps);
        };
        for (const Vec3& e : cell_normals) {
          add(Normalized(e), Dot(Normalized(e), p) + 0.5 * Norm(e));
        }
        add({1, 0, 0}, region.max.x);
        add({-1, 0, 0}, -region.min.x);
        add({0, 1, 0}, region.max.y);
        add({0, -1, 0}, -region.min.y);
        add({0, 0, 1}, region.max.z);
        add({0, 0, -1}, -region.min.z);
        if (Feasible(normals, offsets, 1e-3 * eps)) out.push_back(v);
      }
  return out;
}

double Lattice::VolumetricQuotient() const {
  // cell volume |det B| over the circumsphere volume (4/3)π R_s³, both in units of R_s
  return std::abs(Determinant(UnitBasis(kind_))) / (4.0 / 3.0 * kPi);
}

double Lattice::RequiredCommRatio() const { return FaceShellRadius(kind_); }

double Lattice::VertexSpacing() const {
  const VertexIndex v = Nearest(frame_.origin_m);
  double spacing = std::numeric_limits<double>::infinity();
  for (const VertexIndex& u : Neighbours(v, Neighbourhood::kIndex27)) {
    spacing = std::min(spacing, engine::Distance(Position(u), Position(v)));
  }
  return spacing;
}

std::vector<GridTableRow> CompareGrids(const engine::Box& region, double sensing_range_m,
                                       VertexSet set, uint32_t offsets, uint64_t seed) {
  const GridFrame frame{region.Center(), 0.0, 0.0};
  std::vector<GridTableRow> rows;
  for (GridKind kind : {GridKind::kTruncatedOctahedron, GridKind::kCube, GridKind::kHexagonalPrism,
                        GridKind::kRhombicDodecahedron}) {
    const Lattice lattice(kind, sensing_range_m, frame);
    GridTableRow row;
    row.kind = kind;
    row.vertices = lattice.VerticesIn(region, set).size();
    row.volumetric_quotient = lattice.VolumetricQuotient();
    row.required_comm_ratio = lattice.RequiredCommRatio();
    rows.push_back(row);
  }
  for (GridTableRow& row : rows) {
    row.ratio_to_truncated_octahedron =
        rows.front().vertices == 0
            ? 0.0
            : static_cast<double>(row.vertices) / static_cast<double>(rows.front().vertices);
  }
  if (offsets == 0) return rows;
  // the same random origins for every grid; sums of counts, squares and ratios to TO
  engine::Rng rng(seed, 0, engine::StreamKind::kEvaluator, 1);
  std::vector<double> sum(rows.size(), 0.0), sum2(rows.size(), 0.0), ratio(rows.size(), 0.0);
  for (uint32_t k = 0; k < offsets; ++k) {
    const GridFrame origin{rng.InBox(region), 0.0, 0.0};
    double to_count = 0.0;
    for (size_t g = 0; g < rows.size(); ++g) {
      const double count = static_cast<double>(
          Lattice(rows[g].kind, sensing_range_m, origin).VerticesIn(region, set).size());
      if (g == 0) to_count = count;
      sum[g] += count;
      sum2[g] += count * count;
      ratio[g] += to_count > 0.0 ? count / to_count : 0.0;
    }
  }
  const double n = offsets;
  for (size_t g = 0; g < rows.size(); ++g) {
    rows[g].vertices_mean = sum[g] / n;
    rows[g].vertices_sd =
        std::sqrt(std::max(0.0, (sum2[g] - sum[g] * sum[g] / n) / std::max(1.0, n - 1.0)));
    rows[g].ratio_mean = ratio[g] / n;
  }
  return rows;
}

std::string_view GridName(GridKind kind) {
  switch (kind) {
    case GridKind::kTruncatedOctahedron:
      return "truncated_octahedron";
    case GridKind::kCube:
      return "cube";
    case GridKind::kHexagonalPrism:
      return "hexagonal_prism";
    case GridKind::kRhombicDodecahedron:
      return "rhombic_dodecahedron";
  }
  return "";
}

bool ParseGridKind(std::string_view name, GridKind& kind) {
  for (GridKind k : {GridKind::kTruncatedOctahedron, GridKind::kCube, GridKind::kHexagonalPrism,
                     GridKind::kRhombicDodecahedron}) {
    if (name == GridName(k)) {
      kind = k;
      return true;
    }
  }
  return false;
}

bool ParseNeighbourhood(std::string_view name, Neighbourhood& n) {
  if (name == "face")
    n = Neighbourhood::kFace;
  else if (name == "nearest")
    n = Neighbourhood::kNearest;
  else if (name == "index27")
    n = Neighbourhood::kIndex27;
  else
    return false;
  return true;
}

}  // namespace swarm3d::controllers
