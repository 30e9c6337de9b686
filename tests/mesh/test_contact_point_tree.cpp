// The contact point tree against brute force on thousands of random spheres (small to large
// radii, centres inside and outside the cloud), for leaf sizes 1 and 8, plus its invariants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "graspgen/core/error.hpp"
#include "graspgen/core/rng.hpp"
#include "graspgen/mesh/contact_point_tree.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "mesh_test_util.hpp"

using namespace graspgen;

namespace {

std::vector<Vec3> cloud(int n, std::uint64_t seed) {
  // points on a box surface plus a few clusters and exact duplicates (ties in the median split)
  std::vector<Vec3> p = test::randomSurfacePoints(makeBox(Vec3(0.2, 0.1, 0.05)), n, seed);
  for (int i = 0; i < 50; ++i) p.push_back(p[i]);
  Rng rng(seed + 1);
  for (int i = 0; i < 200; ++i) p.push_back(Vec3(0.3, 0.0, 0.0) + 0.001 * rng.unitVector());
  return p;
}

void checkInvariants(const ContactPointTree& t) {
  const auto& idx = t.index();
  std::vector<int> sorted = idx;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < static_cast<int>(sorted.size()); ++i) ASSERT_EQ(sorted[i], i);  // a permutation
  for (const auto& n : t.nodes()) {
    for (int i = n.begin; i < n.end; ++i) {
      const Vec3& p = t.points()[idx[i]];
      ASSERT_TRUE((p.array() >= n.box.lo.array()).all() && (p.array() <= n.box.hi.array()).all());
    }
    if (n.left < 0) {
      EXPECT_LE(n.end - n.begin, t.leafSize());
    } else {
      const auto &l = t.nodes()[n.left], &r = t.nodes()[n.right];
      EXPECT_EQ(l.begin, n.begin);
      EXPECT_EQ(l.end, r.begin);
      EXPECT_EQ(r.end, n.end);
      EXPECT_LE(std::abs((l.end - l.begin) - (r.end - r.begin)), 1);  // median split
    }
  }
  const double n = static_cast<double>(t.points().size());
  EXPECT_LE(t.depth(), static_cast<int>(std::ceil(std::log2(n))) + 1);
}

void compareWithBruteForce(int leaf) {
  const std::vector<Vec3> pts = cloud(3000, 21);
  const ContactPointTree tree(pts, leaf);
  checkInvariants(tree);
  Rng rng(1234);
  std::vector<int> got;
  TreeQueryStats stats;
  int nonempty = 0, empty = 0;
  for (int q = 0; q < 4000; ++q) {
    // centres from 0.1 m outside the cloud's box to inside it; radii from 0 to 0.15 m
    const Vec3 c(rng.uniform(-0.2, 0.4), rng.uniform(-0.15, 0.15), rng.uniform(-0.12, 0.12));
    const double r = q % 4 == 0 ? rng.uniform(0.0, 0.005) : rng.uniform(0.0, 0.15);
    std::vector<int> want;
    for (int i = 0; i < static_cast<int>(pts.size()); ++i)
      if ((pts[i] - c).squaredNorm() <= r * r) want.push_back(i);
    tree.querySphere(c, r, got, stats);
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, want) << "query " << q;
    ASSERT_EQ(tree.anyInSphere(c, r), !want.empty()) << "query " << q;
    (want.empty() ? empty : nonempty) += 1;
  }
  EXPECT_GT(empty, 400);  // both kinds of answer well represented
  EXPECT_GT(nonempty, 400);
  EXPECT_GT(stats.nodes_visited, 0);
  // a sphere holding exactly one known point
  tree.querySphere(pts[7], 0.0, got);
  EXPECT_NE(std::find(got.begin(), got.end(), 7), got.end());
}

}  // namespace

TEST(ContactPointTree, MatchesBruteForceLeaf1) { compareWithBruteForce(1); }
TEST(ContactPointTree, MatchesBruteForceLeaf8) { compareWithBruteForce(8); }

TEST(ContactPointTree, PruningVisitsFewNodes) {
  const std::vector<Vec3> pts = test::randomSurfacePoints(makeIcosphere(0.1, 3), 20000, 3);
  const ContactPointTree tree(pts, 1);
  TreeQueryStats far, small;
  EXPECT_FALSE(tree.anyInSphere(Vec3(1, 0, 0), 0.1, far));
  EXPECT_LE(far.nodes_visited, 1);  // the root box already misses
  std::vector<int> out;
  tree.querySphere(pts[0], 0.005, out, small);
  EXPECT_LT(small.nodes_visited, static_cast<std::int64_t>(tree.nodes().size()) / 20);
}

TEST(ContactPointTree, EdgeCases) {
  const ContactPointTree none(std::vector<Vec3>{}, 1);
  std::vector<int> out{5};
  none.querySphere(Vec3::Zero(), 1.0, out);
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(none.anyInSphere(Vec3::Zero(), 1.0));
  const ContactPointTree one(std::vector<Vec3>{Vec3(1, 2, 3)}, 1);
  EXPECT_TRUE(one.anyInSphere(Vec3(1, 2, 3.5), 0.5));   // on the sphere: closed ball
  EXPECT_FALSE(one.anyInSphere(Vec3(1, 2, 3.5), 0.49));
  EXPECT_FALSE(one.anyInSphere(Vec3(1, 2, 3), -1.0));   // negative radius: empty ball
  EXPECT_THROW(ContactPointTree(std::vector<Vec3>{Vec3::Zero()}, 0), Error);
}
