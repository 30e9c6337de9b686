#include "graspgen/mesh/sharp_edges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/core/error.hpp"

namespace graspgen {

double pointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double s = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

SharpEdges::SharpEdges(const TriangleMesh& mesh, const EdgeTopology& topo, double angle) {
  if (!(angle >= 0.0 && angle <= 3.14159265358979323846))
    throw Error("", "sharp_edge_angle", "expected an angle in [0, 180] deg, got " + std::to_string(angle) + " rad",
                "pass the threshold in radians");
  for (int e = 0; e < topo.edgeCount(); ++e) {
    const int n = topo.faceCount(e);
    double a = 3.14159265358979323846;
    SharpEdgeKind kind = n == 1 ? SharpEdgeKind::Boundary : SharpEdgeKind::NonManifold;
    if (n == 2) {
      const Vec3 n0 = mesh.faceNormal(topo.faces[topo.face_begin[e]]);
      const Vec3 n1 = mesh.faceNormal(topo.faces[topo.face_begin[e] + 1]);
      // atan2 of |cross| and dot is accurate for small and large angles alike
      a = std::atan2(n0.cross(n1).norm(), n0.dot(n1));
      if (!(a > angle)) continue;
      kind = SharpEdgeKind::Dihedral;
    }
    edges_.push_back(topo.edges[e]);
    angles_.push_back(a);
    kinds_.push_back(kind);
    segments_.push_back({mesh.vertices[topo.edges[e][0]], mesh.vertices[topo.edges[e][1]]});
  }
  std::vector<Aabb> boxes(segments_.size());
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    boxes[i].extend(segments_[i][0]);
    boxes[i].extend(segments_[i][1]);
  }
  tree_.build(boxes, 2);
}

int SharpEdges::count(SharpEdgeKind k) const { return static_cast<int>(std::count(kinds_.begin(), kinds_.end(), k)); }

double SharpEdges::distance(const Vec3& p) const {
  double best = std::numeric_limits<double>::infinity();  // holds squared distances
  tree_.minimize([&](const Aabb& box) { return box.squaredDistance(p); },
                 [&](int i, double) {
                   const double d = pointSegmentDistance(p, segments_[i][0], segments_[i][1]);
                   return d * d;
                 },
                 best);
  return std::sqrt(best);
}

}  // namespace graspgen
