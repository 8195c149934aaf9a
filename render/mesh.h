// Asset lookup and low-poly triangle meshes read from Wavefront OBJ files (the UAV and AUV
// models in assets/), flat-shaded for the instanced vehicle pass.
#pragma once

#include <string>
#include <vector>

namespace swarm3d::render {

/// The folder assets are read from: $SWARM3D_ASSETS if set, else the source tree's assets/.
std::string AssetDir();
/// Full path of an asset file; throws std::runtime_error naming the file when it is missing.
std::string AssetPath(const std::string& name);

/// A triangle soup with one face normal per vertex, in model units (x forward, z up).
struct Mesh {
  std::vector<float> positions;  ///< x, y, z per vertex, three vertices per triangle
  std::vector<float> normals;    ///< unit face normal per vertex
  int VertexCount() const { return static_cast<int>(positions.size() / 3); }
};

/// A coarser copy for vehicles drawn a few pixels long, by vertex clustering: the mesh's bounding
/// box is cut into cubes of 1/cells of its longest side, each cube's vertices merge at their mean,
/// and triangles that collapse (two corners in one cube) or repeat (the same three cubes) go.
/// Face normals are worked out again. A mesh that would lose every triangle comes back whole.
Mesh Simplified(const Mesh& mesh, int cells);

/// Reads the v and f records of an OBJ file (polygons fanned into triangles, other records
/// ignored); throws std::runtime_error naming the file and line on any error.
Mesh LoadObjMesh(const std::string& path);

}  // namespace swarm3d::render
