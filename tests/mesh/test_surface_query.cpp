// Inside test and closest points: analytic box and sphere cases, the mug (open cup interior is
// outside, the wall and the handle inside, the overlap of both inside), closest points against
// brute force on the horse, majority-vote robustness on the horse's defects, and thread safety.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>
#include <utility>

#include "graspgen/core/rng.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/mesh/mesh_validation.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "graspgen/mesh/surface_query.hpp"
#include "graspgen/mesh/surface_sampling.hpp"
#include "mesh_test_util.hpp"

using namespace graspgen;

namespace {

// glmark2's horse at 0.2 m, repaired: 24 non-manifold edges, 13 patches. glmark2-data is a set-up
// dependency (scripts/setup.sh), so its absence fails the test (loadMesh throws) instead of skipping it
TriangleMesh horseMesh() {
  MeshLoadOptions o;
  o.target_size = 0.2;
  LoadedMesh l = loadMesh(test::horsePath(), o);
  validateAndRepair(l.mesh, test::horsePath());
  return l.mesh;
}

// a uniform point in box b grown by 3 cm on every side
Vec3 pointAround(const Aabb& b, Rng& rng) {
  return Vec3(rng.uniform(b.lo.x() - 0.03, b.hi.x() + 0.03), rng.uniform(b.lo.y() - 0.03, b.hi.y() + 0.03),
              rng.uniform(b.lo.z() - 0.03, b.hi.z() + 0.03));
}

// a segment from a point round b (pointAround), up to 6 cm long in a random direction
std::pair<Vec3, Vec3> segmentAround(const Aabb& b, Rng& rng) {
  const Vec3 p = pointAround(b, rng), d = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
  return {p, p + rng.uniform(0.0, 0.06) * d};
}

// the squared distance from the segment [p, e] to the mesh: every triangle tried
double bruteSegmentDistance2(const TriangleMesh& mesh, const Vec3& p, const Vec3& e) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : mesh.triangles)
    best = std::min(best, segmentTriangleDistance2(p, e, mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]));
  return best;
}

}  // namespace

TEST(SurfaceQuery, BoxAnalytic) {
  const Vec3 h(0.03, 0.03, 0.05);
  const SurfaceQuery q(makeBox(2.0 * h));
  Rng rng(1);
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p(rng.uniform(-0.06, 0.06), rng.uniform(-0.06, 0.06), rng.uniform(-0.08, 0.08));
    const Vec3 out = (p.cwiseAbs() - h).cwiseMax(0.0);
    const bool in = (p.cwiseAbs().array() < h.array()).all();
    // outside: distance to the box; inside: to the nearest face
    const double want = in ? (h - p.cwiseAbs()).minCoeff() : out.norm();
    ASSERT_NEAR(q.surfaceDistance(p), want, 1e-15) << p.transpose();
    if (std::abs(q.surfaceDistance(p)) > 1e-9) {
      ASSERT_EQ(q.inside(p), in) << p.transpose();
    }
    ASSERT_NEAR(q.signedDistance(p), in ? -want : want, 1e-15);
  }
  Vec3 c;
  int t = -1;
  EXPECT_NEAR(q.surfaceDistance(Vec3(0.1, 0, 0), &c, &t), 0.07, 1e-15);
  EXPECT_NEAR((c - Vec3(0.03, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_GE(t, 0);
}

TEST(SurfaceQuery, SphereInsideAndWindingNumbers) {
  const double r = 0.05;
  const TriangleMesh m = makeIcosphere(r, 4);
  const SurfaceQuery q(m);
  // the inscribed polyhedron's faces are at least r cos(edge angle) ~ 0.9994 r from the centre
  Rng rng(2);
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p = rng.unitVector() * rng.uniform(0.0, 2.0 * r);
    const double d = p.norm();
    if (d < 0.99 * r) {
      ASSERT_TRUE(q.inside(p));
    } else if (d > r) {
      ASSERT_FALSE(q.inside(p));
    }
  }
  for (const Vec3& d : SurfaceQuery::rayDirections()) {
    EXPECT_NEAR(d.norm(), 1.0, 1e-15);
    EXPECT_EQ(q.signedCrossings(Vec3::Zero(), d), 1);        // winding number 1 inside
    EXPECT_EQ(q.signedCrossings(Vec3(0.2, 0, 0), d), 0);     // 0 outside
  }
  // two nested copies the right way (outer outward, inner inward) make a shell
  TriangleMesh shell = makeIcosphere(r, 3);
  TriangleMesh inner = makeIcosphere(0.5 * r, 3);
  for (auto& f : inner.triangles) std::swap(f[1], f[2]);
  shell.append(inner);
  const SurfaceQuery s(shell);
  EXPECT_FALSE(s.inside(Vec3::Zero()));
  EXPECT_TRUE(s.inside(Vec3(0.75 * r, 0, 0)));
}

TEST(SurfaceQuery, MugCupIsOutsideWallAndHandleInside) {
  const MugShape shape;
  const SurfaceQuery q(makeMug(shape));
  const double R = shape.outer_radius, Ri = R - shape.wall, H = shape.height;
  EXPECT_FALSE(q.inside(Vec3(0, 0, 0.5 * H)));   // the cup interior: open at the top
  EXPECT_FALSE(q.inside(Vec3(0.02, 0.01, 0.09)));
  EXPECT_FALSE(q.inside(Vec3(0, 0, H + 0.01)));  // above the rim
  EXPECT_FALSE(q.inside(Vec3(0, 0, -0.001)));    // below the bottom
  EXPECT_TRUE(q.inside(Vec3(0, 0, 0.5 * shape.bottom)));  // in the bottom plate
  for (int k = 0; k < 12; ++k) {  // in the wall all around (polygon: stay inside the flats)
    const double a = 2 * 3.14159265358979 * (k + 0.5) / 12;
    const double rr = 0.5 * (Ri + R * std::cos(3.14159265358979 / shape.segments));
    EXPECT_TRUE(q.inside(Vec3(rr * std::cos(a), rr * std::sin(a), 0.3 * H))) << k;
  }
  const double xc = R + shape.handle_offset;
  EXPECT_TRUE(q.inside(Vec3(xc + shape.handle_radius, 0, 0.5 * H)));  // the handle's arc
  EXPECT_TRUE(q.inside(Vec3(xc, 0, 0.5 * H + shape.handle_radius)));  // its top arm
  EXPECT_TRUE(q.inside(Vec3(R - 0.5 * shape.wall, 0, 0.5 * H + shape.handle_radius)));  // arm sunk in the wall
  EXPECT_FALSE(q.inside(Vec3(R + 0.5 * (xc + shape.handle_radius - shape.handle_thickness - R), 0, 0.5 * H)));  // the hole
  // a 13 mm fingertip fits through the hole: its centre is >= 13 mm from the surface
  EXPECT_GE(q.surfaceDistance(Vec3(xc + 0.003, 0, 0.5 * H)), 0.013);
}

TEST(SurfaceQuery, ClosestPointMatchesBruteForce) {
  const TriangleMesh horse = horseMesh();
  const TriangleMesh& m = horse;
  const SurfaceQuery q(m);
  const Aabb b = m.bounds();
  Rng rng(3);
  for (int i = 0; i < 300; ++i) {
    const Vec3 p(rng.uniform(b.lo.x() - 0.02, b.hi.x() + 0.02), rng.uniform(b.lo.y() - 0.02, b.hi.y() + 0.02),
                 rng.uniform(b.lo.z() - 0.02, b.hi.z() + 0.02));
    double want = std::numeric_limits<double>::infinity();
    for (const auto& f : m.triangles)
      want = std::min(want, (closestPointOnTriangle(p, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]) - p).norm());
    Vec3 c;
    int t;
    const double d = q.surfaceDistance(p, &c, &t);
    ASSERT_NEAR(d, want, 1e-15);
    const auto& f = m.triangles[t];
    ASSERT_NEAR((closestPointOnTriangle(p, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]) - c).norm(), 0.0, 1e-15);
  }
}

TEST(SurfaceQuery, DistanceBeyondIsExactAboveItsFloorAndAtMostTheFloorBelow) {
  // the clearance test of the link planner: above the floor the exact distance, else <= floor
  const TriangleMesh horse = horseMesh();
  const SurfaceQuery q(horse);
  const Aabb b = horse.bounds();
  Rng rng(5);
  int above = 0, below = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p = pointAround(b, rng);
    const double floor = rng.uniform(0.0, 0.02);
    const double d = q.surfaceDistance(p), got = q.distanceBeyond(p, floor);
    if (d > floor) {
      ++above;
      ASSERT_EQ(got, d);
    } else {
      ++below;
      ASSERT_LE(got, floor);
    }
  }
  EXPECT_GT(above, 100);
  EXPECT_GT(below, 100);
}

TEST(SurfaceQuery, DistanceBeyondGivesTheSameWhateverItsHint) {
  // the hint only starts the search: no hint, a wrong one, the right one, one out of range
  const TriangleMesh horse = horseMesh();
  const SurfaceQuery q(horse);
  const Aabb b = horse.bounds();
  Rng rng(7);
  int changed = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p = pointAround(b, rng);
    const double floor = rng.uniform(0.0, 0.01);
    const double plain = q.distanceBeyond(p, floor);
    for (int start : {-1, int(rng.below(horse.triangles.size())), int(horse.triangles.size()) + 5}) {
      int hint = start;
      ASSERT_EQ(q.distanceBeyond(p, floor, &hint), plain) << i;
      changed += hint != start;
      int again = hint;  // the triangle it returns is the nearest: from it, the same again
      ASSERT_EQ(q.distanceBeyond(p, floor, &again), plain) << i;
    }
  }
  EXPECT_GT(changed, 1000);
}

TEST(SurfaceQuery, SegmentTriangleDistanceMatchesDenseSampling) {
  // brute force: the segment sampled at 4001 points, each point's exact distance to the triangle;
  // distance is 1-Lipschitz along the segment, so the sampled minimum is within L / 8000 above
  Rng rng(11);
  int crossing = 0, apart = 0;
  for (int i = 0; i < 3000; ++i) {
    auto pt = [&] { return Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)); };
    const Vec3 a = pt(), b = pt(), c = pt();
    Vec3 p = pt(), q = pt();
    if (i % 3 == 0) q = p + 0.3 * (q - p);  // short segments too
    if (i % 7 == 0) q = p;                  // and a point
    const double got = std::sqrt(segmentTriangleDistance2(p, q, a, b, c));
    double sampled = std::numeric_limits<double>::infinity();
    constexpr int kN = 4000;
    for (int k = 0; k <= kN; ++k) {
      const Vec3 x = p + (double(k) / kN) * (q - p);
      sampled = std::min(sampled, (closestPointOnTriangle(x, a, b, c) - x).norm());
    }
    const double L = (q - p).norm();
    ASSERT_LE(got, sampled + 1e-12) << i;
    ASSERT_GE(got, sampled - L / (2.0 * kN) - 1e-12) << i;
    (got == 0 ? crossing : apart)++;
  }
  EXPECT_GT(crossing, 100);
  EXPECT_GT(apart, 1000);
  // the two segment-segment special cases: parallel, and a segment reduced to a point
  EXPECT_NEAR(segmentSegmentDistance2(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 2, 0), Vec3(3, 2, 0)), 4.0, 1e-15);
  EXPECT_NEAR(segmentSegmentDistance2(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(-1, 1, 0), Vec3(1, 1, 0)), 1.0, 1e-15);
}

TEST(SurfaceQuery, SegmentWithinMatchesEveryTriangle) {
  // against every triangle of the horse: a capsule meets the surface when some triangle is that near
  const TriangleMesh horse = horseMesh();
  const SurfaceQuery q(horse);
  const Aabb b = horse.bounds();
  Rng rng(6);
  int within = 0, apart = 0;
  for (int i = 0; i < 800; ++i) {
    const auto [p, e] = segmentAround(b, rng);
    const double dist = rng.uniform(0.0, 0.01);
    const double brute = bruteSegmentDistance2(horse, p, e);
    const bool expect = brute <= dist * dist;
    ASSERT_EQ(q.segmentWithin(p, e, dist), expect) << i;
    (expect ? within : apart)++;
    // either side of the segment's own distance: the pruning must not lose the nearest triangle
    if (brute > 0) {
      ASSERT_TRUE(q.segmentWithin(p, e, std::sqrt(brute) * (1 + 1e-9))) << i;
      ASSERT_FALSE(q.segmentWithin(p, e, std::sqrt(brute) * (1 - 1e-9))) << i;
    }
  }
  EXPECT_GT(within, 50);
  EXPECT_GT(apart, 100);
}

TEST(SurfaceQuery, SegmentDistanceBeyondMatchesEveryTriangle) {
  // against every triangle of the horse: the segment's distance exactly between floor and
  // ceiling, at most floor below it, ceiling above it; a hint (good, bad or none) changes nothing
  const TriangleMesh horse = horseMesh();
  const SurfaceQuery q(horse);
  const Aabb b = horse.bounds();
  Rng rng(7);
  int near = 0, between = 0, far = 0;
  int hint = -1;
  for (int i = 0; i < 800; ++i) {
    const auto [p, e] = segmentAround(b, rng);
    const double floor = rng.uniform(0.0, 0.004), ceiling = floor + rng.uniform(0.0, 0.02);
    const double brute = std::sqrt(bruteSegmentDistance2(horse, p, e));
    for (int* h : {static_cast<int*>(nullptr), &hint}) {
      const double got = q.segmentDistanceBeyond(p, e, floor, ceiling, h);
      if (brute <= floor) {
        ASSERT_LE(got, floor) << i;
      } else if (brute < ceiling) {
        ASSERT_NEAR(got, brute, 1e-12) << i;
      } else {
        ASSERT_DOUBLE_EQ(got, ceiling) << i;
      }
    }
    (brute <= floor ? near : brute < ceiling ? between : far)++;
  }
  EXPECT_GT(near, 20);
  EXPECT_GT(between, 50);
  EXPECT_GT(far, 100);
}

TEST(SurfaceQuery, SegmentDistanceBeyondWithSlackIsALowerBoundWithinItsFactor) {
  // against every triangle of the horse: with slack s, the answer is at most the distance (and
  // the ceiling), at least distance / (1 + s) unless it is the ceiling, and at most floor only
  // where the distance is within floor (1 + s); segments near the surface, where the search with
  // slack opens fewer boxes
  const TriangleMesh horse = horseMesh();
  const SurfaceQuery q(horse);
  const Aabb b = horse.bounds();
  Rng rng(9);
  int between = 0, loose = 0, far = 0;
  for (int i = 0; i < 800; ++i) {
    const auto [p, e] = segmentAround(b, rng);
    const double floor = rng.uniform(0.0, 0.002), ceiling = floor + rng.uniform(0.0, 0.02), slack = rng.uniform(0.0, 0.5);
    const double brute = std::sqrt(bruteSegmentDistance2(horse, p, e));
    const double got = q.segmentDistanceBeyond(p, e, floor, ceiling, nullptr, slack);
    ASSERT_LE(got, std::min(brute, ceiling) + 1e-12) << i;
    if (got <= floor) {
      ASSERT_LE(brute, floor * (1 + slack) + 1e-12) << i;
      continue;
    }
    if (got < ceiling) {
      ASSERT_GE(got, brute / (1 + slack) - 1e-12) << i;
      ++between;
      loose += got < brute * (1 - 1e-9);
    } else {
      ++far;
    }
  }
  EXPECT_GT(between, 50);
  EXPECT_GT(loose, 10) << "the slack never changed an answer: the test checks nothing of it";
  EXPECT_GT(far, 100);
}

TEST(SurfaceQuery, DistanceBeyondWithACeilingMatchesEveryTriangle) {
  // against every triangle of the horse: a point's distance exactly between floor and ceiling,
  // at most floor below it, ceiling above it (the motion stage's capped ball bounds); a hint
  // (good, bad or none) changes nothing; without a ceiling, the exact distance past floor
  const TriangleMesh horse = horseMesh();
  const SurfaceQuery q(horse);
  const Aabb b = horse.bounds();
  Rng rng(8);
  int near = 0, between = 0, far = 0;
  int hint = -1;
  for (int i = 0; i < 800; ++i) {
    const Vec3 p = pointAround(b, rng);
    const double floor = rng.uniform(0.0, 0.008), ceiling = floor + rng.uniform(0.0, 0.02);
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& f : horse.triangles)
      brute = std::min(brute, (closestPointOnTriangle(p, horse.vertices[f[0]], horse.vertices[f[1]], horse.vertices[f[2]]) - p).squaredNorm());
    brute = std::sqrt(brute);
    for (int* h : {static_cast<int*>(nullptr), &hint}) {
      const double got = q.distanceBeyond(p, floor, h, ceiling);
      if (brute <= floor) {
        ASSERT_LE(got, floor) << i;
      } else if (brute < ceiling) {
        ASSERT_NEAR(got, brute, 1e-12) << i;
      } else {
        ASSERT_DOUBLE_EQ(got, ceiling) << i;
      }
      if (brute > floor) {
        ASSERT_NEAR(q.distanceBeyond(p, floor, h), brute, 1e-12) << i;
      }
    }
    (brute <= floor ? near : brute < ceiling ? between : far)++;
  }
  EXPECT_GT(near, 20);
  EXPECT_GT(between, 50);
  EXPECT_GT(far, 100);
}

TEST(SurfaceQuery, HorseDefectsDoNotFoolTheVote) {
  // the horse has 24 non-manifold edges; points 0.3 mm off the surface along the face normal
  // must be outside, 0.3 mm inside must be inside (legs and ears are several mm thick)
  const TriangleMesh horse = horseMesh();
  const SurfaceQuery q(horse);
  const auto samples = sampleSurface(horse, 0.004, 1);
  int wrong = 0;
  for (const auto& s : samples) {
    wrong += q.inside(s.p + 3e-4 * s.n);
    wrong += !q.inside(s.p - 3e-4 * s.n);
  }
  EXPECT_LE(wrong, static_cast<int>(samples.size()) / 100) << "of " << 2 * samples.size();
  EXPECT_FALSE(q.inside(horse.bounds().hi + Vec3::Constant(0.01)));
}

namespace {
// generalised winding number (sum of signed solid angles / 4 pi, Van Oosterom-Strackee): the
// slow, defect-tolerant oracle for the fast ray vote
double windingNumber(const TriangleMesh& m, const Vec3& p) {
  double w = 0.0;
  for (const auto& f : m.triangles) {
    const Vec3 a = m.vertices[f[0]] - p, b = m.vertices[f[1]] - p, c = m.vertices[f[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    w += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb);
  }
  return w / (4.0 * 3.14159265358979323846);
}

void compareWithWindingNumber(const TriangleMesh& m, int n, std::uint64_t seed) {
  const SurfaceQuery q(m);
  const Aabb b = m.bounds();
  Rng rng(seed);
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 p(rng.uniform(b.lo.x(), b.hi.x()), rng.uniform(b.lo.y(), b.hi.y()), rng.uniform(b.lo.z(), b.hi.z()));
    const bool want = windingNumber(m, p) > 0.5;
    inside += want;
    ASSERT_EQ(q.inside(p), want) << p.transpose() << " winding " << windingNumber(m, p);
  }
  EXPECT_GT(inside, n / 50);  // both answers represented
}
}  // namespace

TEST(SurfaceQuery, MugAgreesWithWindingNumber) { compareWithWindingNumber(makeMug(), 1500, 8); }

TEST(SurfaceQuery, HorseAgreesWithWindingNumber) {
  // 24 non-manifold edges, 13 patches: the vote matches the defect-tolerant winding number
  const TriangleMesh horse = horseMesh();
  compareWithWindingNumber(horse, 800, 9);
}

TEST(SurfaceQuery, ThreadsAgreeWithSerial) {
  const SurfaceQuery q(makeMug());
  Rng rng(4);
  std::vector<Vec3> pts(4000);
  for (Vec3& p : pts) p = Vec3(rng.uniform(-0.05, 0.1), rng.uniform(-0.05, 0.05), rng.uniform(-0.01, 0.11));
  std::vector<char> serial(pts.size());
  std::vector<double> dist(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) { serial[i] = q.inside(pts[i]); dist[i] = q.surfaceDistance(pts[i]); }
  std::vector<char> a(pts.size()), b(pts.size());
  std::vector<double> da(pts.size()), db(pts.size());
  std::thread t1([&] { for (std::size_t i = 0; i < pts.size(); ++i) { a[i] = q.inside(pts[i]); da[i] = q.surfaceDistance(pts[i]); } });
  std::thread t2([&] { for (std::size_t i = pts.size(); i-- > 0;) { b[i] = q.inside(pts[i]); db[i] = q.surfaceDistance(pts[i]); } });
  t1.join();
  t2.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
  EXPECT_EQ(da, dist);
  EXPECT_EQ(db, dist);
}

TEST(SurfaceQuery, FirstHitCrossesABoxAndSegmentsSeeTheSurface) {
  const SurfaceQuery q(makeBox(Vec3(0.1, 0.06, 0.04)));
  double t = 0;
  int tri = -1;
  // from the +x face inward: leaves through the -x face, 0.1 m on
  ASSERT_TRUE(q.firstHit(Vec3(0.05, 0.01, 0.005), Vec3(-1, 0, 0), 1e-6, t, tri));
  EXPECT_NEAR(t, 0.1, 1e-12);
  // t_max shorter than the box: no hit
  EXPECT_FALSE(q.firstHit(Vec3(0.05, 0.01, 0.005), Vec3(-1, 0, 0), 1e-6, t, tri, 0.09));
  EXPECT_TRUE(q.segmentCrosses(Vec3(0, 0, 0), Vec3(0, 0, 0.05)));    // inside -> outside
  EXPECT_FALSE(q.segmentCrosses(Vec3(0, 0, 0), Vec3(0, 0, 0.015)));  // inside the box
  EXPECT_FALSE(q.segmentCrosses(Vec3(0.1, 0, 0), Vec3(0.1, 0, 0.2)));  // beside it
}

TEST(TriangleCrossings, PointsLieOnBothTriangles) {
  // a triangle in z = 0 and one standing in x = 0.2 through it: they cross along x = 0.2, z = 0,
  // y in [0, 0.2]
  const std::array<Vec3, 3> flat = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const std::array<Vec3, 3> standing = {Vec3(0.2, -0.1, -0.5), Vec3(0.2, 0.3, -0.5), Vec3(0.2, 0.1, 0.5)};
  std::vector<Vec3> out;
  triangleCrossings(flat, standing, out);
  ASSERT_GE(out.size(), 2u);  // (0.2, 0, 0) lies on an edge of each: it may come twice
  for (const Vec3& p : out) {
    EXPECT_NEAR(p.x(), 0.2, 1e-12);
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
    EXPECT_LT(segmentTriangleDistance2(p, p, flat[0], flat[1], flat[2]), 1e-24);
    EXPECT_LT(segmentTriangleDistance2(p, p, standing[0], standing[1], standing[2]), 1e-24);
  }
  // apart, or in one plane: none
  out.clear();
  triangleCrossings(flat, {Vec3(0.2, -0.1, 0.1), Vec3(0.2, 0.3, 0.1), Vec3(0.2, 0.1, 0.5)}, out);
  triangleCrossings(flat, {Vec3(0.1, 0.1, 0), Vec3(0.3, 0.1, 0), Vec3(0.1, 0.3, 0)}, out);
  EXPECT_TRUE(out.empty());
}
