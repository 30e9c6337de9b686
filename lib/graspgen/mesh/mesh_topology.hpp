#pragma once
// Undirected edges of a triangle mesh and the faces around each (compressed rows), shared by
// validation, curvature and sharp-edge detection.
#include <array>
#include <vector>

#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

struct EdgeTopology {
  std::vector<std::array<int, 2>> edges;       // [ne] vertex pair, v0 < v1, sorted
  std::vector<int> face_begin;                 // [ne+1] faces of edge e: faces[face_begin[e] .. face_begin[e+1])
  std::vector<int> faces;                      // [3 nt] face indices grouped by edge
  std::vector<std::array<int, 3>> face_edges;  // [nt] edge index of (f[k], f[(k+1)%3])

  int edgeCount() const { return static_cast<int>(edges.size()); }
  // 1: boundary, 2: manifold, > 2: non-manifold
  int faceCount(int e) const { return face_begin[e + 1] - face_begin[e]; }
};

// O(nt log nt); the mesh indices must be valid
EdgeTopology buildEdgeTopology(const TriangleMesh& mesh);

// position of edge (a, b) in face f as k with f[k] = a, f[k+1] = b; -1 if f has it reversed
// or not at all (so two faces are consistently wound across an edge iff exactly one returns >= 0)
int directedEdgeSlot(const std::array<int, 3>& f, int a, int b);

}  // namespace graspgen
