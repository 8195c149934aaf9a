#include "render/mesh.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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
          Fail(path, line, "face refers to vertex " + corner + " of " +
                               std::to_string(vertices.size()));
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
