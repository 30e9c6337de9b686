// Mean curvature: a fine icosphere of radius r has H = 1/r at every vertex (r = 0.05 -> 20.0),
// a flat plate H = 0, a sphere turned inside out H = -1/r; boundary vertices are filled from
// their neighbours instead of the meaningless open-fan Laplacian.
#include <gtest/gtest.h>

#include <cmath>

#include "graspgen/mesh/curvature.hpp"
#include "graspgen/mesh/mesh_topology.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;

namespace {
VertexCurvature curvatureOf(const TriangleMesh& m) { return computeMeanCurvature(m, buildEdgeTopology(m)); }

// an n x n grid of squares of side s in the plane z = 0, two triangles each, facing +z
TriangleMesh plate(int n, double s) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.emplace_back(i * s, j * s, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  return m;
}
}  // namespace

TEST(Curvature, IcosphereMeanCurvatureIsOneOverR) {
  const TriangleMesh m = makeIcosphere(0.05, 5);  // 20480 triangles
  const VertexCurvature c = curvatureOf(m);
  EXPECT_EQ(c.irregular_vertices, 0);
  for (double h : c.mean) EXPECT_NEAR(h, 20.0, 0.2);  // within 1 %
  EXPECT_NEAR(c.abs_lo, 20.0, 0.2);
  EXPECT_NEAR(c.abs_hi, 20.0, 0.2);
}

TEST(Curvature, InsideOutSphereIsNegative) {
  TriangleMesh m = makeIcosphere(0.05, 4);
  for (auto& f : m.triangles) std::swap(f[1], f[2]);
  for (double h : curvatureOf(m).mean) EXPECT_NEAR(h, -20.0, 0.2);
}

TEST(Curvature, FlatPlateIsZeroAndBoundaryIsFilled) {
  const TriangleMesh m = plate(10, 0.01);
  const VertexCurvature c = curvatureOf(m);
  EXPECT_EQ(c.irregular_vertices, 40);  // the 4 x 10 boundary vertices
  for (double h : c.mean) EXPECT_NEAR(h, 0.0, 1e-9);
  for (double v : c.normalized) EXPECT_EQ(v, 0.0);  // no spread: all zero
}

TEST(Curvature, OpenHemisphereBoundaryTakesNeighbourValues) {
  const TriangleMesh full = makeIcosphere(0.05, 4);
  TriangleMesh half;
  half.vertices = full.vertices;
  for (const auto& f : full.triangles) {
    const Vec3 centroid = (full.vertices[f[0]] + full.vertices[f[1]] + full.vertices[f[2]]) / 3.0;
    if (centroid.z() > 0.0) half.triangles.push_back(f);
  }
  const VertexCurvature c = curvatureOf(half);
  EXPECT_GT(c.irregular_vertices, 0);
  // used vertices: regular ones exact, boundary ones the mean of their ring: also 20
  std::vector<char> used(half.vertices.size(), 0);
  for (const auto& f : half.triangles)
    for (int i : f) used[i] = 1;
  for (std::size_t i = 0; i < half.vertices.size(); ++i)
    if (used[i]) {
      EXPECT_NEAR(c.mean[i], 20.0, 0.3) << "vertex " << i;
    }
}

TEST(Curvature, NormalisationAndInterpolation) {
  // a capsule: spheres of radius r (H = 1/r) joined by a cylinder (H = 1/(2r)); the seam rings
  // see both. Normalised values lie in [0, 1]; interpolation is the barycentric mix.
  const TriangleMesh m = makeCapsule(0.02, 0.06, 32);
  const VertexCurvature c = curvatureOf(m);
  double lo = 1.0, hi = 0.0;
  for (double v : c.normalized) { lo = std::min(lo, v); hi = std::max(hi, v); }
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 1.0);
  const auto& f = m.triangles[10];
  const Vec3 w(0.2, 0.3, 0.5);
  EXPECT_NEAR(interpolateCurvature(c, m, 10, w),
              0.2 * c.normalized[f[0]] + 0.3 * c.normalized[f[1]] + 0.5 * c.normalized[f[2]], 1e-15);
  // a vertex at a pole of the half spheres has H = 1/r = 50 up to the faceting
  int pole = 0;
  for (int i = 0; i < static_cast<int>(m.vertices.size()); ++i)
    if (m.vertices[i].z() > m.vertices[pole].z()) pole = i;
  EXPECT_NEAR(c.mean[pole], 50.0, 2.5);
}

TEST(Curvature, SliverCotangentsAreClamped) {
  // a flat quad split with a near-degenerate fold: finite values everywhere
  TriangleMesh m = plate(4, 0.01);
  m.vertices[12].z() = 1e-9;
  m.vertices[12].x() += 0.00999999;
  const VertexCurvature c = curvatureOf(m);
  for (double h : c.mean) EXPECT_TRUE(std::isfinite(h));
}
