// Asset lookup (compiled-in folder, SWARM3D_ASSETS override, clear errors) and OBJ loading.
#include "render/mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace swarm3d::render {
namespace {

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarm3d_mesh_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string ErrorOf(const std::string& path) {
  try {
    LoadObjMesh(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(MeshTest, ShippedMeshesLoadWithUnitNormals) {
  for (const char* name : {"uav.obj", "auv.obj"}) {
    const Mesh mesh = LoadObjMesh(AssetPath(name));
    EXPECT_GT(mesh.VertexCount(), 100) << name;
    EXPECT_EQ(mesh.VertexCount() % 3, 0);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    size_t nose = 0;
    for (size_t i = 0; i < mesh.normals.size(); i += 3) {
      const double n = std::sqrt(mesh.normals[i] * mesh.normals[i] +
                                 mesh.normals[i + 1] * mesh.normals[i + 1] +
                                 mesh.normals[i + 2] * mesh.normals[i + 2]);
      EXPECT_NEAR(n, 1.0, 1e-5);
      if (mesh.positions[i] > mesh.positions[nose]) nose = i;
    }
    // the furthest point along +x (the centreline) is the nose tip, on the axis, at x = 1
    EXPECT_NEAR(mesh.positions[nose], 1.0f, 1e-4) << name;
    EXPECT_LT(std::abs(mesh.positions[nose + 1]), 0.05f) << name;
    EXPECT_LT(std::abs(mesh.positions[nose + 2]), 0.1f) << name;
  }
}

TEST(MeshTest, PolygonsAreFannedAndNegativeIndicesResolve) {
  const auto path = (TempDir("fan") / "quad.obj").string();
  std::ofstream(path) << "# a unit quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                         "f 1//1 2//1 3//1 4//1\nf -4 -3 -2\n";
  const Mesh mesh = LoadObjMesh(path);
  EXPECT_EQ(mesh.VertexCount(), 9);
  EXPECT_FLOAT_EQ(mesh.normals[2], 1.0f);
}

// the bounding box of a mesh's positions: min x y z, max x y z
std::array<float, 6> Bounds(const Mesh& mesh) {
  std::array<float, 6> b{1e30f, 1e30f, 1e30f, -1e30f, -1e30f, -1e30f};
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    b[i % 3] = std::min(b[i % 3], mesh.positions[i]);
    b[3 + i % 3] = std::max(b[3 + i % 3], mesh.positions[i]);
  }
  return b;
}

TEST(MeshTest, SimplifiedMeshesAreCoarserAndKeepTheirExtent) {
  for (const char* name : {"uav.obj", "auv.obj"}) {
    const Mesh mesh = LoadObjMesh(AssetPath(name));
    const Mesh coarse = Simplified(mesh, 8);
    EXPECT_GT(coarse.VertexCount(), 30) << name;  // still a vehicle, not a blob
    EXPECT_LT(coarse.VertexCount(), mesh.VertexCount() / 2) << name;
    EXPECT_EQ(coarse.VertexCount() % 3, 0);
    ASSERT_EQ(coarse.normals.size(), coarse.positions.size());
    for (size_t i = 0; i < coarse.normals.size(); i += 3) {
      const float* n = coarse.normals.data() + i;
      EXPECT_NEAR(std::hypot(n[0], n[1], n[2]), 1.0, 1e-5);
    }
    // merged vertices sit at their cube's mean: inside the original box, and the length (nose
    // to tail, one cube at most lost at each end) nearly kept
    const auto full = Bounds(mesh), cut = Bounds(coarse);
    const float cube = (full[3] - full[0]) / 8;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(cut[k], full[k] - 1e-5f) << name;
      EXPECT_LE(cut[3 + k], full[3 + k] + 1e-5f) << name;
    }
    EXPECT_GT(cut[3] - cut[0], full[3] - full[0] - 2 * cube) << name;
  }
}

TEST(MeshTest, SimplifiedKeepsWhatFitsItsCubesAndDropsTwins) {
  const auto dir = TempDir("simplify");
  // a unit cube's six faces, and the top face again turned over: at 4 cubes a side no corner
  // shares a cube, so the cube stays as it is and the twin goes
  std::ofstream(dir / "cube.obj")
      << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
         "f 4 3 2 1\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\nf 5 8 7 6\n";
  const Mesh cube = LoadObjMesh((dir / "cube.obj").string());
  ASSERT_EQ(cube.VertexCount(), 14 * 3);
  const Mesh kept = Simplified(cube, 4);
  EXPECT_EQ(kept.VertexCount(), 12 * 3);
  EXPECT_EQ(Bounds(kept), Bounds(cube));
  // a vertex on the box's far side is in the last cube, not one past it: here the second
  // triangle's two far corners share a cube and it goes, the first stays
  std::ofstream(dir / "far.obj") << "v 0 0 0\nv 0.5 0 0\nv 0 0.5 0\nv 1 1 0\nv 0.9 1 0\n"
                                    "f 1 2 3\nf 1 4 5\n";
  const Mesh far = LoadObjMesh((dir / "far.obj").string());
  ASSERT_EQ(far.VertexCount(), 6);
  EXPECT_EQ(Simplified(far, 4).VertexCount(), 3);
  // one cube for everything: nothing would be left, so the mesh comes back whole
  EXPECT_EQ(Simplified(cube, 1).VertexCount(), cube.VertexCount());
}

TEST(MeshTest, BadFilesNameFileAndLine) {
  const auto dir = TempDir("bad");
  const auto path = (dir / "bad.obj").string();
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nf 1 2 7\n";
  const std::string error = ErrorOf(path);
  EXPECT_NE(error.find(path + ":3"), std::string::npos) << error;
  EXPECT_NE(ErrorOf((dir / "none.obj").string()).find("none.obj"), std::string::npos);
}

TEST(MeshTest, MissingAssetNamesTheFileAndEnvOverridesTheFolder) {
  const auto dir = TempDir("assets");
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  ASSERT_EQ(setenv("SWARM3D_ASSETS", dir.c_str(), 1), 0);
  EXPECT_EQ(AssetPath("tri.obj"), (dir / "tri.obj").string());
  try {
    AssetPath("uav.obj");
    ADD_FAILURE() << "no error for a missing asset";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "uav.obj").string()), std::string::npos);
  }
  unsetenv("SWARM3D_ASSETS");
  EXPECT_NO_THROW(AssetPath("uav.obj"));
}

}  // namespace
}  // namespace swarm3d::render
