// The motion stage (grasp/motion/): pre-grasp clearance, swept approach, squeeze posture and the
// dropping of grasps with no way in, each against an oracle of its own (the geometry of a slide
// hand and boxes, the closed form of a planar finger, FCL's own distance). The distance bounds
// and sweeps against brute force are in test_swept_clearance.cpp.
#include <gtest/gtest.h>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <random>

#include "../slide_hand.hpp"
#include "../test_temp.hpp"
#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/grasp/grasp_planner.hpp"
#include "graspgen/grasp/motion/approach.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/plan_motion.hpp"
#include "graspgen/grasp/motion/pregrasp_posture.hpp"
#include "graspgen/grasp/motion/squeeze_posture.hpp"
#include "graspgen/grasp/motion/swept_clearance.hpp"
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_stages.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "motion_fixtures.hpp"

using namespace graspgen;
using namespace graspgen::motion_test;

namespace {


TriangleMesh boxAt(const Vec3& size, const Vec3& centre) {
  Pose X = Pose::Identity();
  X.translation() = centre;
  return makeBox(size).transformed(X);
}

// the slide hand (tests/slide_hand.hpp) holding the 4 cm box at z = 0.1 between its fingertips
// (q = 0.02: the tips' spheres on the faces x = -+0.02), palm at the object origin
struct SlideGrasp {
  std::unique_ptr<Setup> s;
  Grasp g;
  // d.motion at the grasp, as planGraspMotion sets it, each link's contact flag `contact`
  void motionAtTheGrasp(char contact) {
    MotionScratch& ms = s->data->motion;
    ms.q_grasp = s->data->q;
    ms.X_grasp = s->data->X_OP;
    ms.contact.assign(s->hand->links.size(), contact);
  }
};

SlideGrasp slideGrasp(const TriangleMesh& extra, double retreat_distance = MotionOptions{}.retreat_distance) {
  TriangleMesh mesh = boxAt(Vec3(0.04, 0.04, 0.04), Vec3(0, 0, 0.1));
  mesh.append(extra);
  SlideGrasp sg;
  PlannerOptions o;
  o.motion.retreat_distance = retreat_distance;
  o.motion.clearance = 0.011;  // half open leaves the tips 1 cm from the box: too near; 3/4 open, 1.5 cm
  sg.s = setup(mesh, test::writeSlideHand(test::scratchDir("slide"), "slide"), 0.005, o);
  PlannerData& d = *sg.s->data;
  sampleFrame(*sg.s->model, d, Pose::Identity());
  d.q = VecX::Constant(2, 0.02);
  for (int side : {-1, 1}) {
    FingerContact c;
    c.finger = side < 0 ? "left" : "right";
    c.in_contact = true;
    c.status = ContactStatus::Contact;
    c.p_O = Vec3(0.02 * side, 0, 0.1);
    c.n_O = Vec3(side, 0, 0);
    sg.g.fingers.push_back(c);
  }
  sg.g.joints = sg.s->hand->namedJointValues(d.q);
  return sg;
}

}  // namespace

TEST(Motion, SweptApproachCatchesAnObstacleInTheMiddleThatTheEndPosesMiss) {
  // oracle: the left fingertip (r 1 cm, at x = -0.045 when 3/4 open) passes z = 0.05 on its way
  // from the stand-off (z = 0) to the pre-grasp (z = 0.1); a 2 mm plate there is clear of both ends
  const TriangleMesh plate = boxAt(Vec3(0.03, 0.03, 0.002), Vec3(-0.045, 0, 0.05));
  for (bool blocked : {false, true}) {
    SlideGrasp sg = slideGrasp(blocked ? plate : TriangleMesh());
    const PlannerModel& m = *sg.s->model;
    PlannerData& d = *sg.s->data;
    sg.motionAtTheGrasp(0);
    ASSERT_TRUE(clearPregrasp(m, d, Pose::Identity()));
    EXPECT_NEAR(d.motion.q_pre[0], 0.005, 1e-12) << "3/4 open";
    const Vec3 a = Vec3::UnitZ();
    const double D = m.options.motion.approach_distance;
    for (double back : {0.0, D}) {  // both end poses clear, with or without the plate
      poseMotionHand(m, d, d.motion.q_pre, palmBackedOff(Pose::Identity(), a, back));
      EXPECT_TRUE(handClearBy(m, d, 0.01)) << "end pose " << back;
    }
    EXPECT_EQ(approachFree(m, d, a, 0.0), !blocked);
  }
}


TEST(Motion, AGraspWhoseOnlyWayInIsBlockedIsDroppedAndCounted) {
  // oracle: a wide plate at z = 0.05 between the palm (top z = 0.02) and the fingertips (bottom
  // z = 0.09) leaves the grasp itself free, but every candidate approach within 30 deg of +z
  // drives the tips through it, backed off or not; the steep side tilts (toward +-y) slide the
  // floating tips over it and the palm under it, so walls at y = +-0.04 close the sides
  TriangleMesh plate = boxAt(Vec3(0.4, 0.4, 0.002), Vec3(0, 0, 0.05));
  for (double y : {-0.04, 0.04}) plate.append(boxAt(Vec3(0.4, 0.002, 0.4), Vec3(0, y, 0)));
  for (bool blocked : {false, true}) {
    SlideGrasp sg = slideGrasp(blocked ? plate : TriangleMesh());
    PlannerData& d = *sg.s->data;
    const bool planned = planGraspMotion(*sg.s->model, d, sg.g);
    EXPECT_EQ(planned, !blocked);
    EXPECT_EQ(sg.g.motion.planned, !blocked);
    EXPECT_EQ(d.outcome.counts.no_way_in, blocked ? 1u : 0u);
    EXPECT_EQ(d.outcome.counts.motion_approach_blocked, blocked ? 1u : 0u);
    if (blocked) {
      EXPECT_EQ(d.outcome.stage, FrameStage::Motion);
      EXPECT_STREQ(frameStageName(d.outcome.stage), "motion");
      continue;
    }
    const GraspMotion& mo = sg.g.motion;
    EXPECT_NEAR(mo.approach_O.z(), 1.0, 1e-9) << "the slide hand's approach axis: palm -> between its fingertips";
    EXPECT_DOUBLE_EQ(mo.pregrasp_backoff, 0.0);
    EXPECT_NEAR(mo.retreat_O.z(), -1.0, 1e-9) << "the reverse of the approach";
    ASSERT_EQ(mo.pregrasp.size(), 2u);
    EXPECT_NEAR(mo.pregrasp[0].second, 0.005, 1e-12);
    EXPECT_NEAR(mo.pregrasp[1].second, 0.005, 1e-12);
    // squeeze: each slide pushes its tip inward by force / stiffness_linear (J = the slide axis)
    const MotionOptions& o = sg.s->options.motion;
    ASSERT_EQ(mo.squeeze.size(), 2u);
    EXPECT_NEAR(mo.squeeze[0].second, 0.02 + o.squeeze_force / o.stiffness_linear, 1e-12);
    EXPECT_NEAR(mo.squeeze[1].second, 0.02 + o.squeeze_force / o.stiffness_linear, 1e-12);
  }
}

TEST(Motion, AWayInIsLookedForWhereTheHandCanAlsoGetOut) {
  // oracle: the slide hand's retreats are 20 cm, the palm (12 x 4 cm) is the one link that does
  // not touch. Up (+z) runs it into the box; a 12 x 4 cm plate at z = -0.15 (beyond the 10 cm
  // approach) stops the reverse of the approach along the hand's axis (-z) and of the tilts
  // toward +-x, which keep the wide palm over it; a 30 deg tilt toward +-y takes the palm
  // 8.7 cm aside before it gets down there. The grasp is kept with that tilt as its way in and
  // its reverse as the way out (the way in along the axis, free, has no way out). Boxed in (a
  // floor 2 cm under the palm, walls 3 cm off its sides and ends) it has no way out at all:
  // dropped as such, and no way in is looked for
  SlideGrasp sg = slideGrasp(boxAt(Vec3(0.12, 0.04, 0.002), Vec3(0, 0, -0.15)), 0.2);
  PlannerData& d = *sg.s->data;
  ASSERT_TRUE(planGraspMotion(*sg.s->model, d, sg.g))
      << "closing blocked " << d.outcome.counts.motion_closing_blocked << ", approach blocked " << d.outcome.counts.motion_approach_blocked
      << ", retreat blocked " << d.outcome.counts.motion_retreat_blocked;
  const GraspMotion& mo = sg.g.motion;
  EXPECT_NEAR(mo.approach_O.z(), std::cos(M_PI / 6), 1e-9) << "a 30 deg tilt";
  EXPECT_NEAR(mo.approach_O.x(), 0.0, 1e-9) << "toward +-y";
  EXPECT_NEAR(mo.close_O.z(), 1.0, 1e-9) << "the close along the hand's axis, from the tilt's pre-grasp";
  EXPECT_GT(mo.pregrasp_backoff, 0.0);
  EXPECT_LT((mo.retreat_O + mo.approach_O).norm(), 1e-12) << "out the way it came in";

  TriangleMesh boxed_in = boxAt(Vec3(0.24, 0.16, 0.002), Vec3(0, 0, -0.02));
  for (double side : {-1.0, 1.0}) {
    boxed_in.append(boxAt(Vec3(0.002, 0.16, 0.22), Vec3(0.09 * side, 0, 0.09)));
    boxed_in.append(boxAt(Vec3(0.24, 0.002, 0.22), Vec3(0, 0.05 * side, 0.09)));
  }
  SlideGrasp boxed = slideGrasp(boxed_in, 0.2);
  PlannerData& b = *boxed.s->data;
  EXPECT_FALSE(planGraspMotion(*boxed.s->model, b, boxed.g));
  EXPECT_EQ(b.outcome.counts.motion_retreat_blocked, 1u);
  EXPECT_EQ(b.outcome.counts.motion_approach_blocked + b.outcome.counts.motion_closing_blocked + b.outcome.counts.motion_no_pregrasp, 0u);
}

TEST(Motion, ClosingThatSweepsALinkThroughTheObjectIsBlocked) {
  // oracle: closing from the open rest with the palm backed off 4 cm along +z, the left tip's
  // centre runs straight from (-0.05, 0.06) to (-0.03, 0.1) (x, z); a 4 mm cube at the middle,
  // (-0.04, 0.08), is 2 cm from both ends (clear of the 1 cm tip there) and in the tip's way.
  // Moved out to x = -0.1 it is in nobody's way.
  for (double x : {-0.1, -0.04}) {
    SlideGrasp sg = slideGrasp(boxAt(Vec3(0.004, 0.004, 0.004), Vec3(x, 0, 0.08)));
    const PlannerModel& m = *sg.s->model;
    PlannerData& d = *sg.s->data;
    sg.motionAtTheGrasp(1);  // both tips touch at the grasp
    d.motion.q_pre = m.hand.q_rest;
    const Vec3 a = Vec3::UnitZ();
    poseMotionHand(m, d, d.motion.q_pre, palmBackedOff(d.motion.X_grasp, a, 0.04));
    EXPECT_TRUE(handClearBy(m, d, 0.005)) << "the start is clear";
    EXPECT_EQ(closingFree(m, d, a, 0.04), x < -0.05) << x;
  }
}

TEST(Motion, TheClosingsProbesAreAScreenOnlyTheSweepDecides) {
  // oracle: closing from the open rest with the palm backed off 10 cm along +z, the left tip's
  // centre runs from (-0.05, 0) to (-0.03, 0.1) (x, z), at t = 0.625 through (-0.0375, 0.0625):
  // a 2 mm cube there is 11.6 mm from the tip's centre at the probes t = 0.5 and 0.75 (clear of
  // its 1 cm), and no other link comes near it. The probes pass, the sweep does not; moved out
  // to x = -0.1 both pass. A way in is kept only once its close is swept (findWayIn)
  for (double x : {-0.1, -0.0375}) {
    SlideGrasp sg = slideGrasp(boxAt(Vec3(0.002, 0.002, 0.002), Vec3(x, 0, 0.0625)));
    const PlannerModel& m = *sg.s->model;
    PlannerData& d = *sg.s->data;
    sg.motionAtTheGrasp(1);
    d.motion.q_pre = m.hand.q_rest;
    const Vec3 a = Vec3::UnitZ();
    EXPECT_TRUE(closingProbesFree(m, d, a, 0.1)) << x;
    EXPECT_EQ(closingFree(m, d, a, 0.1), x < -0.05) << x;
  }
}

TEST(Motion, AClosesSweepFoundTouchingTeachesTheGraspsProbesWhere) {
  // oracle: the scene of TheClosingsProbesAreAScreenOnlyTheSweepDecides (a 2 mm cube on the left
  // tip's path at t = 0.625, 11.6 mm from its centre at the probes t = 0.5 and 0.75; tip radius
  // 1 cm): the blocked sweep keeps where it touched, a t between them at which the tip is within
  // its radius of the cube, and the probes, which passed, now refuse that close; the same touch
  // is kept once
  SlideGrasp sg = slideGrasp(boxAt(Vec3(0.002, 0.002, 0.002), Vec3(-0.0375, 0, 0.0625)));
  const PlannerModel& m = *sg.s->model;
  PlannerData& d = *sg.s->data;
  sg.motionAtTheGrasp(1);
  d.motion.q_pre = m.hand.q_rest;
  const Vec3 a = Vec3::UnitZ();
  ASSERT_TRUE(d.motion.touched_at.empty());
  ASSERT_TRUE(closingProbesFree(m, d, a, 0.1));
  ASSERT_FALSE(closingSweptFree(m, d, a, 0.1));
  ASSERT_EQ(d.motion.touched_at.size(), 1u);
  const double t = d.motion.touched_at[0];
  EXPECT_GT(t, 0.5);
  EXPECT_LT(t, 0.75);
  // the tip there: (-0.05, 0) + t (0.02, 0.1) in (x, z), its centre within r + the half-diagonal
  const Vec3 tip(-0.05 + 0.02 * t, 0, 0.1 * t);
  EXPECT_LT((tip - Vec3(-0.0375, 0, 0.0625)).norm(), 0.01 + 0.0018) << t;
  EXPECT_FALSE(closingProbesFree(m, d, a, 0.1));
  ASSERT_FALSE(closingSweptFree(m, d, a, 0.1));
  EXPECT_EQ(d.motion.touched_at.size(), 1u);
  d.motion.touched_at.clear();
  EXPECT_TRUE(closingProbesFree(m, d, a, 0.1));
}

TEST(Motion, AWayInFoundWithTheClosingsProbesIsKeptOnlyOnceItsCloseIsSwept) {
  // oracle: a bar at x in [-0.068, -0.058], z in [0.04, 0.095] keeps the left tip's pre-grasp
  // (r 1 cm, x = -0.04 half open) from the 1.1 cm clearance in place and backed off along +z by
  // 1.1, 2.2, 4.4, 6.6 and 7.7 cm (7.7: the close's probe t = 0.5 touches the cube below);
  // backed off 8.8 cm it is clear and the approach free, and the close's probes pass, but its
  // sweep drives the tip through a 1 mm cube at (-0.03375, 0.067), its path at t = 0.625. Along
  // +z there is no way in; whatever way the search finds, its close re-sampled every 0.25 % is
  // free (FCL's boolean test of each link, a BVH of its own of the mesh; the tips, which touch at
  // the grasp, may touch in the last 10 %)
  TriangleMesh extra = boxAt(Vec3(0.01, 0.04, 0.055), Vec3(-0.063, 0, 0.0675));
  extra.append(boxAt(Vec3(0.001, 0.001, 0.001), Vec3(-0.03375, 0, 0.067)));
  SlideGrasp sg = slideGrasp(extra);
  const PlannerModel& m = *sg.s->model;
  PlannerData& d = *sg.s->data;
  sg.motionAtTheGrasp(1);
  d.motion.contact[size_t(m.hand.linkIndex("palm"))] = 0;
  const Vec3 z = Vec3::UnitZ();
  ASSERT_FALSE(clearPregrasp(m, d, Pose::Identity())) << "in place";
  for (double b : {0.011, 0.022, 0.044, 0.066}) ASSERT_FALSE(clearPregrasp(m, d, palmBackedOff(Pose::Identity(), z, b))) << b;
  ASSERT_TRUE(clearPregrasp(m, d, palmBackedOff(Pose::Identity(), z, 0.077)));
  EXPECT_FALSE(closingProbesFree(m, d, z, 0.077));
  ASSERT_TRUE(clearPregrasp(m, d, palmBackedOff(Pose::Identity(), z, 0.088)));
  ASSERT_NEAR(d.motion.q_pre[0], 0.01, 1e-12) << "half open";
  ASSERT_TRUE(approachFree(m, d, z, 0.088));
  ASSERT_TRUE(closingProbesFree(m, d, z, 0.088));
  ASSERT_FALSE(closingFree(m, d, z, 0.088));

  PlannerData fresh = makePlannerData(m);
  sampleFrame(m, fresh, Pose::Identity());
  fresh.q = d.q;
  if (!planGraspMotion(m, fresh, sg.g)) {
    EXPECT_EQ(fresh.outcome.counts.no_way_in, 1u);
    return;
  }
  const GraspMotion& mo = sg.g.motion;
  EXPECT_FALSE((mo.close_O - z).norm() < 1e-9 && std::abs(mo.pregrasp_backoff - 0.088) < 1e-9) << "the blocked close";
  TriangleMesh mesh = boxAt(Vec3(0.04, 0.04, 0.04), Vec3(0, 0, 0.1));
  mesh.append(extra);
  const fcl::CollisionObjectd object(oracleMesh(mesh));
  const HandModel& hand = *sg.s->hand;
  HandData data = makeHandData(hand);
  HandCollisionData cd = makeHandCollisionData(hand);
  const VecX q_pre = namedJointValues(hand, hand.q_rest, mo.pregrasp);
  for (int k = 0; k <= 400; ++k) {
    const double t = k / 400.0;
    forwardKinematics(hand, data, q_pre + t * (d.q - q_pre));
    poseHand(hand, data, palmBackedOff(Pose::Identity(), mo.close_O, (1 - t) * mo.pregrasp_backoff), cd);
    for (size_t l = 0; l < cd.objects.size(); ++l) {
      if (t >= 0.9 && hand.links[l].name != "palm") continue;
      for (const auto& shape : cd.objects[l]) {
        fcl::CollisionResultd res;
        EXPECT_EQ(fcl::collide(&object, shape.get(), fcl::CollisionRequestd(), res), 0u) << hand.links[l].name << " at t = " << t;
      }
    }
  }
}

TEST(Motion, ClosingThatDrivesTwoFingersThroughEachOtherIsBlocked) {
  // oracle: the slide hand with its slides' travel doubled to 0.1 m: closing from the rest (tips
  // at x = -+0.05) to q = 0.1 drives the 1 cm tips through each other at t = 0.5 and leaves them
  // 8 cm apart at the end, every pose clear of the object (a box 1 m below); to q = 0.02 they
  // stay 2 cm apart
  const std::string yaml = test::writeSlideHand(test::scratchDir("slide_far"), "slide", false, 0.1);
  const auto s = setup(boxAt(Vec3(0.04, 0.04, 0.04), Vec3(0, 0, -1)), yaml, 0.005);
  const PlannerModel& m = *s->model;
  PlannerData& d = *s->data;
  ASSERT_NEAR(m.hand.q_upper[0], 0.1, 1e-12);
  sampleFrame(m, d, Pose::Identity());
  d.motion.X_grasp = d.X_OP;
  d.motion.contact.assign(m.hand.links.size(), 0);
  d.motion.q_pre = m.hand.q_rest;
  for (double q : {0.02, 0.1}) {
    d.motion.q_grasp = VecX::Constant(2, q);
    EXPECT_TRUE(closingProbesFree(m, d, Vec3::UnitZ(), 0.0)) << q;
    EXPECT_EQ(closingFree(m, d, Vec3::UnitZ(), 0.0), q < 0.05) << q;
  }
}

TEST(Motion, SqueezeOfAPlanarTwoLinkFingerIsTheClosedForm) {
  // oracle: q_s = q + K^-1 J^T F for a planar finger of links L1, L2 about z, F = -f n at its tip:
  // J = [[-L1 s1 - L2 s12, -L2 s12], [L1 c1 + L2 c12, L2 c12]]; and the tip moves along -n
  const auto dir = test::scratchDir("planar");
  std::ofstream(dir / "planar.urdf") << R"(<robot name="planar">
  <link name="palm"/>
  <link name="l1"><collision><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.005" length="0.05"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.04 0 0"/><geometry><sphere radius="0.005"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.05 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>
)";
  std::ofstream(dir / "hand.yaml") << "name: planar\nurdf: planar.urdf\npalm_link: palm\nfingers:\n"
                                      "  - {name: a, tip_link: l2, tip_offset: [0.04, 0, 0], tip_radius: 0.005}\n";
  const auto hand = loadHand((dir / "hand.yaml").string());
  const double L1 = 0.05, L2 = 0.04, f = 5.0, K = 10.0;
  const VecX q = (VecX(2) << 0.3, 0.7).finished();
  HandData data = makeHandData(*hand);
  forwardKinematics(*hand, data, q);
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  const Vec3 tip(L1 * c1 + L2 * c12, L1 * s1 + L2 * s12, 0);
  ASSERT_NEAR((data.X_PL[hand->linkIndex("l2")] * Vec3(L2, 0, 0) - tip).norm(), 0, 1e-12);
  const Vec3 n = Vec3(1, 2, 0).normalized();  // the object's outward normal there
  const VecX qs = squeezePosture(*hand, data, q, {{hand->linkIndex("l2"), tip, -f * n}}, K, 1000.0);
  const Eigen::Vector2d F(-f * n.x(), -f * n.y());
  Eigen::Matrix2d J;
  J << -L1 * s1 - L2 * s12, -L2 * s12, L1 * c1 + L2 * c12, L2 * c12;
  const Eigen::Vector2d want = q + J.transpose() * F / K;
  EXPECT_NEAR(qs[0], want[0], 1e-12);
  EXPECT_NEAR(qs[1], want[1], 1e-12);
  forwardKinematics(*hand, data, qs);
  EXPECT_LT((data.X_PL[hand->linkIndex("l2")] * Vec3(L2, 0, 0) - tip).dot(n), 0.0) << "the tip moves into the object";
  // a force no joint range can take: the targets stop at the limits
  const VecX big = squeezePosture(*hand, data, q, {{hand->linkIndex("l2"), tip, -1e5 * n}}, K, 1000.0);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(big[i] == hand->q_lower[i] || big[i] == hand->q_upper[i]) << big[i];
}

TEST(Motion, PregraspIsClearByTheClearanceOnShippedHandsWhateverTheThreads) {
  // oracle: FCL's own distance from every link shape to the object's mesh (a BVH of its own),
  // for every planned grasp's pre-grasp posture at its backed-off palm pose
  struct Case {
    std::string hand;
    ContactKind contacts;
  };
  for (const Case& k : {Case{"sah", ContactKind::Fingertips}, Case{"allegro", ContactKind::Fingertips}, Case{"sah", ContactKind::Links},
                        Case{"franka_hand", ContactKind::Pads}, Case{"barrett", ContactKind::Links}}) {
    PlannerOptions o;
    o.contacts = k.contacts;
    o.frames = FrameKind::Surface;
    o.surface.points = 40;
    o.surface.rolls = 4;
    if (k.contacts == ContactKind::Pads) {
      o.min_contacts = 2;
      o.torsional_friction = 0.01;
    }
    const TriangleMesh mesh = makeCylinder(0.035, 0.12, 32);  // objects/cylinder.yaml's
    const auto s = setup(mesh, shipped(k.hand), 0.0065, o);
    const PlannerResult r = planGrasps(*s->object, *s->hand, *s->workspace, o);
    const fcl::CollisionObjectd object(oracleMesh(mesh));
    ASSERT_GT(r.grasps.size(), 0u) << k.hand << ": " << r.stats.no_way_in << " without a way in (pre-grasp " << r.stats.motion_no_pregrasp
                                   << ", closing " << r.stats.motion_closing_blocked << ", approach " << r.stats.motion_approach_blocked
                                   << ", retreat " << r.stats.motion_retreat_blocked << ")";
    HandData data = makeHandData(*s->hand);
    HandCollisionData cd = makeHandCollisionData(*s->hand);
    for (const Grasp& g : r.grasps) {
      ASSERT_TRUE(g.motion.planned) << k.hand << " frame " << g.frame_index;
      const VecX q = namedJointValues(*s->hand, s->hand->q_rest, g.motion.pregrasp);
      forwardKinematics(*s->hand, data, q);
      poseHand(*s->hand, data, pregraspPalmPose(g), cd);
      double least = 1e9;
      for (const auto& shapes : cd.objects)
        for (const auto& shape : shapes) {
          fcl::DistanceResultd res;
          least = std::min(least, fcl::distance(&object, shape.get(), fcl::DistanceRequestd(), res));
        }
      EXPECT_GE(least, o.motion.clearance - 1e-9) << k.hand << " frame " << g.frame_index;
      EXPECT_NEAR(g.motion.approach_O.norm(), 1.0, 1e-12);
      EXPECT_NEAR(g.motion.close_O.norm(), 1.0, 1e-12);
      EXPECT_NEAR(g.motion.retreat_O.norm(), 1.0, 1e-12);
    }
    EXPECT_EQ(r.stats.force_closure, r.grasps.size());
    // the same motions, bit for bit, whatever the thread count (each thread's scratch keeps only
    // search hints between grasps)
    PlannerOptions o2 = o;
    o2.threads = 2;
    const PlannerResult r2 = planGrasps(*s->object, *s->hand, *s->workspace, o2);
    ASSERT_EQ(r2.grasps.size(), r.grasps.size()) << k.hand;
    for (size_t i = 0; i < r.grasps.size(); ++i) {
      const GraspMotion &x = r.grasps[i].motion, &y = r2.grasps[i].motion;
      EXPECT_TRUE(x.pregrasp == y.pregrasp && x.squeeze == y.squeeze && x.approach_O == y.approach_O && x.retreat_O == y.retreat_O &&
                  x.pregrasp_backoff == y.pregrasp_backoff && x.close_O == y.close_O)
          << k.hand << " grasp " << i;
    }
    std::cout << k.hand << ": " << r.grasps.size() << " with a way in, " << r.stats.no_way_in << " without\n";
  }
}

namespace {

// the Barrett's link grasps of a cylinder of radius r with their way in re-checked (below);
// counts those that come in off the palm's axis by more than the 30 deg tilts and the lifted ones
struct WayInCounts {
  int grasps = 0, sideways = 0, lifted = 0;
  int bisected = 0;  // backoffs past the clearance that are not the clearance x 2^n of the doubling
};

// n: the counts, filled as the grasps are checked (void: the checks are gtest ASSERTs)
void checkBarrettWayIns(double radius, WayInCounts& n) {
  // the Barrett's fingertips, bent 42 deg in at rest (its open limit), leave 2.6 cm between them:
  // a can wider than that cannot come in along the palm's axis nor 30 deg off it, only through
  // the side openings between the thumb and the fingers: backed off along the palm's axis and
  // reached from the side (lifted), or closing along the side tilt itself. Oracle: the list's own
  // way in re-sampled (the approach every mm, the close at 100 steps), every link shape tested by
  // FCL's boolean collision against a BVH of its own of the mesh; a link that touches at the grasp
  // may touch in the close's last 10 % only
  PlannerOptions o;
  o.contacts = ContactKind::Links;
  o.frames = FrameKind::Surface;
  o.surface.points = 40;
  o.surface.rolls = 4;
  const TriangleMesh mesh = makeCylinder(radius, 0.12, 32);
  const auto s = setup(mesh, shipped("barrett"), 0.0065, o);
  const PlannerResult r = planGrasps(*s->object, *s->hand, *s->workspace, o);
  ASSERT_GT(r.grasps.size(), 0u) << r.stats.no_way_in << " without a way in (closing " << r.stats.motion_closing_blocked << ", approach "
                                 << r.stats.motion_approach_blocked << ")";
  const fcl::CollisionObjectd object(oracleMesh(mesh));
  const HandModel& hand = *s->hand;
  HandData data = makeHandData(hand);
  HandCollisionData cd = makeHandCollisionData(hand);
  auto jointsOf = [&](const std::vector<std::pair<std::string, double>>& named) { return namedJointValues(hand, hand.q_rest, named); };
  // the first link that touches the object at (q, X), -1 if none; contact links skipped if asked
  auto touching = [&](const VecX& q, const Pose& X, const std::vector<char>* skip) {
    forwardKinematics(hand, data, q);
    poseHand(hand, data, X, cd);
    for (size_t l = 0; l < cd.objects.size(); ++l)
      for (const auto& shape : cd.objects[l]) {
        if (skip && (*skip)[l]) continue;
        fcl::CollisionResultd res;
        if (fcl::collide(&object, shape.get(), fcl::CollisionRequestd(), res) > 0) return int(l);
      }
    return -1;
  };
  n.grasps = int(r.grasps.size());
  const double clearance = o.motion.clearance;
  for (const Grasp& g : r.grasps) {
    const GraspMotion& mo = g.motion;
    ASSERT_TRUE(mo.planned);
    std::vector<char> contact(hand.links.size(), 0);
    for (const auto* list : {&g.fingers, &g.link_contacts})
      for (const FingerContact& c : *list)
        if (c.status != ContactStatus::Rest && !c.link.empty()) contact[hand.linkIndex(c.link)] = 1;
    const VecX q_pre = jointsOf(mo.pregrasp), q_grasp = jointsOf(g.joints);
    const Vec3 &a = mo.approach_O, &c = mo.close_O;
    const double b = mo.pregrasp_backoff, D = mo.approach_distance;
    const Pose X_pre = palmBackedOff(g.X_OP, c, b);
    for (int k = 0; k <= int(D / 0.001); ++k) {
      const int hit = touching(q_pre, palmBackedOff(X_pre, a, D - k * 0.001), nullptr);
      ASSERT_LT(hit, 0) << "frame " << g.frame_index << ": " << hand.links[hit].name << " touches " << D - k * 0.001 << " m before the pre-grasp";
    }
    for (int k = 0; k < 100; ++k) {
      const double t = k / 100.0;
      const int hit = touching(q_pre + t * (q_grasp - q_pre), palmBackedOff(g.X_OP, c, (1 - t) * b), t >= 0.9 ? &contact : nullptr);
      ASSERT_LT(hit, 0) << "frame " << g.frame_index << ": " << hand.links[hit].name << " touches at t = " << t << " of the close";
    }
    // the way in is off the palm's axis by more than the 30 deg tilts
    const Vec3 axis = (g.X_OP.linear() * s->model->motion->approach_P).normalized();
    n.sideways += axis.dot(a) < std::cos(M_PI / 4);
    const double doublings = std::log2(b / clearance);
    n.bisected += b > clearance && std::abs(doublings - std::round(doublings)) > 1e-6;
    // a lifted pre-grasp closes along the palm's axis
    if ((c - a).norm() > 1e-9) {
      ++n.lifted;
      EXPECT_NEAR(axis.dot(c), 1.0, 1e-12) << "frame " << g.frame_index;
    }
  }
  std::cout << "r = " << radius << ": " << r.grasps.size() << " Barrett link grasps with a way in, " << n.sideways << " from the side, "
            << n.lifted << " lifted, " << n.bisected << " with a bisected backoff, " << r.stats.no_way_in << " without\n";
}

}  // namespace

TEST(Motion, BarrettLinkGraspsOfTheCanSlideInFromTheSide) {
  WayInCounts n;
  checkBarrettWayIns(0.035, n);  // objects/cylinder.yaml's can
  EXPECT_GT(n.sideways, 0);
}

TEST(Motion, BarrettLinkGraspsOfABarComeInLifted) {
  // a 5 cm bar: the hand backed off along its axis, the bar between the open fingers' knuckles,
  // reached from the side; the close then goes along the palm's axis, not sideways
  WayInCounts n;
  checkBarrettWayIns(0.025, n);
  EXPECT_GT(n.lifted, 0);
  // the doubling's backoff (4 or 8 cm) bisected toward the blocked one: the palm slides less
  // while the fingers close (the independent replay held 8 of the bottle's first 10, 5 before)
  EXPECT_GT(n.bisected, 0);
}
