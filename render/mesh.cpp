#include "render/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace swarm3d::render {

namespace {

using Point = std::array<double, 3>;

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error("render: mesh " + path + ":" + std::to_string(line) + ": " + what);
}

void AddTriangle(Mesh& mesh, const Point& a, const Point& b, const Point& c) {
  // counter-clockwise faces: the normal is (b − a) × (c − a)
  const Point u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const Point w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  Point n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len < 1e-12) return;  // degenerate faces add nothing visible
  for (double& x : n) x /= len;
  for (const Point* p : {&a, &b, &c}) {
    for (int i = 0; i < 3; ++i) {
      mesh.positions.push_back(static_cast<float>((*p)[static_cast<size_t>(i)]));
      mesh.normals.push_back(static_cast<float>(n[static_cast<size_t>(i)]));
    }
  }
}

}  // namespace

Mesh Simplified(const Mesh& mesh, int cells) {
  const size_t n = mesh.positions.size() / 3;
  if (n == 0 || cells < 1) return mesh;
  Point lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (size_t v = 0; v < n; ++v) {
    for (size_t i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], static_cast<double>(mesh.positions[3 * v + i]));
      hi[i] = std::max(hi[i], static_cast<double>(mesh.positions[3 * v + i]));
    }
  }
  const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-12}) / cells;
  // each vertex's cube, and each cube's mean position, in first-seen order
  std::map<std::array<int, 3>, size_t> cube_index;
  std::vector<Point> sums;
  std::vector<int> counts;
  std::vector<size_t> cube_of(n);
  for (size_t v = 0; v < n; ++v) {
    std::array<int, 3> key{};
    for (size_t i = 0; i < 3; ++i) {
      const int cube = static_cast<int>(std::floor((mesh.positions[3 * v + i] - lo[i]) / side));
      key[i] = std::clamp(cube, 0, cells - 1);  // the far faces belong to the last cube
    }
    const auto [it, added] = cube_index.emplace(key, sums.size());
    if (added) {
      sums.push_back({0, 0, 0});
      counts.push_back(0);
    }
    cube_of[v] = it->second;
    for (size_t i = 0; i < 3; ++i) sums[it->second][i] += mesh.positions[3 * v + i];
    ++counts[it->second];
  }
  for (size_t c = 0; c < sums.size(); ++c) {
    for (double& x : sums[c]) x /= counts[c];
  }
  Mesh out;
  std::set<std::array<size_t, 3>> kept;  // cube triples, sorted, so a face and its twin count once
  for (size_t t = 0; t + 2 < n; t += 3) {
    const size_t a = cube_of[t], b = cube_of[t + 1], c = cube_of[t + 2];
    if (a == b || b == c || a == c) continue;
    std::array<size_t, 3> key{a, b, c};
    std::sort(key.begin(), key.end());
    if (!kept.insert(key).second) continue;
    AddTriangle(out, sums[a], sums[b], sums[c]);
  }
  return out.positions.empty() ? mesh : out;
}

std::string AssetDir() {
  const char* env = std::getenv("SWARM3D_ASSETS");
  if (env != nullptr && env[0] != '\0') return env;
  return SWARM3D_ASSET_DIR;
}

std::string AssetPath(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(AssetDir()) / name;
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("render: asset file " + path.string() +
                             " not found (set SWARM3D_ASSETS to the folder holding " + name + ")");
  }
  return path.string();
}

Mesh LoadObjMesh(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("render: cannot open mesh file " + path);
  std::vector<Point> vertices;
  Mesh mesh;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream record(text);
    std::string tag;
    if (!(record >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      Point p{};
      if (!(record >> p[0] >> p[1] >> p[2])) Fail(path, line, "a vertex needs x y z");
      vertices.push_back(p);
    } else if (tag == "f") {
      // each corner is v, v/vt, v//vn or v/vt/vn; only v is used (normals are per face)
      std::vector<size_t> corners;
      std::string corner;
      while (record >> corner) {
        const long index = std::strtol(corner.c_str(), nullptr, 10);
        const long resolved = index < 0 ? static_cast<long>(vertices.size()) + index + 1 : index;
        if (resolved < 1 || resolved > static_cast<long>(vertices.size())) {
          Fail(path, line,
               "face refers to vertex " + corner + " of " + std::to_string(vertices.size()));
        }
        corners.push_back(static_cast<size_t>(resolved - 1));
      }
      if (corners.size() < 3) Fail(path, line, "a face needs at least 3 corners");
      for (size_t i = 1; i + 1 < corners.size(); ++i) {
        AddTriangle(mesh, vertices[corners[0]], vertices[corners[i]], vertices[corners[i + 1]]);
      }
    }
  }
  if (mesh.positions.empty()) throw std::runtime_error("render: mesh " + path + " has no faces");
  return mesh;
}

}  // namespace swarm3d::render
