// Surface sampling: both Poisson-disk properties checked by brute force (no pair of samples
// facing within 120 deg closer than h; every surface point within h (1 + 1/kCandidateRatio) of a
// sample facing within 120 deg of it), thin walls sampled on both sides, determinism per seed
// and the consistency of each sample's fields.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "graspgen/core/error.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/mesh/mesh_validation.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "graspgen/mesh/surface_sampling.hpp"
#include "mesh_test_util.hpp"

using namespace graspgen;

namespace {

void checkPoissonProperties(const TriangleMesh& m, double h, std::uint64_t seed) {
  const auto s = sampleSurface(m, h, seed);
  ASSERT_GT(s.size(), 3u);
  // pairs facing within 120 deg of each other are at least h apart
  double min_pair = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      if (s[i].n.dot(s[j].n) > kOppositeCos) min_pair = std::min(min_pair, (s[i].p - s[j].p).norm());
  EXPECT_GE(min_pair, h);
  // every surface point has a sample facing within 120 deg of it within h (1 + 1/8)
  double cover = 0.0;
  std::vector<int> tri;
  const auto q = test::randomSurfacePoints(m, 20000, seed + 99, &tri);
  for (std::size_t k = 0; k < q.size(); ++k) {
    const Vec3 nq = m.faceNormal(tri[k]);
    double d = std::numeric_limits<double>::infinity();
    for (const auto& x : s)
      if (x.n.dot(nq) > kOppositeCos) d = std::min(d, (x.p - q[k]).norm());
    cover = std::max(cover, d);
  }
  EXPECT_LE(cover, h * (1.0 + 1.0 / kCandidateRatio));
  EXPECT_GT(cover, 0.5 * h);  // not oversampled either
  // each sample lies where its triangle and barycentric coordinates say, with the face normal
  for (const auto& x : s) {
    ASSERT_GE(x.triangle, 0);
    ASSERT_LT(x.triangle, static_cast<int>(m.triangles.size()));
    EXPECT_NEAR(x.bary.sum(), 1.0, 1e-12);
    EXPECT_GE(x.bary.minCoeff(), 0.0);
    const auto& f = m.triangles[x.triangle];
    const Vec3 p = x.bary[0] * m.vertices[f[0]] + x.bary[1] * m.vertices[f[1]] + x.bary[2] * m.vertices[f[2]];
    EXPECT_LT((p - x.p).norm(), 1e-12);
    EXPECT_LT((x.n - m.faceNormal(x.triangle)).norm(), 1e-12);
  }
}

}  // namespace

TEST(SurfaceSampling, BoxPoissonProperties) { checkPoissonProperties(makeBox(Vec3(0.06, 0.06, 0.10)), 0.0065, 1); }

// two small boxes at opposite corners of a 1 m cube: 1.25e8 cells of the step, so the cell grid
// is the hash map rather than the dense array; the same properties hold
TEST(SurfaceSampling, SparseCellGridPoissonProperties) {
  TriangleMesh m;
  Pose a = Pose::Identity(), b = Pose::Identity();
  a.translation() = Vec3(-0.5, -0.5, -0.5);
  b.translation() = Vec3(0.5, 0.5, 0.5);
  m.append(makeBox(Vec3(0.03, 0.03, 0.03)).transformed(a));
  m.append(makeBox(Vec3(0.03, 0.03, 0.03)).transformed(b));
  checkPoissonProperties(m, 0.002, 3);
}

TEST(SurfaceSampling, SliverTrianglesOfACoarseCylinder) {
  // 8 segments: long thin side triangles (12 cm x 2.7 cm) and flat cap fans
  checkPoissonProperties(makeCylinder(0.035, 0.12, 8), 0.0065, 3);
}

TEST(SurfaceSampling, ThinPlateBothSidesCovered) {
  // a 2 mm plate: top and bottom samples 2 mm apart must not suppress each other; each side has
  // its own full Poisson set (about the same count on both sides)
  const TriangleMesh m = makeBox(Vec3(0.1, 0.1, 0.002));
  checkPoissonProperties(m, 0.0065, 9);
  int top = 0, bottom = 0;
  for (const auto& s : sampleSurface(m, 0.0065, 9)) {
    top += s.n.z() > 0.5;
    bottom += s.n.z() < -0.5;
  }
  EXPECT_GT(top, 150);  // 0.01 m^2 / (1.44 h^2) ~ 164
  EXPECT_GT(bottom, 150);
}

TEST(SurfaceSampling, MugPoissonProperties) { checkPoissonProperties(makeMug(), 0.0065, 5); }

TEST(SurfaceSampling, HorsePoissonProperties) {
  ASSERT_TRUE(std::filesystem::exists(test::horsePath())) << "glmark2-data not installed (scripts/setup.sh installs it)";
  MeshLoadOptions o;
  o.target_size = 0.2;
  LoadedMesh l = loadMesh(test::horsePath(), o);
  validateAndRepair(l.mesh, test::horsePath());
  checkPoissonProperties(l.mesh, 0.0065, 7);
}

TEST(SurfaceSampling, DeterministicPerSeed) {
  const TriangleMesh m = makeIcosphere(0.04, 3);
  const auto a = sampleSurface(m, 0.005, 11), b = sampleSurface(m, 0.005, 11), c = sampleSurface(m, 0.005, 12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].p, b[i].p);
    EXPECT_EQ(a[i].triangle, b[i].triangle);
  }
  bool differs = a.size() != c.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i) differs = a[i].p != c[i].p;
  EXPECT_TRUE(differs);
}

TEST(SurfaceSampling, CountFollowsArea) {
  // random sequential addition of discs of diameter h jams at a covered fraction of 0.547 (2-D
  // RSA limit): N pi h^2 / 4 = 0.547 A, so about 1.44 h^2 of surface per sample
  const TriangleMesh m = makeBox(Vec3(0.2, 0.2, 0.2));
  const double h = 0.01;
  const auto s = sampleSurface(m, h, 1);
  const double per_sample = m.area() / static_cast<double>(s.size()) / (h * h);
  EXPECT_GT(per_sample, 1.3);
  EXPECT_LT(per_sample, 1.7);
}

TEST(SurfaceSampling, BadStepThrows) {
  const TriangleMesh m = makeBox(Vec3::Ones());
  EXPECT_THROW(sampleSurface(m, 0.0, 1), Error);
  EXPECT_THROW(sampleSurface(m, -1.0, 1), Error);
  EXPECT_THROW(sampleSurface(m, 1e-7, 1), Error);  // 6 m^2 at 0.1 um: far too many
}
