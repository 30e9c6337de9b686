#include "graspgen/mesh/sharp_edges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/core/error.hpp"
#include "graspgen/mesh/surface_query.hpp"

namespace graspgen {

double pointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double s = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

SharpEdges::SharpEdges(const TriangleMesh& mesh, const EdgeTopology& topo, double angle)
    : mesh_(mesh), face_edges_(topo.face_edges), edge_face_begin_(topo.face_begin), edge_faces_(topo.faces) {
  findSharp(topo, angle);
}

SharpEdges::SharpEdges(const TriangleMesh& mesh, EdgeTopology&& topo, double angle, BorrowMesh) : mesh_(mesh, BorrowMesh{}) {
  findSharp(topo, angle);
  face_edges_ = std::move(topo.face_edges);
  edge_face_begin_ = std::move(topo.face_begin);
  edge_faces_ = std::move(topo.faces);
  topo.edges = {};  // not needed here
}

void SharpEdges::findSharp(const EdgeTopology& topo, double angle) {
  const TriangleMesh& mesh = *mesh_;
  sharp_index_.assign(topo.edges.size(), -1);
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
    sharp_index_[e] = static_cast<int>(edges_.size());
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

double SharpEdges::patchDistance(const Vec3& p, int triangle, double radius) const {
  double best = std::numeric_limits<double>::infinity();
  if (edges_.empty() || triangle < 0 || triangle >= static_cast<int>(mesh_->triangles.size())) return best;
  // flood fill over faces within radius of p; patches are small (a contact's size), so a flat
  // list of visited faces is enough, capped so a huge radius on a dense mesh stays bounded
  constexpr std::size_t kMaxFaces = 4096;
  std::vector<int> visited{triangle}, todo{triangle};
  while (!todo.empty() && visited.size() < kMaxFaces) {
    const int f = todo.back();
    todo.pop_back();
    for (int k = 0; k < 3; ++k) {
      const int e = face_edges_[f][k];
      if (sharp_index_[e] >= 0) {
        const auto& seg = segments_[sharp_index_[e]];
        best = std::min(best, pointSegmentDistance(p, seg[0], seg[1]));
      }
      for (int i = edge_face_begin_[e]; i < edge_face_begin_[e + 1]; ++i) {
        const int g = edge_faces_[i];
        if (std::find(visited.begin(), visited.end(), g) != visited.end()) continue;
        const auto& t = mesh_->triangles[g];
        const auto& v = mesh_->vertices;
        if ((closestPointOnTriangle(p, v[t[0]], v[t[1]], v[t[2]]) - p).norm() > radius) continue;
        visited.push_back(g);
        todo.push_back(g);
      }
    }
  }
  return best <= radius ? best : std::numeric_limits<double>::infinity();
}

}  // namespace graspgen
