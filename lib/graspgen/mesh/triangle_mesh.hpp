#pragma once
// A plain indexed triangle mesh (MuJoCo style: plain data, shapes in comments).
#include <array>
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

struct TriangleMesh {
  std::vector<Vec3> vertices;                 // [nv] positions
  std::vector<std::array<int, 3>> triangles;  // [nt] vertex indices, counter-clockwise seen from outside

  Aabb bounds() const;
  // unit normal of triangle t (zero for a degenerate triangle)
  Vec3 faceNormal(int t) const;
  double faceArea(int t) const;
  double area() const;
  // the mesh transformed by X (vertices only)
  TriangleMesh transformed(const Pose& X) const;
  // appends other (indices offset)
  void append(const TriangleMesh& other);
  // enclosed volume by the divergence theorem; > 0 for a closed outward mesh
  double signedVolume() const;
};

}  // namespace graspgen
