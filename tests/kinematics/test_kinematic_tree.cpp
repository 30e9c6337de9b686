// The kinematic tree of hands and arms against hand-computed chains: a planar 2-link arm (FK in
// closed form), a tree with a prismatic joint, a mimic joint and a fixed offset (Jacobian against
// central differences, linear and angular rows), the subset FK against the whole FK, and the
// damped least squares loop: round trips on the planar arm, limits held, a stall restored.
#include <gtest/gtest.h>

#include <cmath>

#include "graspgen/core/rng.hpp"
#include "graspgen/kinematics/damped_least_squares.hpp"
#include "graspgen/kinematics/kinematic_tree.hpp"

using namespace graspgen;

namespace {

constexpr double kL1 = 0.4, kL2 = 0.25;

TreeJoint joint(JointType type, int parent, int child, const Vec3& origin, const Vec3& axis, int actuated) {
  TreeJoint j;
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.X_parent_joint = Pose::Identity();
  j.X_parent_joint.translation() = origin;
  j.axis = axis;
  j.actuated = actuated;
  return j;
}

// links 0 (base), 1, 2, 3 (tip, fixed kL2 beyond link 2); joints about z
KinematicTree planarArm() {
  KinematicTree t;
  t.joints.push_back(joint(JointType::Revolute, 0, 1, Vec3::Zero(), Vec3::UnitZ(), 0));
  t.joints.push_back(joint(JointType::Revolute, 1, 2, Vec3(kL1, 0, 0), Vec3::UnitZ(), 1));
  t.joints.push_back(joint(JointType::Fixed, 2, 3, Vec3(kL2, 0, 0), Vec3::UnitZ(), -1));
  return t;
}

Vec3 planarTip(double q1, double q2) {
  return Vec3(kL1 * std::cos(q1) + kL2 * std::cos(q1 + q2), kL1 * std::sin(q1) + kL2 * std::sin(q1 + q2), 0);
}

// links 0..4: a revolute about a tilted axis, a prismatic slide, a mimic revolute (2 q[0] + 0.1)
// about x, a fixed end; columns q[0], q[1]
KinematicTree mixedTree() {
  KinematicTree t;
  t.joints.push_back(joint(JointType::Revolute, 0, 1, Vec3(0.01, 0.02, 0.03), Vec3(1, 2, 3).normalized(), 0));
  t.joints.push_back(joint(JointType::Prismatic, 1, 2, Vec3(0.1, 0, 0), Vec3(0, 0.6, 0.8), 1));
  TreeJoint m = joint(JointType::Revolute, 2, 3, Vec3(0, 0.05, 0.02), Vec3::UnitX(), -1);
  m.mimic_source = 0;
  m.mimic_multiplier = 2.0;
  m.mimic_offset = 0.1;
  m.X_parent_joint.linear() = Eigen::AngleAxisd(0.3, Vec3::UnitY()).toRotationMatrix();
  t.joints.push_back(m);
  t.joints.push_back(joint(JointType::Fixed, 3, 4, Vec3(0.07, -0.02, 0.04), Vec3::UnitX(), -1));
  return t;
}

}  // namespace

TEST(KinematicTree, PlanarArmMatchesClosedForm) {
  const KinematicTree t = planarArm();
  TreeData d = makeTreeData(t, 4);
  Rng rng(3);
  for (int k = 0; k < 100; ++k) {
    VecX q(2);
    q << rng.uniform(-M_PI, M_PI), rng.uniform(-M_PI, M_PI);
    forwardKinematics(t, d, q);
    EXPECT_LT((d.X_PL[3].translation() - planarTip(q[0], q[1])).norm(), 1e-15);
    // the tip frame is turned by q1 + q2 about z
    EXPECT_LT((d.X_PL[3].linear() - Eigen::AngleAxisd(q[0] + q[1], Vec3::UnitZ()).toRotationMatrix()).norm(), 1e-14);
    // the second joint frame sits at the end of the first link, before its own motion
    EXPECT_LT((d.X_PJ[1].translation() - Vec3(kL1 * std::cos(q[0]), kL1 * std::sin(q[0]), 0)).norm(), 1e-15);
  }
}

TEST(KinematicTree, JacobianMatchesCentralDifferences) {
  const KinematicTree t = mixedTree();
  const std::vector<int> chain{0, 1, 2, 3}, columns{0, 1};
  TreeData d = makeTreeData(t, 5), dp = d, dm = d;
  Rng rng(5);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    VecX q(2);
    q << rng.uniform(-2, 2), rng.uniform(-0.1, 0.1);
    forwardKinematics(t, d, q);
    const Vec3 p = d.X_PL[4].translation();
    Eigen::Matrix<double, 6, 2> J = Eigen::Matrix<double, 6, 2>::Zero();
    chainJacobian(t, d, chain, columns, p, J);
    Eigen::Matrix3Xd J3 = Eigen::Matrix3Xd::Zero(3, 2);
    chainJacobian(t, d, chain, columns, p, J3);
    EXPECT_EQ((J3 - J.topRows<3>()).norm(), 0.0);  // 3 rows: the same linear part
    for (int c = 0; c < 2; ++c) {
      VecX qp = q, qm = q;
      qp[c] += h;
      qm[c] -= h;
      forwardKinematics(t, dp, qp);
      forwardKinematics(t, dm, qm);
      const Vec3 v = (dp.X_PL[4].translation() - dm.X_PL[4].translation()) / (2 * h);
      const Eigen::AngleAxisd w(dp.X_PL[4].linear() * dm.X_PL[4].linear().transpose());
      EXPECT_LT((v - J.block<3, 1>(0, c)).norm(), 1e-7) << "column " << c;
      EXPECT_LT((w.angle() * w.axis() / (2 * h) - J.block<3, 1>(3, c)).norm(), 1e-7) << "column " << c;
    }
  }
}

TEST(KinematicTree, JacobianHoldsJointsOutsideTheColumns) {
  const KinematicTree t = mixedTree();
  TreeData d = makeTreeData(t, 5);
  VecX q(2);
  q << 0.4, 0.05;
  forwardKinematics(t, d, q);
  // only q[1] planned: the revolute and its mimic are held, the slide moves along its axis
  Eigen::Matrix<double, 6, 1> J = Eigen::Matrix<double, 6, 1>::Zero();
  chainJacobian(t, d, {0, 1, 2, 3}, {1}, d.X_PL[4].translation(), J);
  EXPECT_LT((J.head<3>() - d.X_PJ[1].linear() * t.joints[1].axis).norm(), 1e-15);
  EXPECT_EQ(J.tail<3>().norm(), 0.0);
}

TEST(KinematicTree, SubsetForwardKinematicsIsTheWholeFk) {
  const KinematicTree t = mixedTree();
  TreeData whole = makeTreeData(t, 5), part = makeTreeData(t, 5);
  VecX q(2);
  q << 0.3, 0.02;
  forwardKinematics(t, part, q);
  q[1] = -0.04;  // only the slide and what follows change
  forwardKinematics(t, whole, q);
  forwardKinematics(t, part, q, {0, 1, 2, 3}, 1);
  for (int l = 0; l < 5; ++l) EXPECT_EQ((whole.X_PL[l].matrix() - part.X_PL[l].matrix()).norm(), 0.0) << "link " << l;
}

namespace {
// the planar tip reaching a point: Gauss-Newton with damping, q clamped to [lo, hi]
struct PlanarReach {
  const KinematicTree& t;
  TreeData d;
  Vec3 target;
  double lo, hi;
  VecX q = VecX::Zero(2), q_old = VecX::Zero(2);
  Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Zero(3, 2);
  double err = 0;
  int stalls = 0;
  double error() {
    forwardKinematics(t, d, q);
    return (target - d.X_PL[3].translation()).norm();
  }
  bool converged() const { return err < 1e-12; }
  void linearise() {
    J.setZero();
    chainJacobian(t, d, {0, 1, 2}, {0, 1}, d.X_PL[3].translation(), J);
    q_old = q;
  }
  bool tryStep(double lambda) {
    const Eigen::Matrix2d A = J.transpose() * J + lambda * Eigen::Matrix2d::Identity();
    const Vec3 e = target - d.X_PL[3].translation();
    q = (q_old + A.ldlt().solve(J.transpose() * e)).cwiseMax(lo).cwiseMin(hi);
    const double e_new = error();
    if (e_new < err) {
      err = e_new;
      return true;
    }
    q = q_old;
    error();
    return false;
  }
  void stalled() { ++stalls; }
};
}  // namespace

TEST(DampedLeastSquares, PlanarRoundTrips) {
  const KinematicTree t = planarArm();
  Rng rng(11);
  int solved = 0;
  for (int k = 0; k < 200; ++k) {
    // the target from FK of a configuration with the elbow bent one way: the start is bent too
    const double q1 = rng.uniform(-M_PI, M_PI), q2 = rng.uniform(0.2, 2.8);
    PlanarReach p{t, makeTreeData(t, 4), planarTip(q1, q2), -4.0, 4.0};
    p.q << q1 + rng.uniform(-0.5, 0.5), std::max(0.1, q2 + rng.uniform(-0.5, 0.5));
    p.err = p.error();
    const DlsStop stop = dampedLeastSquares(p, DampingSchedule{}, 100);
    if (stop == DlsStop::Converged) ++solved;
    EXPECT_LT((p.d.X_PL[3].translation() - planarTip(q1, q2)).norm(), 1e-9) << k;
  }
  EXPECT_EQ(solved, 200);
}

TEST(DampedLeastSquares, LimitsHoldAndAStallIsReported) {
  // the target needs q2 = 1.5 but q2 is held to [-1, 1]: the best is on the limit, never converged
  const KinematicTree t = planarArm();
  PlanarReach p{t, makeTreeData(t, 4), planarTip(0.3, 1.5), -1.0, 1.0};
  p.q << 0.0, 0.0;
  p.err = p.error();
  const DlsStop stop = dampedLeastSquares(p, DampingSchedule{}, 2000);
  EXPECT_NE(stop, DlsStop::Converged);
  EXPECT_EQ(p.stalls, stop == DlsStop::Stalled ? 1 : 0);
  EXPECT_LE(p.q.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_NEAR(p.q[1], 1.0, 1e-6);
  // the nearest reachable point: |tip| = |l1 + l2 e^{i q2}| at q2 = 1 is the closest distance
  const double r = planarTip(0.0, 1.0).norm(), want = std::abs(planarTip(0.3, 1.5).norm() - r);
  EXPECT_NEAR(p.err, want, 1e-5);
}

TEST(DampedLeastSquares, RefusedStepsGrowTheDampingUpToTheAttempts) {
  // a problem that refuses every step: the loop asks max_attempts times, lambda growing, then stalls
  struct Refuse {
    std::vector<double> lambdas;
    bool converged() const { return false; }
    void linearise() {}
    bool tryStep(double lambda) { lambdas.push_back(lambda); return false; }
    void stalled() {}
  } p;
  DampingSchedule s;
  s.initial = 1e-3;
  s.grow = 10;
  s.max_attempts = 4;
  EXPECT_EQ(dampedLeastSquares(p, s, 10), DlsStop::Stalled);
  ASSERT_EQ(p.lambdas.size(), 4u);
  EXPECT_DOUBLE_EQ(p.lambdas[3], 1.0);
  // with a ceiling the attempts stop when lambda reaches it
  Refuse q;
  s.max_attempts = 100;
  s.ceiling = 0.5;
  dampedLeastSquares(q, s, 10);
  EXPECT_EQ(q.lambdas.size(), 3u);
}
