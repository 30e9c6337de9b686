// Finger IK: 10,000 FK targets per shipped finger (solve rate >= 99.5 %, error <= 0.1 mm, limits),
// unreachable targets, the numeric path forced on the SAH, locked joints, Barrett least squares.
#include <gtest/gtest.h>

#include "graspgen/core/rng.hpp"
#include "graspgen/hand/finger_ik.hpp"

#include "hand_test_util.hpp"

using namespace graspgen;
using namespace graspgen::test;

namespace {

struct Rate { int solved = 0, total = 0; double worst = 0; };

// targets from FK of random configurations; IK from the rest configuration
Rate solveRandomTargets(const HandModel& H, int f, int n, FingerIKMethod method, std::uint64_t seed) {
  HandData d = makeHandData(H), d2 = makeHandData(H);
  Rng rng(seed);
  Rate r;
  const Finger& F = H.fingers[static_cast<size_t>(f)];
  for (int i = 0; i < n; ++i) {
    const VecX qt = randomQ(H, rng);
    fingerForwardKinematics(H, d, qt, f);
    const Vec3 target = fingertipCentre(H, d, f);
    VecX q = H.q_rest;
    FingerIKRequest req;
    req.method = method;
    const FingerIKResult res = solveFingerIK(H, d2, f, target, q, req);
    ++r.total;
    for (int a = 0; a < H.nq(); ++a) {
      EXPECT_GE(q[a], H.q_lower[a]);
      EXPECT_LE(q[a], H.q_upper[a]);
      if (std::find(F.joints.begin(), F.joints.end(), a) == F.joints.end()) { EXPECT_EQ(q[a], H.q_rest[a]); }
    }
    // the reported error is the true error of the returned q
    fingerForwardKinematics(H, d, q, f);
    EXPECT_NEAR((fingertipCentre(H, d, f) - target).norm(), res.error, 1e-12);
    if (res.reached) {
      ++r.solved;
      r.worst = std::max(r.worst, res.error);
    }
  }
  return r;
}
}  // namespace

TEST(FingerIK, ShippedFingersSolveFkTargets) {
  for (const std::string& path : {kSah, kBarrett, kAllegro}) {
    const auto H = loadHand(path);
    for (int f = 0; f < static_cast<int>(H->fingers.size()); ++f) {
      const Rate r = solveRandomTargets(*H, f, 10000, FingerIKMethod::Auto, 1234 + static_cast<std::uint64_t>(f));
      EXPECT_GE(r.solved, 9950) << H->name << " " << H->fingers[static_cast<size_t>(f)].name;
      EXPECT_LE(r.worst, 1e-4);
      std::printf("%s %s auto: %d / %d solved, worst %.3g m\n", H->name.c_str(), H->fingers[static_cast<size_t>(f)].name.c_str(), r.solved, r.total, r.worst);
    }
  }
}

TEST(FingerIK, NumericPathOnSah) {
  const auto H = loadHand(kSah);
  for (int f = 0; f < static_cast<int>(H->fingers.size()); ++f) {
    const Rate r = solveRandomTargets(*H, f, 2000, FingerIKMethod::Numeric, 99 + static_cast<std::uint64_t>(f));
    EXPECT_GE(r.solved, 1990) << H->fingers[static_cast<size_t>(f)].name;
    EXPECT_LE(r.worst, 1e-4);
    std::printf("sah %s numeric: %d / %d solved\n", H->fingers[static_cast<size_t>(f)].name.c_str(), r.solved, r.total);
  }
}

TEST(FingerIK, UnreachableTargetsAreReported) {
  for (const std::string& path : {kSah, kBarrett, kAllegro}) {
    const auto H = loadHand(path);
    HandData d = makeHandData(*H);
    Rng rng(5);
    for (int f = 0; f < static_cast<int>(H->fingers.size()); ++f)
      for (int i = 0; i < 40; ++i) {  // each costs every numeric restart: keep the count small
        // 0.5 m from the finger base: every finger here is shorter than 0.2 m
        const Vec3 target = fingertipCentre(*H, d, f) + 0.5 * rng.unitVector();
        VecX q = H->q_rest;
        for (FingerIKMethod m : {FingerIKMethod::Auto, FingerIKMethod::Numeric}) {
          FingerIKRequest req;
          req.method = m;
          const FingerIKResult res = solveFingerIK(*H, d, f, target, q, req);
          EXPECT_FALSE(res.reached);
          EXPECT_GT(res.error, 0.25);
          for (int a = 0; a < H->nq(); ++a) { EXPECT_GE(q[a], H->q_lower[a]); EXPECT_LE(q[a], H->q_upper[a]); }
        }
      }
  }
}

TEST(FingerIK, LockedSpreadOnBarrett) {
  // finger 2 shares the spread with finger 1: with it locked, only its flexion may change
  const auto H = loadHand(kBarrett);
  HandData d = makeHandData(*H);
  Rng rng(3);
  const int f = 2, spread = H->fingers[2].joints.front();
  std::vector<bool> locked(static_cast<size_t>(H->nq()), false);
  locked[static_cast<size_t>(spread)] = true;
  int solved = 0;
  for (int i = 0; i < 1000; ++i) {
    const VecX qt = randomQ(*H, rng);
    fingerForwardKinematics(*H, d, qt, f);
    const Vec3 target = fingertipCentre(*H, d, f);
    VecX q = H->q_rest;
    q[spread] = qt[spread];
    FingerIKRequest req;
    req.locked = &locked;
    const FingerIKResult res = solveFingerIK(*H, d, f, target, q, req);
    EXPECT_EQ(q[spread], qt[spread]);
    solved += res.reached;
  }
  EXPECT_GE(solved, 995);
  // a wrong locked spread cannot reach a target made with another spread
  const VecX qt = H->q_rest + VecX::Constant(H->nq(), 0.0);
  VecX qa = qt;
  qa[spread] = 1.5;
  qa[H->fingers[2].joints.back()] = 1.0;
  fingerForwardKinematics(*H, d, qa, f);
  const Vec3 target = fingertipCentre(*H, d, f);
  VecX q = H->q_rest;
  q[spread] = 0.5;
  FingerIKRequest req;
  req.locked = &locked;
  EXPECT_FALSE(solveFingerIK(*H, d, f, target, q, req).reached);
  EXPECT_EQ(q[spread], 0.5);
}

TEST(FingerIK, BarrettLeastSquaresOffSurface) {
  // the fingertip of a Barrett finger 1 reaches a surface (spread x flexion): a target 3 mm off the
  // surface along its normal is not reached, and the best configuration is within 3 mm of it
  const auto H = loadHand(kBarrett);
  HandData d = makeHandData(*H);
  Rng rng(8);
  const int f = 1;
  const double off = 0.003;
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    VecX qt = randomQ(*H, rng);
    for (int a : H->fingers[f].joints)  // stay away from the limits
      qt[a] = H->q_lower[a] + (H->q_upper[a] - H->q_lower[a]) * (0.15 + 0.7 * rng.uniform01());
    forwardKinematics(*H, d, qt);
    const Eigen::Matrix3Xd J = fingertipJacobian(*H, d, f);
    const Vec3 n = J.col(0).cross(J.col(1));
    if (n.norm() < 1e-6) continue;
    const Vec3 target = fingertipCentre(*H, d, f) + off * n.normalized();
    VecX q = H->q_rest;
    const FingerIKResult res = solveFingerIK(*H, d, f, target, q, {});
    EXPECT_FALSE(res.reached);
    EXPECT_LE(res.error, off + 1e-9);
    EXPECT_GE(res.error, 0.5 * off);  // a curved surface may pass closer elsewhere, never farther
    ++checked;
  }
  EXPECT_GT(checked, 250);
}
