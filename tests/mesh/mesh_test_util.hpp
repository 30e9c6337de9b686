#pragma once
// Helpers shared by the mesh tests: uniform random surface points (area-weighted triangle, then
// uniform barycentric coordinates), drawn with graspgen::Rng so every run sees the same points.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "graspgen/core/rng.hpp"
#include "graspgen/mesh/object_spec.hpp"
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen::test {

inline std::vector<Vec3> randomSurfacePoints(const TriangleMesh& m, int n, std::uint64_t seed,
                                             std::vector<int>* triangles = nullptr) {
  std::vector<double> cdf;
  double total = 0.0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) cdf.push_back(total += m.faceArea(t));
  Rng rng(seed);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform01() * total;
    const int t = static_cast<int>(std::lower_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
    const int tt = std::min(t, static_cast<int>(cdf.size()) - 1);
    const double r1 = std::sqrt(rng.uniform01()), r2 = rng.uniform01();
    const auto& f = m.triangles[tt];
    out.push_back((1 - r1) * m.vertices[f[0]] + r1 * (1 - r2) * m.vertices[f[1]] + r1 * r2 * m.vertices[f[2]]);
    if (triangles) triangles->push_back(tt);
  }
  return out;
}

// pairs of triangles sharing no vertex where an edge of one properly crosses the other (strict
// orientation tests: touching is not crossing; coplanar pairs are not examined)
inline int countSelfIntersections(const TriangleMesh& m) {
  auto orient = [](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) { return (b - a).cross(c - a).dot(d - a); };
  auto crosses = [&](const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
    const double sp = orient(a, b, c, p), sq = orient(a, b, c, q);
    if (!((sp > 0 && sq < 0) || (sp < 0 && sq > 0))) return false;
    const double u = orient(p, q, a, b), v = orient(p, q, b, c), w = orient(p, q, c, a);
    return (u > 0 && v > 0 && w > 0) || (u < 0 && v < 0 && w < 0);
  };
  const int n = static_cast<int>(m.triangles.size());
  std::vector<Aabb> box(n);
  for (int t = 0; t < n; ++t)
    for (int i : m.triangles[t]) box[t].extend(m.vertices[i]);
  int count = 0;
  for (int s = 0; s < n; ++s)
    for (int t = s + 1; t < n; ++t) {
      if ((box[s].lo.array() > box[t].hi.array()).any() || (box[t].lo.array() > box[s].hi.array()).any()) continue;
      const auto &f = m.triangles[s], &g = m.triangles[t];
      bool shared = false;
      for (int i : f)
        for (int j : g) shared = shared || i == j;
      if (shared) continue;
      bool hit = false;
      for (int k = 0; k < 3 && !hit; ++k) {
        hit = crosses(m.vertices[f[k]], m.vertices[f[(k + 1) % 3]], m.vertices[g[0]], m.vertices[g[1]], m.vertices[g[2]]) ||
              crosses(m.vertices[g[k]], m.vertices[g[(k + 1) % 3]], m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]);
      }
      count += hit;
    }
  return count;
}

// the vertex-connected pieces of a mesh (each with all vertices, only its triangles)
inline std::vector<TriangleMesh> connectedPieces(const TriangleMesh& m) {
  std::vector<int> parent(m.vertices.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& f : m.triangles) {
    parent[find(f[1])] = find(f[0]);
    parent[find(f[2])] = find(f[0]);
  }
  std::vector<int> root_piece(m.vertices.size(), -1);
  std::vector<TriangleMesh> out;
  for (const auto& f : m.triangles) {
    int& k = root_piece[find(f[0])];
    if (k < 0) {
      k = static_cast<int>(out.size());
      out.emplace_back();
      out.back().vertices = m.vertices;
    }
    out[k].triangles.push_back(f);
  }
  return out;
}

// the glmark2 meshes where the shipped descriptors (objects/horse.yaml, bunny.yaml) say they are
inline std::string descriptorMesh(const char* name) {
  return readObjectSpec(std::string(GRASPGEN_SOURCE_DIR) + "/objects/" + name + ".yaml").mesh_path;
}
inline std::string horsePath() { static const std::string p = descriptorMesh("horse"); return p; }
inline std::string bunnyPath() { static const std::string p = descriptorMesh("bunny"); return p; }

}  // namespace graspgen::test
