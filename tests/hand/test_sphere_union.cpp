// SphereUnion against the plain test of every sphere: random sphere sets, random points, and
// points on and a hair either side of each sphere's surface (where a voxel's inside / outside
// call would go wrong first)
#include <gtest/gtest.h>

#include "graspgen/core/rng.hpp"
#include "graspgen/hand/sphere_union.hpp"

namespace graspgen {
namespace {

bool inAny(const std::vector<WorkspaceSphere>& spheres, const Vec3& p) {
  for (const WorkspaceSphere& s : spheres)
    if ((p - s.centre_P).squaredNorm() <= s.radius * s.radius) return true;
  return false;
}

TEST(SphereUnion, AgreesWithTestingEverySphere) {
  Rng rng(3);
  int inside = 0, outside = 0, near_surface = 0;
  for (int set = 0; set < 40; ++set) {
    std::vector<WorkspaceSphere> spheres;
    const int n = 1 + int(rng.below(40));
    for (int i = 0; i < n; ++i)
      spheres.push_back({Vec3(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(0.0, 0.1)), rng.uniform(0.001, 0.03)});
    const SphereUnion u(spheres, 1 + int(rng.below(30)));
    for (int k = 0; k < 3000; ++k) {
      const Vec3 p(rng.uniform(-0.09, 0.09), rng.uniform(-0.09, 0.09), rng.uniform(-0.04, 0.14));
      const bool expect = inAny(spheres, p);
      ASSERT_EQ(u.contains(p), expect) << "set " << set << " point " << k;
      (expect ? inside : outside)++;
    }
    for (const WorkspaceSphere& s : spheres)
      for (int k = 0; k < 50; ++k) {
        const Vec3 d = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
        for (double f : {1.0 - 1e-12, 1.0, 1.0 + 1e-12}) {
          const Vec3 p = s.centre_P + f * s.radius * d;
          ASSERT_EQ(u.contains(p), inAny(spheres, p)) << "set " << set;
          ++near_surface;
        }
      }
  }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 10000);
  EXPECT_GT(near_surface, 10000);
  EXPECT_FALSE(SphereUnion().contains(Vec3::Zero()));
}

}  // namespace
}  // namespace graspgen
