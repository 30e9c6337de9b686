// The inside test (SurfaceQuery::inside, the one the planner, the verifier and the selection use)
// against brute force without the tree: on a closed cube the crossing parity along random rays
// and the analytic |x|, |y|, |z| < h; on an open box (top face removed) the vote recomputed over
// every triangle along the five fixed directions. Points include ones near faces and edges.
#include <gtest/gtest.h>

#include <cmath>

#include "graspgen/core/rng.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "graspgen/mesh/surface_query.hpp"

using namespace graspgen;

namespace {

// +1 leaving through the triangle (ray along its outward normal), -1 entering, 0 missing
// (Moeller-Trumbore, written here on its own)
int crossing(const TriangleMesh& m, int t, const Vec3& p, const Vec3& d) {
  const auto& f = m.triangles[static_cast<size_t>(t)];
  const Vec3 a = m.vertices[f[0]], b = m.vertices[f[1]], c = m.vertices[f[2]];
  const Vec3 n = (b - a).cross(c - a);
  const double dn = n.dot(d);
  if (dn == 0) return 0;
  const double s = n.dot(a - p) / dn;  // ray parameter of the plane
  if (!(s > 0)) return 0;
  const Vec3 x = p + s * d;
  // barycentric inside test by the three edge orientations
  const double w0 = (b - a).cross(x - a).dot(n), w1 = (c - b).cross(x - b).dot(n), w2 = (a - c).cross(x - c).dot(n);
  if (w0 < 0 || w1 < 0 || w2 < 0) return 0;
  return dn > 0 ? 1 : -1;
}

int bruteSum(const TriangleMesh& m, const Vec3& p, const Vec3& d) {
  int sum = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) sum += crossing(m, t, p, d);
  return sum;
}

// the vote of the five fixed directions, every triangle visited
bool bruteVote(const TriangleMesh& m, const Vec3& p) {
  int in = 0;
  for (const Vec3& d : SurfaceQuery::rayDirections()) in += bruteSum(m, p, d) != 0;
  return 2 * in > SurfaceQuery::kRays;
}

Vec3 randomUnit(Rng& rng) {
  for (;;) {
    const Vec3 v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (v.norm() > 0.1 && v.norm() < 1) return v.normalized();
  }
}

// a finely split cube (many triangles, so the tree has depth) of half side h
TriangleMesh splitCube(double h) {
  TriangleMesh m;
  const int n = 6;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      const int base = static_cast<int>(m.vertices.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          Vec3 v;
          v[axis] = side * h;
          v[(axis + 1) % 3] = -h + 2 * h * i / n;
          v[(axis + 2) % 3] = -h + 2 * h * j / n;
          m.vertices.push_back(v);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int a = base + i * (n + 1) + j, b = a + (n + 1), c = b + 1, d = a + 1;
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis
          if (side > 0) {
            m.triangles.push_back({a, b, c});
            m.triangles.push_back({a, c, d});
          } else {
            m.triangles.push_back({a, c, b});
            m.triangles.push_back({a, d, c});
          }
        }
    }
  return m;
}

}  // namespace

TEST(InsideTest, ClosedCubeMatchesAnalyticAndRayParity) {
  const double h = 0.05;
  const TriangleMesh cube = splitCube(h);
  ASSERT_GT(cube.signedVolume(), 0.0);  // outward, as the vote assumes
  const SurfaceQuery q(cube);
  Rng rng(21);
  int inside = 0;
  for (int k = 0; k < 3000; ++k) {
    Vec3 p(rng.uniform(-1.5 * h, 1.5 * h), rng.uniform(-1.5 * h, 1.5 * h), rng.uniform(-1.5 * h, 1.5 * h));
    if (k % 3 == 0) p[k % 2] = (rng.uniform(0, 1) < 0.5 ? -1 : 1) * h * (1 + rng.uniform(-1e-6, 1e-6));  // near a face
    const bool analytic = p.cwiseAbs().maxCoeff() < h;
    if (std::abs(p.cwiseAbs().maxCoeff() - h) < 1e-12) continue;  // on the surface: either answer
    // a closed surface: any generic ray crosses it an odd number of times from inside
    int parity_in = 0;
    for (int r = 0; r < 3; ++r) {
      int crossings = 0;
      const Vec3 d = randomUnit(rng);
      for (int t = 0; t < static_cast<int>(cube.triangles.size()); ++t) crossings += std::abs(crossing(cube, t, p, d));
      parity_in += crossings % 2;
    }
    ASSERT_EQ(parity_in >= 2, analytic) << p.transpose();
    ASSERT_EQ(q.inside(p), analytic) << p.transpose();
    ASSERT_EQ(bruteVote(cube, p), analytic) << p.transpose();
    inside += analytic;
  }
  EXPECT_GT(inside, 500);
}

TEST(InsideTest, OpenBoxMatchesTheBruteForceVote) {
  // a box without its top: no inside in the strict sense, but the answer must be the vote's, with
  // or without the tree (rays up escape through the opening, rays down cross the bottom)
  TriangleMesh box = splitCube(0.05);
  TriangleMesh open;
  open.vertices = box.vertices;
  for (int t = 0; t < static_cast<int>(box.triangles.size()); ++t)
    if (box.faceNormal(t).z() < 0.5) open.triangles.push_back(box.triangles[static_cast<size_t>(t)]);
  ASSERT_LT(open.triangles.size(), box.triangles.size());
  const SurfaceQuery q(open);
  Rng rng(22);
  int in = 0, out = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 p(rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08));
    const bool want = bruteVote(open, p);
    (want ? in : out) += 1;
    ASSERT_EQ(q.inside(p), want) << p.transpose();
  }
  EXPECT_GT(in, 100);
  EXPECT_GT(out, 100);
}
