#pragma once
// Helpers shared by the mesh tests: uniform random surface points (area-weighted triangle, then
// uniform barycentric coordinates), drawn with graspgen::Rng so every run sees the same points.
#include <cmath>
#include <vector>

#include "graspgen/core/rng.hpp"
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

inline const char* horsePath() { return "/usr/share/glmark2/models/horse.3ds"; }
inline const char* bunnyPath() { return "/usr/share/glmark2/models/bunny.obj"; }

}  // namespace graspgen::test
