#pragma once
// Sharp edges (paper 3.6.1): where the surface is not differentiable, the discrete curvature is
// meaningless and contacts are unreliable. An edge is sharp when the angle between its two face
// normals exceeds a threshold (80 deg in the paper), whether convex or concave; boundary and
// non-manifold edges are sharp too. Distance queries use a box tree over the edge segments.
#include <array>
#include <vector>

#include "graspgen/mesh/aabb_tree.hpp"
#include "graspgen/mesh/mesh_ref.hpp"
#include "graspgen/mesh/mesh_topology.hpp"
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

enum class SharpEdgeKind { Dihedral, Boundary, NonManifold };

class SharpEdges {
 public:
  SharpEdges() = default;
  // edges of topo that are sharp at threshold angle (rad, in [0, pi])
  SharpEdges(const TriangleMesh& mesh, const EdgeTopology& topo, double angle);
  // the same, reading mesh in place and taking over topo's face lists
  SharpEdges(const TriangleMesh& mesh, EdgeTopology&& topo, double angle, BorrowMesh);

  int size() const { return static_cast<int>(edges_.size()); }
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }  // [n] vertex pairs
  const std::vector<double>& angles() const { return angles_; }            // [n] rad (pi if not dihedral)
  const std::vector<SharpEdgeKind>& kinds() const { return kinds_; }       // [n]
  int count(SharpEdgeKind k) const;
  // distance from p to the nearest sharp edge segment; +inf when there is none
  double distance(const Vec3& p) const;
  // distance from p (on `triangle`) to the nearest sharp edge of the surface patch around it: the
  // faces reached from `triangle` across edges while they stay within `radius` of p. An edge on
  // the far side of a thin part, near in space but not on the contact's own surface, does not
  // count. +inf when no sharp edge lies within radius on the patch.
  double patchDistance(const Vec3& p, int triangle, double radius) const;

 private:
  std::vector<std::array<int, 2>> edges_;
  std::vector<double> angles_;
  std::vector<SharpEdgeKind> kinds_;
  std::vector<std::array<Vec3, 2>> segments_;
  AabbTree tree_;
  void findSharp(const EdgeTopology& topo, double angle);
  // surface adjacency for patchDistance
  MeshRef mesh_;
  std::vector<std::array<int, 3>> face_edges_;  // [nt] topology edge of each side
  std::vector<int> edge_face_begin_, edge_faces_;  // faces around each topology edge
  std::vector<int> sharp_index_;                // [ne] index into edges_, -1 when not sharp
};

// distance from p to the segment [a, b]
double pointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace graspgen
