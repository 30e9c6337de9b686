#include "graspgen/mesh/triangle_mesh.hpp"

#include <cmath>

namespace graspgen {

Aabb TriangleMesh::bounds() const {
  Aabb b;
  for (const Vec3& v : vertices) b.extend(v);
  return b;
}

Vec3 TriangleMesh::faceNormal(int t) const {
  const auto& f = triangles[static_cast<std::size_t>(t)];
  const Vec3 c = (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
  const double n = c.norm();
  // a zero or subnormal cross product has no direction: report zero instead of noise
  if (!(n > 0.0) || !std::isfinite(n)) return Vec3::Zero();
  return c / n;
}

double TriangleMesh::faceArea(int t) const {
  const auto& f = triangles[static_cast<std::size_t>(t)];
  return 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
}

double TriangleMesh::area() const {
  double a = 0.0;
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) a += faceArea(t);
  return a;
}

TriangleMesh TriangleMesh::transformed(const Pose& X) const {
  TriangleMesh m = *this;
  for (Vec3& v : m.vertices) v = X * v;
  // a reflection would turn every triangle inside out: flip the winding to keep it outward
  if (X.linear().determinant() < 0.0)
    for (auto& f : m.triangles) std::swap(f[1], f[2]);
  return m;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& f : other.triangles) triangles.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
}

double TriangleMesh::signedVolume() const {
  // divergence theorem: sum of signed tetrahedra (origin, a, b, c); shifted to the box centre
  // so that far-from-origin meshes lose no precision
  const Vec3 o = vertices.empty() ? Vec3::Zero() : bounds().centre();
  double v = 0.0;
  for (const auto& f : triangles)
    v += (vertices[f[0]] - o).dot((vertices[f[1]] - o).cross(vertices[f[2]] - o));
  return v / 6.0;
}

}  // namespace graspgen
