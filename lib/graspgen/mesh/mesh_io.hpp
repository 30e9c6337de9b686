#pragma once
// Loading meshes with assimp (STL, OBJ, PLY, OFF, 3DS, DAE, glTF...): polygons triangulated,
// node transforms applied, identical vertices welded (assimp's JoinIdenticalVertices, then our own
// exact-position weld), scaled to metres. Collada files with <up_axis>Z_UP</up_axis> keep assimp's
// root rotation to Y-up: (x, y, z) in the file arrives as (x, z, -y).
#include <string>

#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

struct MeshLoadOptions {
  double scale = 1.0;        // multiply coordinates by this (ignored when target_size > 0)
  double target_size = 0.0;  // > 0: scale so the largest side of the bounding box equals this
};

struct LoadedMesh {
  TriangleMesh mesh;
  double applied_scale = 1.0;  // the factor actually applied
  int welded_vertices = 0;     // vertices merged by the exact-position weld
};

// throws Error(path, ...) when the file is missing, unreadable, not a mesh or empty
LoadedMesh loadMesh(const std::string& path, const MeshLoadOptions& options = {});

// merges vertices with exactly equal positions (non-finite ones are kept apart); returns how many
// vertices were merged away
int weldExactVertices(TriangleMesh& mesh);

// writes a mesh with assimp; the format follows the extension (.ply, .stl, .glb; .obj is written
// directly with 17 significant digits); throws Error on any other extension
void saveMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace graspgen
