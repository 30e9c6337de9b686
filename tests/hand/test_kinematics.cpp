// FK against the closed-form SAH finger formula (FACTS.md), Jacobian against central differences,
// couplings (SAH distal = middle, Barrett distal = 0.344 flexion), model structure.
#include <gtest/gtest.h>

#include <cmath>

#include "graspgen/core/rng.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"

#include "hand_test_util.hpp"

using namespace graspgen;
using namespace graspgen::test;

namespace {
int actuated(const HandModel& H, const std::string& joint) { return H.joints[static_cast<size_t>(H.jointIndex(joint))].actuated; }
}  // namespace

TEST(HandModel, SahStructure) {
  const auto H = loadHand(kSah);
  EXPECT_EQ(H->nq(), 12);  // 13 actuated DOF minus the opposition held at 90 deg for planning
  EXPECT_EQ(H->movableJointNames().size(), 17u);
  ASSERT_EQ(H->fingers.size(), 4u);
  EXPECT_EQ(H->fingers[0].name, "thumb");
  for (const Finger& F : H->fingers) {
    EXPECT_EQ(F.joints.size(), 3u);
    EXPECT_TRUE(F.ik.closed_form) << F.name << ": " << F.ik.reason;
    EXPECT_EQ(F.links.size(), 4u);  // base (abduction), proximal, middle, distal
  }
  // the thumb base link is moved only by the planning-fixed opposition: it is static (palm)
  EXPECT_EQ(H->links[static_cast<size_t>(H->linkIndex("thumb_opposition_link"))].finger, -1);
  EXPECT_TRUE(H->adjacent(H->linkIndex("fore_proximal"), H->linkIndex("fore_middle")));
  EXPECT_FALSE(H->adjacent(H->linkIndex("fore_proximal"), H->linkIndex("fore_distal")));
  // mimic limits: distal follows middle 1:1 within the same limits, so the middle keeps 4..75 deg
  const int mid = actuated(*H, "fore_middle");
  EXPECT_NEAR(H->q_lower[mid], 4 * M_PI / 180, 1e-8);
  EXPECT_NEAR(H->q_upper[mid], 75 * M_PI / 180, 1e-8);
}

TEST(HandKinematics, SahFingerMatchesClosedForm) {
  // FACTS: in the finger frame, a = l1 c2 + l2 c23 + l3 c233,
  // tip = (-sin q1 a, cos q1 a, -(l1 s2 + l2 s23 + l3 s233)); the middle finger frame has
  // x_f = -y_palm, y_f = z_palm, z_f = -x_palm and its origin at (-0.003, 0, 0.16056)
  const auto H = loadHand(kSah);
  HandData d = makeHandData(*H);
  Rng rng(7);
  const double l1 = 0.0678, l2 = 0.03, l3 = 0.0295;
  const int f = 2;  // middle
  for (int trial = 0; trial < 200; ++trial) {
    const VecX q = randomQ(*H, rng);
    forwardKinematics(*H, d, q);
    const double q1 = q[actuated(*H, "middle_abduction")], q2 = q[actuated(*H, "middle_proximal")],
                 q3 = q[actuated(*H, "middle_middle")];
    const double a = l1 * std::cos(q2) + l2 * std::cos(q2 + q3) + l3 * std::cos(q2 + 2 * q3);
    const Vec3 tip_f(-std::sin(q1) * a, std::cos(q1) * a, -(l1 * std::sin(q2) + l2 * std::sin(q2 + q3) + l3 * std::sin(q2 + 2 * q3)));
    const Vec3 expected = Vec3(-0.003, 0, 0.16056) + Vec3(-tip_f.z(), -tip_f.x(), tip_f.y());
    EXPECT_LT((fingertipCentre(*H, d, f) - expected).norm(), 1e-12);
    // the fast path gives the same tip
    HandData d2 = makeHandData(*H);
    fingerForwardKinematics(*H, d2, q, f);
    EXPECT_LT((fingertipCentre(*H, d2, f) - expected).norm(), 1e-12);
  }
}

TEST(HandKinematics, SahRestPoses) {
  // rest: all zero except the middle flexions clamped to 4 deg; stretched middle finger tip at
  // z = 0.16056 + l1 + l2 cos 4deg + l3 cos 8deg, pointing +z
  const auto H = loadHand(kSah);
  HandData d = makeHandData(*H);
  const double c4 = std::cos(4 * M_PI / 180), c8 = std::cos(8 * M_PI / 180);
  const double s4 = std::sin(4 * M_PI / 180), s8 = std::sin(8 * M_PI / 180);
  const Vec3 tip = fingertipCentre(*H, d, 2);
  EXPECT_NEAR(tip.z(), 0.16056 + 0.0678 + 0.03 * c4 + 0.0295 * c8, 1e-12);
  EXPECT_NEAR(tip.x(), -0.003 + 0.03 * s4 + 0.0295 * s8, 1e-12);  // bent towards the palm side +x
  // thumb at 90 deg opposition: base at (0.0825, 0.0271, 0.10282) pointing (0.576, -0.012, 0.817)
  const Pose& X_base = d.X_PL[static_cast<size_t>(H->linkIndex("thumb_base"))];
  EXPECT_LT((X_base.translation() - Vec3(0.0825, 0.0271, 0.10282)).norm(), 1e-8);
  EXPECT_LT((X_base.linear().col(1) - Vec3(0.576, -0.012, 0.817).normalized()).norm(), 1e-8);
}

TEST(HandKinematics, JacobianMatchesCentralDifferences) {
  for (const std::string& path : {kSah, kBarrett, kAllegro}) {
    const auto H = loadHand(path);
    HandData d = makeHandData(*H);
    Rng rng(11);
    for (int trial = 0; trial < 50; ++trial) {
      const VecX q = randomQ(*H, rng);
      for (int f = 0; f < static_cast<int>(H->fingers.size()); ++f) {
        forwardKinematics(*H, d, q);
        const Eigen::Matrix3Xd J = fingertipJacobian(*H, d, f);
        const Finger& F = H->fingers[static_cast<size_t>(f)];
        for (size_t k = 0; k < F.joints.size(); ++k) {
          const double h = 1e-6;
          VecX qp = q, qm = q;
          qp[F.joints[k]] += h;
          qm[F.joints[k]] -= h;
          forwardKinematics(*H, d, qp);
          const Vec3 pp = fingertipCentre(*H, d, f);
          forwardKinematics(*H, d, qm);
          const Vec3 pm = fingertipCentre(*H, d, f);
          EXPECT_LT((J.col(static_cast<Eigen::Index>(k)) - (pp - pm) / (2 * h)).norm(), 1e-8) << path << " finger " << F.name << " col " << k;
        }
      }
    }
  }
}

TEST(HandKinematics, FingerFkFromAJointIsTheWholeFk) {
  // after a change of the joints from fk_joints[k] on only, FK from k gives the whole FK's bits
  for (const std::string& path : {kSah, kBarrett, kAllegro}) {
    const auto H = loadHand(path);
    HandData whole = makeHandData(*H), part = makeHandData(*H);
    Rng rng(12);
    int compared = 0;
    for (int trial = 0; trial < 30; ++trial) {
      const VecX q0 = randomQ(*H, rng), q1 = randomQ(*H, rng);
      for (int f = 0; f < static_cast<int>(H->fingers.size()); ++f) {
        const auto& fk = H->fingers[static_cast<size_t>(f)].fk_joints;
        for (size_t k = 0; k < fk.size(); ++k) {
          // q: q0, with the actuated values of the joints from k on taken from q1
          VecX q = q0;
          for (size_t m = k; m < fk.size(); ++m) {
            const HandJoint& J = H->joints[static_cast<size_t>(fk[m])];
            const int a = J.actuated >= 0 ? J.actuated : J.mimic_source;
            bool earlier = false;  // a coupling source that also drives a joint before k stays
            for (size_t e = 0; e < k; ++e) {
              const HandJoint& E = H->joints[static_cast<size_t>(fk[e])];
              earlier |= a >= 0 && (E.actuated == a || E.mimic_source == a);
            }
            if (a >= 0 && !earlier) q[a] = q1[a];
          }
          forwardKinematics(*H, part, q0);
          fingerForwardKinematicsFrom(*H, part, q, f, k);
          forwardKinematics(*H, whole, q);
          for (int l : H->fingers[static_cast<size_t>(f)].links) {
            ASSERT_TRUE(part.X_PL[static_cast<size_t>(l)].matrix() == whole.X_PL[static_cast<size_t>(l)].matrix()) << path << " finger " << f << " from " << k;
            ++compared;
          }
        }
      }
    }
    EXPECT_GT(compared, 100) << path;
  }
}

TEST(HandKinematics, Couplings) {
  const auto S = loadHand(kSah);
  VecX q = S->q_rest;
  q[actuated(*S, "ring_middle")] = 0.7;
  const VecX v = S->movableJointValues(q);
  const auto names = S->movableJointNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "ring_distal") { EXPECT_DOUBLE_EQ(v[static_cast<Eigen::Index>(i)], 0.7); }
    if (names[i] == "thumb_opposition") { EXPECT_DOUBLE_EQ(v[static_cast<Eigen::Index>(i)], M_PI / 2); }
  }
  const auto B = loadHand(kBarrett);
  EXPECT_EQ(B->nq(), 4);
  VecX qb = B->q_rest;
  qb[actuated(*B, "j11")] = 1.1;
  qb[actuated(*B, "j22")] = 2.0;
  const VecX vb = B->movableJointValues(qb);
  const auto nb = B->movableJointNames();
  for (size_t i = 0; i < nb.size(); ++i) {
    if (nb[i] == "j21") { EXPECT_DOUBLE_EQ(vb[static_cast<Eigen::Index>(i)], 1.1); }
    if (nb[i] == "j23") { EXPECT_DOUBLE_EQ(vb[static_cast<Eigen::Index>(i)], 0.344 * 2.0); }
  }
  // the distal limit 0.84 caps flexion at 0.84 / 0.344 = 2.4419 > 2.44: flexion keeps 0..2.44
  EXPECT_DOUBLE_EQ(B->q_upper[actuated(*B, "j12")], 2.44);
  // spread shared by fingers 1 and 2
  EXPECT_EQ(B->fingers[1].joints.front(), actuated(*B, "j11"));
  EXPECT_EQ(B->fingers[2].joints.front(), actuated(*B, "j11"));
  EXPECT_EQ(B->fingers[2].abduction, actuated(*B, "j11"));
  for (const Finger& F : B->fingers) EXPECT_TRUE(F.ik.closed_form) << F.name << ": " << F.ik.reason;
}

TEST(HandModel, AllegroIsRedundantAndNumeric) {
  const auto H = loadHand(kAllegro);
  EXPECT_EQ(H->nq(), 16);
  for (const Finger& F : H->fingers) {
    EXPECT_EQ(F.joints.size(), 4u);
    EXPECT_FALSE(F.ik.closed_form);  // 4 joints for a 3-D position: the numeric solver
  }
}
