// The shipped Franka Panda: its URDF against an independent product of Franka's modified DH
// table, the ready pose free of self collision, and the redundant IK (DLS, then Ipopt towards
// the centre of the joint ranges): poses solved exactly, limits respected, the margin larger.
#include <gtest/gtest.h>

#include <cmath>

#include "graspgen/select/arm_ik.hpp"
#include "graspgen/select/ipopt_ik.hpp"
#include "graspgen/select/robot_collision.hpp"

using namespace graspgen;

namespace {

const std::string kSource = GRASPGEN_SOURCE_DIR;
const std::string kUrdf = kSource + "/config/robots/panda/panda.urdf";

std::shared_ptr<const ArmModel> panda() {
  static const auto arm = loadArm(kUrdf, "panda_link0", "panda_link8");
  return arm;
}

// Craig's modified DH: Rx(alpha) Tx(a) Rz(theta) Tz(d), rows of Franka's table
Pose modifiedDh(double a, double d, double alpha, double theta) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(alpha, Vec3::UnitX()).toRotationMatrix();
  X = X * Eigen::Translation3d(a, 0, 0) * Eigen::AngleAxisd(theta, Vec3::UnitZ()) * Eigen::Translation3d(0, 0, d);
  return X;
}

Pose dhForward(const VecX& q) {
  const double a[8] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0};
  const double d[8] = {0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107};
  const double al[8] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2, 0};
  Pose X = Pose::Identity();
  for (int i = 0; i < 8; ++i) X = X * modifiedDh(a[i], d[i], al[i], i < 7 ? q[i] : 0.0);
  return X;
}

VecX randomInLimits(const ArmModel& m, Rng& rng) {
  VecX q(m.nq());
  for (int i = 0; i < m.nq(); ++i) q[i] = rng.uniform(m.joints[i].lower, m.joints[i].upper);
  return q;
}

}  // namespace

TEST(Panda, UrdfMatchesFrankaDhTable) {
  const auto arm = panda();
  ASSERT_EQ(arm->nq(), 7);
  EXPECT_EQ(arm->joints[3].upper, -0.0698);
  EXPECT_EQ(arm->joints[5].lower, -0.0175);
  ArmData data = makeArmData(*arm);
  // q = 0: flange at x = a7 = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107 = 0.926, pointing down
  forwardKinematics(*arm, data, VecX::Zero(7));
  EXPECT_LT((flangePose(data).translation() - Vec3(0.088, 0, 0.926)).norm(), 1e-12);
  EXPECT_LT((flangePose(data).linear() * Vec3::UnitZ() - Vec3(0, 0, -1)).norm(), 1e-12);
  Rng rng(7);
  for (int k = 0; k < 100; ++k) {
    const VecX q = randomInLimits(*arm, rng);
    forwardKinematics(*arm, data, q);
    EXPECT_LT((flangePose(data).matrix() - dhForward(q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Panda, ReadyPoseIsFreeOfSelfCollision) {
  const auto robot = loadRobot(kSource + "/config/robots/panda_sah.yaml");
  Scene empty;
  ShapeGeometry far_object = sphereShape(0.01);
  Pose X_WO = Pose::Identity();
  X_WO.translation() = Vec3(50, 0, 0);
  const RobotCollisionModel CM = makeRobotCollisionModel(robot, empty, far_object, X_WO);
  RobotCollisionData data = makeRobotCollisionData(CM);
  EXPECT_FALSE(CM.arm_self_pairs.empty());
  EXPECT_FALSE(CM.arm_hand_pairs.empty());
  VecX q(7);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  ArmData ad = makeArmData(*robot->arm);
  forwardKinematics(*robot->arm, ad, q);
  const Pose X_WA = robot->X_MA;
  std::vector<Pose> X_WL;
  for (const Pose& X : ad.X_PL) X_WL.push_back(X_WA * X);
  std::vector<std::vector<Pose>> X_WS;
  Grasp g;
  ASSERT_TRUE(checkBase(CM, data, Pose::Identity()).free);
  ASSERT_TRUE(checkHandStatic(CM, data, X_WL.back() * robot->X_FP, robot->hand->q_rest, g, X_WS).free);
  const CollisionVerdict v = checkArm(CM, data, X_WL);
  EXPECT_TRUE(v.free) << v.reason << " " << v.links;
  const Clearance c = robotClearance(CM, data);
  EXPECT_GT(c.distance, 0.005) << c.between;
  // folded onto itself (joint 4 at its lower limit, joint 2 forward): the forearm hits
  q << 0, 1.7, 0, -3.07, 0, 0.5, 0;
  forwardKinematics(*robot->arm, ad, q);
  for (std::size_t l = 0; l < X_WL.size(); ++l) X_WL[l] = X_WA * ad.X_PL[l];
  EXPECT_FALSE(checkArm(CM, data, X_WL).free);
}

// 200 FK images of random in-limit configurations: DLS and DLS + Ipopt both solve every one
// within 1e-9 and the limits; the refinement raises the mean normalised limit margin
TEST(Panda, IpoptRefinementSolvesPosesAndWidensTheMargin) {
  const auto arm = panda();
  ArmIkConfig dls, ipopt;
  dls.method = IkMethod::Numeric;
  ipopt.method = IkMethod::NumericIpopt;
  dls.numeric_solutions = ipopt.numeric_solutions = 1;
  ArmIkData d_dls = makeArmIkData(*arm, dls), d_ipopt = makeArmIkData(*arm, ipopt);
  ArmData fk = makeArmData(*arm);
  Rng rng(11);
  double margin_dls = 0, margin_ipopt = 0;
  int solved_dls = 0, solved_ipopt = 0, n = 200;
  const VecX ref = VecX::Zero(7);
  for (int k = 0; k < n; ++k) {
    forwardKinematics(*arm, fk, randomInLimits(*arm, rng));
    const Pose X = flangePose(fk);
    for (int m = 0; m < 2; ++m) {
      std::vector<VecX> out;
      Rng r(100 + k);
      solveArmIk(*arm, m ? ipopt : dls, m ? d_ipopt : d_dls, X, ref, r, out);
      if (out.empty()) continue;
      const VecX& q = out[0];
      ASSERT_TRUE(arm->withinLimits(q));
      forwardKinematics(*arm, fk, q);
      ASSERT_LT((flangePose(fk).translation() - X.translation()).norm(), 1e-9);
      ASSERT_LT(Eigen::AngleAxisd(flangePose(fk).linear().transpose() * X.linear()).angle(), 2e-9);
      (m ? solved_ipopt : solved_dls) += 1;
      (m ? margin_ipopt : margin_dls) += jointLimitMargin(*arm, q);
    }
  }
  EXPECT_GE(solved_dls, n - 2);
  EXPECT_EQ(solved_ipopt, solved_dls);  // the refinement never loses a solution
  margin_dls /= solved_dls;
  margin_ipopt /= solved_ipopt;
  EXPECT_GT(margin_ipopt, margin_dls + 0.02) << margin_dls << " vs " << margin_ipopt;
}

// the refinement on a pose whose DLS solution has joint 1 near its limit: the result is still a
// solution of the pose, and farther from the limits (the secondary objective lower)
TEST(Panda, RefinementMovesAwayFromALimit) {
  const auto arm = panda();
  VecX q(7);
  // joint 1 0.017 rad from its upper limit (not joint 4: the shoulder-wrist distance, fixed by
  // the pose, fixes it; the self-motion cannot move it)
  q << 2.88, 0.4, -0.5, -1.5, 0.2, 1.8, 0.1;
  ArmData fk = makeArmData(*arm);
  forwardKinematics(*arm, fk, q);
  const Pose X = flangePose(fk);
  IpoptIkData ipopt = makeIpoptIkData(*arm);
  NumericIkData dls = makeNumericIkData(*arm);
  Rng rng(1);
  VecX r = q;
  const IpoptIkResult res = refineIk(*arm, ipopt, dls, X, NumericIkRequest{}, rng, r);
  ASSERT_TRUE(res.improved) << "Ipopt status " << res.status;
  EXPECT_LT(jointLimitCost(*arm, r), jointLimitCost(*arm, q));
  EXPECT_GT(jointLimitMargin(*arm, r), 2 * jointLimitMargin(*arm, q));
  forwardKinematics(*arm, fk, r);
  EXPECT_LT((flangePose(fk).translation() - X.translation()).norm(), 1e-9);
  EXPECT_TRUE(arm->withinLimits(r));
}
