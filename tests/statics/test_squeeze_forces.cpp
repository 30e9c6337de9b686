// Balanced squeeze forces (statics/squeeze_forces.hpp): against the analytic antipodal pair, the
// balance of every answer (zero net force and torque about any point), the friction cones and
// normal bounds of the LP's answer, and the least-squares fallback's closed form.
#include <gtest/gtest.h>

#include <random>

#include "graspgen/statics/squeeze_forces.hpp"

namespace graspgen {
namespace {

Vec6 netWrench(const std::vector<Vec3>& p, const VecX& f, const Vec3& about) {
  Vec6 w = Vec6::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3 fi = f.segment<3>(3 * Eigen::Index(i));
    w.head<3>() += fi;
    w.tail<3>() += (p[i] - about).cross(fi);
  }
  return w;
}

TEST(SqueezeForces, AnAntipodalPairPressesAlongTheLineWithinTheBounds) {
  // two contacts facing each other along x: any balanced pair is equal, opposite and on the line
  const std::vector<Vec3> p{{0.03, 0, 0}, {-0.03, 0, 0}}, n{{-1, 0, 0}, {2, 0, 0}};
  const SqueezeForces s = balancedSqueezeForces(p, n, Vec3(0.01, 0.02, 0), 5.0, 0.5);
  ASSERT_TRUE(s.in_cones);
  EXPECT_LT(netWrench(p, s.f, Vec3::Zero()).norm(), 1e-9);
  EXPECT_NEAR(s.f.segment<3>(0).x(), -s.f.segment<3>(3).x(), 1e-9);
  EXPECT_GE(-s.f[0], 0.25 * 5.0 - 1e-9);
  EXPECT_LE(-s.f[0], 5.0 + 1e-9);
  EXPECT_LT(s.f.segment<2>(1).norm() + s.f.segment<2>(4).norm(), 1e-9) << "no tangential part is needed";
}

TEST(SqueezeForces, BalancedInsideTheConesForUnevenContactsOnASphere) {
  // the bare normals of three fingers on one side and a thumb on the other push the object away
  // (net force ~ 2 x force): the balanced forces do not, and keep to the cones and the bounds
  std::vector<Vec3> p, n;
  for (const Vec3& d : {Vec3(1, 0.3, 0.1), Vec3(1, -0.2, 0.3), Vec3(1, 0, -0.35), Vec3(-1, 0.05, 0)}) {
    p.push_back(0.04 * d.normalized());
    n.push_back(-d.normalized());
  }
  const double force = 5.0, mu = 0.5;
  VecX bare(12);
  for (int i = 0; i < 4; ++i) bare.segment<3>(3 * i) = force * n[size_t(i)];
  ASSERT_GT(netWrench(p, bare, Vec3::Zero()).head<3>().norm(), force) << "precondition: the bare normals are unbalanced";
  const SqueezeForces s = balancedSqueezeForces(p, n, Vec3::Zero(), force, mu);
  ASSERT_TRUE(s.in_cones);
  for (const Vec3& about : {Vec3(0, 0, 0), Vec3(0.1, -0.2, 0.05)}) EXPECT_LT(netWrench(p, s.f, about).norm(), 1e-9);
  for (int i = 0; i < 4; ++i) {
    const Vec3 fi = s.f.segment<3>(3 * i), ni = n[size_t(i)];
    const double normal = fi.dot(ni);
    EXPECT_GE(normal, 0.25 * force - 1e-9) << i;
    EXPECT_LE(normal, force + 1e-9) << i;
    EXPECT_LE((fi - normal * ni).norm(), 0.8 * mu * normal + 1e-9) << "inside the (inner) cone " << i;
  }
}

TEST(SqueezeForces, WithoutACommonSqueezeTheFallbackIsTheClosestBalancedSet) {
  // a lone contact cannot be squeezed: the closest balanced force is none; two contacts pressing
  // the same way (no friction to hold them): the projection f0 - G^T (G G^T)^-1 G f0, balanced
  EXPECT_LT(balancedSqueezeForces({Vec3(0.02, 0, 0)}, {Vec3(-1, 0, 0)}, Vec3::Zero(), 5.0, 0.5).f.norm(), 1e-9);
  const std::vector<Vec3> p{{0.02, 0, 0}, {0.02, 0.01, 0}, {-0.01, 0.03, 0.02}}, n{{-1, 0, 0}, {-1, 0.1, 0}, {0, -1, 0}};
  const SqueezeForces s = balancedSqueezeForces(p, n, Vec3::Zero(), 5.0, 0.0);
  EXPECT_FALSE(s.in_cones);
  EXPECT_LT(netWrench(p, s.f, Vec3(0.3, 0, 0)).norm(), 1e-9);
  // closest: f0 - f is orthogonal to the balanced set (the null space of G), so moving along a
  // balanced direction b cannot bring f nearer f0
  VecX f0(9);
  for (int i = 0; i < 3; ++i) f0.segment<3>(3 * i) = 5.0 * n[size_t(i)].normalized();
  std::mt19937 rng(3);
  std::normal_distribution<double> N;
  for (int t = 0; t < 20; ++t) {
    VecX r(9);
    for (int i = 0; i < 9; ++i) r[i] = N(rng);
    // make r balanced: remove its net wrench by the same projection, computed independently
    MatX G = MatX::Zero(6, 9);
    for (int i = 0; i < 3; ++i) {
      G.block<3, 3>(0, 3 * i).setIdentity();
      const Vec3 x = p[size_t(i)];
      G.block<3, 3>(3, 3 * i) << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
    }
    const VecX b = r - G.transpose() * (G * G.transpose()).inverse() * (G * r);
    ASSERT_LT((G * b).norm(), 1e-9);
    EXPECT_NEAR((f0 - s.f).dot(b), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace graspgen
