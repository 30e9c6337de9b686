// Diversity of a grasp list in palm-pose space: the greedy "distinct at (d, angle)" count on
// analytic layouts (a line of palms, rotated copies, both), and farthest-point thinning (one grasp
// per cluster, rank order kept, deterministic).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "graspgen/core/rng.hpp"
#include "graspgen/grasp/grasp_diversity.hpp"

using namespace graspgen;

namespace {

constexpr double kDeg = M_PI / 180;

Grasp at(const Vec3& p, double yaw_deg = 0, const Vec3& axis = Vec3::UnitZ()) {
  Grasp g;
  g.X_OP.translation() = p;
  g.X_OP.linear() = Eigen::AngleAxisd(yaw_deg * kDeg, axis.normalized()).toRotationMatrix();
  return g;
}

std::vector<Grasp> line(int n, double spacing) {
  std::vector<Grasp> g;
  for (int i = 0; i < n; ++i) g.push_back(at(Vec3(i * spacing, 0.1, -0.2)));
  return g;
}

}  // namespace

TEST(GraspDiversity, PoseDistanceAndAngle) {
  const Grasp a = at(Vec3(0.01, 0.02, 0.03), 0), b = at(Vec3(0.01, 0.05, 0.07), 30, Vec3(1, 1, 0));
  EXPECT_NEAR(palmDistance(a, b), 0.05, 1e-15);
  EXPECT_NEAR(palmAngle(a, b), 30 * kDeg, 1e-12);
  EXPECT_NEAR(palmAngle(b, a), 30 * kDeg, 1e-12);
  EXPECT_NEAR(palmAngle(a, at(Vec3::Zero(), 1e-4)), 1e-4 * kDeg, 1e-15);  // accurate near 0
  EXPECT_NEAR(palmAngle(a, at(Vec3::Zero(), 180)), M_PI, 1e-12);
  EXPECT_NEAR(palmPoseDistance(a, b, 0.1), std::hypot(0.05, 0.1 * 30 * kDeg), 1e-12);
}

TEST(GraspDiversity, LineOfPalms5mmApart) {
  // 21 palms 5 mm apart (0..100 mm): at 12 mm each kept palm covers the next two -> every third
  // (0, 15, 30, ..., 90 mm) = 7; at 22 mm every fifth (0, 25, 50, 75, 100) = 5; at 1 mm all 21
  const std::vector<Grasp> g = line(21, 0.005);
  EXPECT_EQ(distinctGrasps(g, 0.012, 10 * kDeg), 7u);
  EXPECT_EQ(distinctGrasps(g, 0.022, 10 * kDeg), 5u);
  EXPECT_EQ(distinctGrasps(g, 0.001, 10 * kDeg), 21u);
  const std::vector<size_t> cover = palmPoseCover(g, 0.022, 10 * kDeg);
  EXPECT_EQ(cover, (std::vector<size_t>{0, 5, 10, 15, 20}));
  // the summary's criteria: 6 mm spacing, 20 palms -> every other at 10 mm, every fourth at 20 mm
  const std::vector<Grasp> h = line(20, 0.006);
  EXPECT_EQ(distinctGrasps(h, 0.010, 10 * kDeg), 10u);
  EXPECT_EQ(distinctGrasps(h, 0.020, 20 * kDeg), 5u);
  EXPECT_EQ(distinctGrasps({}, 0.010, 10 * kDeg), 0u);
}

TEST(GraspDiversity, RotatedCopiesAtOnePosition) {
  // 36 copies turned 0, 5, ..., 175 deg about one axis: at 12 deg every third is kept -> 12;
  // at 22 deg every fifth -> 8 (0, 25, ..., 175); the position tolerance alone merges nothing
  std::vector<Grasp> g;
  for (int i = 0; i < 36; ++i) g.push_back(at(Vec3(0.02, 0, 0), 5.0 * i, Vec3(0.3, -1, 2)));
  EXPECT_EQ(distinctGrasps(g, 0.010, 12 * kDeg), 12u);
  EXPECT_EQ(distinctGrasps(g, 0.010, 22 * kDeg), 8u);
  EXPECT_EQ(distinctGrasps(g, 1.0, 0.5 * kDeg), 36u);
}

TEST(GraspDiversity, SameNeedsBothPositionAndAngle) {
  const Grasp a = at(Vec3::Zero(), 0);
  EXPECT_TRUE(samePalmPose(a, at(Vec3(0.009, 0, 0), 9), 0.010, 10 * kDeg));
  EXPECT_FALSE(samePalmPose(a, at(Vec3(0.009, 0, 0), 11), 0.010, 10 * kDeg));  // angle too far
  EXPECT_FALSE(samePalmPose(a, at(Vec3(0.011, 0, 0), 9), 0.010, 10 * kDeg));   // position too far
  // a grid of 3 positions 30 mm apart x 3 orientations 30 deg apart: 9 distinct at (10 mm, 10 deg),
  // 3 when the angle tolerance is 90 deg, 3 when the position tolerance is 1 m
  std::vector<Grasp> g;
  for (int p = 0; p < 3; ++p)
    for (int r = 0; r < 3; ++r) g.push_back(at(Vec3(0.03 * p, 0, 0), 30.0 * r, Vec3::UnitX()));
  EXPECT_EQ(distinctGrasps(g, 0.010, 10 * kDeg), 9u);
  EXPECT_EQ(distinctGrasps(g, 0.010, 90 * kDeg), 3u);
  EXPECT_EQ(distinctGrasps(g, 1.0, 10 * kDeg), 3u);
}

TEST(GraspDiversity, CoverKeepsTheBestOfACluster) {
  // ranked list: grasp 0 and grasp 2 are near each other; grasp 1 is far: cover = {0, 1}
  const std::vector<Grasp> g = {at(Vec3(0, 0, 0)), at(Vec3(0.5, 0, 0)), at(Vec3(0.003, 0, 0), 3)};
  EXPECT_EQ(palmPoseCover(g, 0.010, 10 * kDeg), (std::vector<size_t>{0, 1}));
}

TEST(GraspDiversity, ThinningKeepsOnePerCluster) {
  // 4 clusters of 10 grasps (jitter <= 2 mm and 2 deg), centres 0.3 m apart, interleaved in the
  // ranked list; thinned to 4: one grasp of each cluster, in list order, the first being grasp 0
  const Vec3 centres[4] = {Vec3(0, 0, 0), Vec3(0.3, 0, 0), Vec3(0, 0.3, 0), Vec3(0, 0, 0.3)};
  std::vector<Grasp> g;
  for (int i = 0; i < 40; ++i) {
    const double j = (i * 7 % 10) / 10.0;  // 0..0.9, deterministic jitter
    g.push_back(at(centres[i % 4] + Vec3(0.002 * j, -0.001 * j, 0.0015 * j), 2.0 * j, Vec3(1, 2, 3)));
    g.back().rank = i + 1;
    g.back().frame_index = std::uint64_t(i);
  }
  const std::vector<size_t> idx = thinIndices(g, 4, 0.1);
  ASSERT_EQ(idx.size(), 4u);
  EXPECT_EQ(idx[0], 0u);
  std::vector<int> cluster_seen(4, 0);
  for (size_t k = 0; k < idx.size(); ++k) {
    ++cluster_seen[idx[k] % 4];
    if (k > 0) { EXPECT_LT(idx[k - 1], idx[k]); }  // rank order
  }
  EXPECT_EQ(cluster_seen, (std::vector<int>{1, 1, 1, 1}));
  EXPECT_EQ(thinIndices(g, 4, 0.1), idx);  // deterministic
  // thinning to 8 keeps two per cluster
  std::vector<int> two(4, 0);
  for (size_t i : thinIndices(g, 8, 0.1)) ++two[i % 4];
  EXPECT_EQ(two, (std::vector<int>{2, 2, 2, 2}));
  // thinGrasps keeps those grasps and re-numbers ranks
  std::vector<Grasp> t = g;
  thinGrasps(t, 4, 0.1);
  ASSERT_EQ(t.size(), 4u);
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t[k].frame_index, std::uint64_t(idx[k]));
    EXPECT_EQ(t[k].rank, int(k + 1));
  }
}

TEST(GraspDiversity, ThinningUsesTheAngleThroughTheLength) {
  // one position, orientations 0, 10, 20, 90 deg about z, then a palm 5 mm away at 0 deg: with a
  // characteristic length of 0.1 m, 90 deg (0.157 m) is farther than 5 mm; with 1 mm/rad it is not
  const std::vector<Grasp> g = {at(Vec3::Zero(), 0), at(Vec3::Zero(), 10), at(Vec3::Zero(), 20),
                                at(Vec3::Zero(), 90), at(Vec3(0.005, 0, 0), 0)};
  EXPECT_EQ(thinIndices(g, 2, 0.1), (std::vector<size_t>{0, 3}));
  EXPECT_EQ(thinIndices(g, 2, 0.001), (std::vector<size_t>{0, 4}));
  EXPECT_EQ(thinIndices(g, 10, 0.1).size(), 5u);  // n >= size: everything, in order
  EXPECT_TRUE(thinIndices(g, 0, 0.1).empty());
}

TEST(GraspDiversity, PalmReachIsTheMedianPalmToContactsDistance) {
  auto withContacts = [](const Vec3& palm, std::vector<Vec3> contacts) {
    Grasp g = at(palm);
    for (const Vec3& c : contacts) {
      FingerContact f;
      f.in_contact = true;
      f.p_O = c;
      g.fingers.push_back(f);
    }
    FingerContact rest;  // a resting finger does not count
    rest.p_O = Vec3(5, 5, 5);
    g.fingers.push_back(rest);
    return g;
  };
  const std::vector<Grasp> g = {withContacts(Vec3::Zero(), {Vec3(0.1, 0.01, 0), Vec3(0.1, -0.01, 0)}),   // 0.1
                                withContacts(Vec3(1, 0, 0), {Vec3(1, 0.2, 0.01), Vec3(1, 0.2, -0.01)}),   // 0.2
                                withContacts(Vec3::Zero(), {Vec3(0, 0, 0.05)}),                           // 0.05
                                at(Vec3::Zero())};                                                         // none
  EXPECT_NEAR(palmReach(g), 0.1, 1e-15);
  EXPECT_EQ(palmReach({at(Vec3::Zero())}), 0.1);
}

TEST(GraspDiversity, ThinningMatchesBruteForceFarthestPointsWithTies) {
  // grasp_diversity.hpp: the best-ranked grasp first, then repeatedly the grasp farthest from the
  // chosen ones, ties to the earlier. Palms on a 4 x 4 grid of quarter metres (exact distances:
  // many ties) in a shuffled order, same orientation; the brute force recomputes every distance
  std::vector<Grasp> g;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y) {
      Grasp a;
      a.X_OP = Pose::Identity();
      a.X_OP.translation() = Vec3(0.25 * x, 0.25 * y, 0);
      g.push_back(a);
    }
  Rng rng(5);
  for (size_t i = g.size(); i > 1; --i) std::swap(g[i - 1], g[rng.below(i)]);
  for (size_t n = 1; n <= g.size(); ++n) {
    std::vector<size_t> chosen = {0};
    while (chosen.size() < n) {
      size_t best = g.size();
      double best_d = -1;
      for (size_t i = 0; i < g.size(); ++i) {
        if (std::find(chosen.begin(), chosen.end(), i) != chosen.end()) continue;
        double d = 1e300;
        for (size_t c : chosen) d = std::min(d, (g[i].X_OP.translation() - g[c].X_OP.translation()).norm());
        if (d > best_d) { best_d = d; best = i; }
      }
      chosen.push_back(best);
    }
    std::sort(chosen.begin(), chosen.end());
    EXPECT_EQ(thinIndices(g, n, 0.1), chosen) << "n = " << n;
  }
}

namespace {

// n points uniform by area on a sphere of radius R (Fibonacci lattice)
std::vector<Vec3> fibonacciSphere(int n, double R) {
  std::vector<Vec3> p;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
    p.push_back(R * Vec3(r * std::cos(golden * i), r * std::sin(golden * i), z));
  }
  return p;
}

Grasp touching(const std::vector<Vec3>& contacts, bool as_links = false) {
  Grasp g;
  for (const Vec3& c : contacts) {
    FingerContact f;
    f.in_contact = true;
    f.p_O = c;
    (as_links ? g.link_contacts : g.fingers).push_back(f);
  }
  return g;
}

}  // namespace

TEST(ContactCoverage, ASphereCapIsRSquaredOverFourRSquared) {
  // the points within chord distance r of a point of a sphere of radius R form a cap of height
  // h = r^2 / (2R): area 2 pi R h, a share h / (2R) = r^2 / (4 R^2) of the sphere
  const double R = 0.05, r = 0.01;
  const std::vector<Vec3> sphere = fibonacciSphere(40000, R);
  const double cap = r * r / (4 * R * R);  // 0.01
  ContactCoverage c = contactCoverage({touching({Vec3(0, 0, R)})}, sphere, r);
  EXPECT_NEAR(c.surface_share, cap, 0.02 * cap);
  EXPECT_EQ(c.regions, 1u);
  EXPECT_EQ(c.contacts, 1u);
  // antipodal contacts in two grasps, a third near the first (same region), a filtered one not counted
  Grasp a = touching({Vec3(0, 0, R), Vec3(0, 0, -R)});
  Grasp b = touching({Vec3(0.004, 0, std::sqrt(R * R - 0.004 * 0.004))}, true);
  FingerContact filtered;
  filtered.p_O = Vec3(R, 0, 0);
  b.fingers.push_back(filtered);
  c = contactCoverage({a, b}, sphere, r);
  EXPECT_EQ(c.contacts, 3u);
  EXPECT_EQ(c.regions, 2u);
  // the third cap overlaps the first: more than two caps' worth, less than three
  EXPECT_GT(c.surface_share, 2 * cap * 1.02);
  EXPECT_LT(c.surface_share, 3 * cap);
  // six contacts at the octahedron's vertices: six disjoint caps
  std::vector<Vec3> six;
  for (int k = 0; k < 3; ++k) { six.push_back(R * Vec3::Unit(k)); six.push_back(-R * Vec3::Unit(k)); }
  c = contactCoverage({touching(six)}, sphere, r);
  EXPECT_NEAR(c.surface_share, 6 * cap, 0.02 * 6 * cap);
  EXPECT_EQ(c.regions, 6u);
}

TEST(ContactCoverage, ADiscOnABoxFaceAndTheRegionCount) {
  // a 0.1 m square face sampled every 0.5 mm; a contact in its middle covers pi r^2 of 0.01 m^2
  std::vector<Vec3> face;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) face.push_back(Vec3(-0.05 + (i + 0.5) * 5e-4, -0.05 + (j + 0.5) * 5e-4, 0.02));
  const double r = 0.01;
  ContactCoverage c = contactCoverage({touching({Vec3(0, 0, 0.02)})}, face, r);
  EXPECT_NEAR(c.surface_share, M_PI * r * r / 0.01, 0.01 * M_PI * r * r / 0.01);
  // contacts 15 mm apart along a line: each more than r from the one kept before it
  std::vector<Vec3> row;
  for (int i = 0; i < 5; ++i) row.push_back(Vec3(-0.03 + 0.015 * i, 0, 0.02));
  EXPECT_EQ(contactCoverage({touching(row)}, face, r).regions, 5u);
  // 4 mm apart (0, 4, ... 24 mm): 0 kept, 4 and 8 within r of it, 12 kept, 16 and 20 near 12, 24 kept
  row.clear();
  for (int i = 0; i < 7; ++i) row.push_back(Vec3(-0.03 + 0.004 * i, 0, 0.02));
  EXPECT_EQ(contactCoverage({touching(row)}, face, r).regions, 3u);
  EXPECT_EQ(contactCoverage({}, face, r).surface_share, 0.0);
  EXPECT_EQ(contactCoverage({touching(row)}, {}, r).surface_share, 0.0);
}
