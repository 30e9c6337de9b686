// The shake test on cases whose outcome is known without a simulator:
//   a 4 cm box of 0.2 kg pinched at the centres of two opposite faces by two opposed spherical
//   fingertips on prismatic joints, each pushing with F = 5 N and held by a 1000 N/m spring.
//   - friction 1.0: along the pinch axis the fingers themselves carry the load (one finger's
//     servo holds its target, the other pushes); across it friction can carry 2 mu F = 10 N,
//     five times the weight m g = 1.96 N: every direction must hold.
//   - friction 0.05: 2 mu F = 0.5 N < 1.96 N across the pinch axis: the box must slip in +-y and
//     +-z, and still hold along +-x.
//   - one finger only (contacts on one side): nothing opposes the squeeze: it must fail.
// Plus mass properties by the divergence theorem (box: m (b^2 + c^2) / 12) and determinism.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "../slide_hand.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "graspgen/physics/mass_properties.hpp"
#include "graspgen/physics/shake.hpp"
#include "graspgen/physics/shake_result.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

// the slide hand (tests/slide_hand.hpp) as a pinch
class ShakePinch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string tmpl = (fs::temp_directory_path() / "graspgen_shake_test_XXXXXX").string();  // our own folder
    const char* made = mkdtemp(tmpl.data());
    ASSERT_NE(made, nullptr);
    dir_ = made;
    hand_ = loadHand(graspgen::test::writeSlideHand(dir_, "pinch"));
    object_ = buildObjectModel(makeBox(Vec3(0.04, 0.04, 0.04)), "box", ObjectModelOptions{});
  }
  static void TearDownTestSuite() {
    hand_.reset();
    object_.reset();
    fs::remove_all(dir_);
  }

  // the pinch; one_sided: the right finger stays at rest (open) instead
  static Grasp pinch(bool one_sided = false) {
    Grasp g;
    g.X_OP = Pose::Identity();
    g.X_OP.translation() = Vec3(0, 0, -0.1);  // palm 10 cm below the box centre
    g.joints = {{"left", 0.02}, {"right", one_sided ? 0.0 : 0.02}};
    FingerContact l{"left", true, ContactStatus::Contact, Vec3(-0.02, 0, 0), Vec3(-1, 0, 0), 0, 1.0, ""};
    FingerContact r{"right", true, ContactStatus::Contact, Vec3(0.02, 0, 0), Vec3(1, 0, 0), 0, 1.0, ""};
    if (one_sided) r = FingerContact{"right", false, ContactStatus::Rest, Vec3::Zero(), Vec3::Zero(), -1, 0.0, ""};
    g.fingers = {l, r};
    g.contact_count = one_sided ? 1 : 2;
    return g;
  }
  // the pinch with its axis dz above the box's centre of mass: a load across the axis swings the
  // box about it (a point contact has no torsional friction)
  static Grasp offCentrePinch(double dz) {
    Grasp g = pinch();
    g.X_OP.translation().z() += dz;
    for (FingerContact& c : g.fingers) c.p_O.z() += dz;
    return g;
  }
  static ShakeOptions options(double friction) {
    ShakeOptions o;
    o.mass = 0.2;
    o.friction = friction;
    o.max_torque = 5.0;           // N (prismatic)
    o.stiffness_linear = 1000.0;  // N/m
    o.squeeze_force = 5.0;        // N
    return o;
  }

  static inline fs::path dir_;
  static inline std::shared_ptr<const HandModel> hand_;
  static inline std::shared_ptr<const ObjectModel> object_;
};

}  // namespace

TEST(MassProperties, BoxByDivergenceTheorem) {
  // a 2 x 4 x 6 cm box of 0.3 kg centred at (1, 2, 3): I = m/12 diag(b^2+c^2, a^2+c^2, a^2+b^2)
  Pose X = Pose::Identity();
  X.translation() = Vec3(1, 2, 3);
  const TriangleMesh box = makeBox(Vec3(0.02, 0.04, 0.06)).transformed(X);
  const MassProperties m = massProperties(box, true, 0.3);
  EXPECT_TRUE(m.from_mesh);
  EXPECT_NEAR(m.volume, 0.02 * 0.04 * 0.06, 1e-12);
  EXPECT_NEAR((m.com_O - Vec3(1, 2, 3)).norm(), 0.0, 1e-12);
  const Vec3 want = 0.3 / 12 * Vec3(0.04 * 0.04 + 0.06 * 0.06, 0.02 * 0.02 + 0.06 * 0.06, 0.02 * 0.02 + 0.04 * 0.04);
  EXPECT_NEAR(m.inertia_com(0, 0), want.x(), 1e-12);
  EXPECT_NEAR(m.inertia_com(1, 1), want.y(), 1e-12);
  EXPECT_NEAR(m.inertia_com(2, 2), want.z(), 1e-12);
  EXPECT_NEAR(m.inertia_com(0, 1), 0.0, 1e-12);
  // principal moments ascending: z-axis smallest here
  EXPECT_NEAR(m.principal[0], want.z(), 1e-12);
  EXPECT_NEAR(m.principal[2], want.x(), 1e-12);
}

TEST(MassProperties, OpenMeshFallsBackToItsBoundingBox) {
  TriangleMesh box = makeBox(Vec3(0.02, 0.04, 0.06));
  box.triangles.pop_back();  // a hole: the divergence theorem no longer applies
  const MassProperties m = massProperties(box, false, 0.3);
  EXPECT_FALSE(m.from_mesh);
  EXPECT_NEAR(m.inertia_com(2, 2), 0.3 / 12 * (0.02 * 0.02 + 0.04 * 0.04), 1e-12);
}

TEST(ShakeWorld, HandLinksWhereForwardKinematicsPutsThem) {
  // the multibody built from the SAH (fixed thumb opposition, mimic distals) at random joints
  const auto hand = loadHand(std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml");
  const auto object = buildObjectModel(makeBox(Vec3(0.04, 0.04, 0.04)), "box", ObjectModelOptions{});
  const auto model = makeShakeModel(hand, *object, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  HandData data = makeHandData(*hand);
  for (int trial = 0; trial < 3; ++trial) {
    VecX q = hand->q_rest;
    for (int i = 0; i < hand->nq(); ++i) q[i] = hand->q_lower[i] + (0.2 + 0.3 * trial) * (hand->q_upper[i] - hand->q_lower[i]);
    forwardKinematics(*hand, data, q);
    Pose far = Pose::Identity();
    far.translation() = Vec3(1, 0, 0);  // the object well away
    ShakeWorld world(*model, scratch, WorldOptions{}, q, {}, far);
    for (size_t l = 0; l < hand->links.size(); ++l) {
      const Pose X = world.linkPose(int(l));
      EXPECT_LT((X.translation() - data.X_PL[l].translation()).norm(), 1e-9) << hand->links[l].name;
      EXPECT_LT((X.linear() - data.X_PL[l].linear()).norm(), 1e-9) << hand->links[l].name;
    }
  }
}

TEST_F(ShakePinch, HoldsWithEnoughFriction) {
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  ASSERT_TRUE(model->mass.from_mesh) << "precondition: the box is a closed mesh";
  ShakeScratch scratch = makeShakeScratch(*model);
  const ShakeOutcome r = shakeGrasp(*model, scratch, pinch(), options(1.0));
  for (size_t d = 0; d < 6; ++d) {
    EXPECT_TRUE(r.trials[d].pass) << kShakeDirections[d] << ": drift " << r.trials[d].drift_mm << " mm, "
                                  << r.trials[d].drift_deg << " deg";
    EXPECT_GT(r.trials[d].contacts, 0) << kShakeDirections[d] << ": the fingers do not touch the box";
  }
  EXPECT_TRUE(r.pass);
  // along the pinch axis: the squeeze forces (5 N each) cancel; the load m g moves the box and both
  // holding springs (k = 1000 N/m) resist: 2 k x = m g, x = 0.98 mm; across the axis static
  // friction holds it in place
  const double x = 1000 * 0.2 * 9.81 / (2 * 1000.0);
  EXPECT_NEAR(r.trials[0].drift_mm, x, 0.3);
  EXPECT_NEAR(r.trials[1].drift_mm, x, 0.3);
  for (size_t d = 2; d < 6; ++d) EXPECT_LT(r.trials[d].drift_mm, 0.5) << kShakeDirections[d];
}

TEST_F(ShakePinch, SlipsWithLowFriction) {
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  ShakeOptions o = options(0.05);
  o.all_directions = true;
  const ShakeOutcome r = shakeGrasp(*model, scratch, pinch(), o);
  EXPECT_FALSE(r.pass);
  for (size_t d = 0; d < 6; ++d) {
    EXPECT_TRUE(r.trials[d].run) << kShakeDirections[d];
    const bool across = d >= 2;  // +-y, +-z: friction alone must carry the load
    EXPECT_EQ(r.trials[d].pass, !across) << kShakeDirections[d] << ": drift " << r.trials[d].drift_mm << " mm";
  }
  EXPECT_GT(r.drift_mm, 20.0);
  // the outcome's drifts are the largest of its trials' (shake_result.hpp)
  double most_mm = 0, most_deg = 0;
  for (const ShakeTrial& t : r.trials) most_mm = std::max(most_mm, t.drift_mm), most_deg = std::max(most_deg, t.drift_deg);
  EXPECT_EQ(r.drift_mm, most_mm);
  EXPECT_EQ(r.drift_deg, most_deg);
  // without all_directions the grasp stops at its first failed trial (+y), with the same verdict
  const ShakeOutcome fast = shakeGrasp(*model, scratch, pinch(), options(0.05));
  EXPECT_FALSE(fast.pass);
  for (size_t d = 0; d < 6; ++d) EXPECT_EQ(fast.trials[d].run, d <= 2) << kShakeDirections[d];
  EXPECT_EQ(fast.trials[2].drift_mm, r.trials[2].drift_mm);
}

// the pinch 10 mm above the box centre: a load across both the pinch axis (x) and that offset
// (z), i.e. +-y, turns the box about the pinch axis with m g 0.01 = 0.0196 N m. Two sphere tips
// touch at one point each, which resists no moment about its normal: the box spins. As soft
// fingers (torsional friction 5 mm: each contact resists 5 mm x 5 N = 0.025 N m, 0.05 N m for
// the two) it holds in every direction.
TEST_F(ShakePinch, SoftFingersHoldAMomentAboutThePinchAxisThatPointContactsDoNot) {
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  Grasp g = pinch();
  g.X_OP.translation() = Vec3(0, 0, -0.09);
  for (FingerContact& f : g.fingers) f.p_O.z() = 0.01;
  ShakeOptions o = options(1.0);
  o.all_directions = true;
  const ShakeOutcome point = shakeGrasp(*model, scratch, g, o);
  EXPECT_FALSE(point.pass);
  for (size_t d : {2, 3}) {  // +-y
    EXPECT_FALSE(point.trials[d].pass) << kShakeDirections[d];
    EXPECT_GT(point.trials[d].drift_deg, 15.0) << kShakeDirections[d] << ": it turns about the pinch axis";
  }
  o.torsional_friction = 0.005;
  const ShakeOutcome soft = shakeGrasp(*model, scratch, g, o);
  for (size_t d = 0; d < 6; ++d)
    EXPECT_TRUE(soft.trials[d].pass) << kShakeDirections[d] << ": drift " << soft.trials[d].drift_mm << " mm, "
                                     << soft.trials[d].drift_deg << " deg";
  EXPECT_TRUE(soft.pass);
  // the list's value, and only where it was written
  GraspList list;
  EXPECT_EQ(listTorsionalFriction(list), 0.0);
  list.header.parameters = {{"torsional_friction", "0.0025"}};
  EXPECT_EQ(listTorsionalFriction(list), 0.0025);
  bool listed = false;
  for (const auto& [k, v] : shakeOptionList(o)) listed |= k == "torsional_friction";
  EXPECT_TRUE(listed);
  for (const auto& [k, v] : shakeOptionList(options(1.0))) EXPECT_NE(k, "torsional_friction") << "point contacts keep the old list";
}

TEST_F(ShakePinch, OneSidedContactFails) {
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  const ShakeOutcome r = shakeGrasp(*model, scratch, pinch(true), options(1.0));
  EXPECT_FALSE(r.pass);
}

TEST_F(ShakePinch, SameResultForAnyThreadCount) {
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  std::vector<Grasp> grasps;
  for (int i = 0; i < 4; ++i) {
    Grasp g = pinch(i == 3);
    g.X_OP.translation().y() += 0.002 * i;  // slightly different grasps
    grasps.push_back(g);
  }
  ShakeOptions o = options(0.3);
  o.threads = 1;
  const auto a = shakeGrasps(*model, grasps, o);
  o.threads = 3;
  const auto b = shakeGrasps(*model, grasps, o);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t d = 0; d < 6; ++d) {
      EXPECT_EQ(a[i].trials[d].drift_mm, b[i].trials[d].drift_mm) << "grasp " << i << " " << kShakeDirections[d];
      EXPECT_EQ(a[i].trials[d].drift_deg, b[i].trials[d].drift_deg) << "grasp " << i << " " << kShakeDirections[d];
    }
}

TEST_F(ShakePinch, EndingAtRestGivesTheVerdictOfTheFullRun) {
  // the fast path (squeeze and load end once at rest) against the brute force (every phase to its
  // end): the same verdict per direction, and the drifts within a fraction of a millimetre
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  for (double mu : {1.0, 0.05}) {
    ShakeOptions fast = options(mu), full = options(mu);
    fast.all_directions = full.all_directions = true;
    full.settle_checks = 0;
    const ShakeOutcome a = shakeGrasp(*model, scratch, pinch(), fast), b = shakeGrasp(*model, scratch, pinch(), full);
    int settled = 0;
    for (size_t d = 0; d < 6; ++d) {
      EXPECT_FALSE(b.trials[d].settled) << "settle_checks 0 runs to the end";
      settled += a.trials[d].settled;
      EXPECT_EQ(a.trials[d].pass, b.trials[d].pass) << "mu " << mu << " " << kShakeDirections[d];
      if (b.trials[d].pass) {
        EXPECT_NEAR(a.trials[d].drift_mm, b.trials[d].drift_mm, 0.3) << kShakeDirections[d];
      }
    }
    if (mu == 1.0) {
      EXPECT_GE(settled, 4) << "precondition: the holding pinch comes to rest before the end";
    }
  }
}

// The verdict against its definition (shake_result.hpp: a trial passes when it did not leave and
// both drifts are below their thresholds; it left when a drift passed 3x its threshold). With the
// settle speeds so high that the object never counts as moving and settle_checks 0, every trial
// runs to its end whatever the thresholds, so a run with loose thresholds measures the drifts a
// run with tight ones judges. The pinch 3 mm above the centre of mass lets a load across it swing
// the box about the pinch axis, far beyond its small displacement.
namespace {
ShakeOptions judgedOnDriftAlone(double friction) {
  ShakeOptions o;
  o.mass = 0.2;
  o.friction = friction;
  o.max_torque = 5.0;
  o.stiffness_linear = 1000.0;
  o.squeeze_force = 5.0;
  o.all_directions = true;
  o.settle_checks = 0;
  o.settle_speed_mm_s = o.settle_spin_deg_s = 1e9;
  o.max_drift_mm = o.max_drift_deg = 1e6;
  return o;
}
size_t mostTurned(const ShakeOutcome& r) {
  size_t d = 0;
  for (size_t k = 1; k < 6; ++k)
    if (r.trials[k].drift_deg > r.trials[d].drift_deg) d = k;
  return d;
}
}  // namespace

TEST_F(ShakePinch, RotationPastItsThresholdFailsTheTrial) {
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  const ShakeOptions loose = judgedOnDriftAlone(1.0);
  const Grasp g = offCentrePinch(0.003);
  const ShakeOutcome a = shakeGrasp(*model, scratch, g, loose);
  ASSERT_TRUE(a.pass);
  const size_t d = mostTurned(a);
  const double turned = a.trials[d].drift_deg;
  ASSERT_GT(turned, 1.0) << "precondition: the box swings about the pinch axis";
  // the rotation threshold just below the largest rotation, the distance threshold far away
  ShakeOptions tight = loose;
  tight.max_drift_deg = turned / 1.01;
  const ShakeOutcome b = shakeGrasp(*model, scratch, g, tight);
  ASSERT_FALSE(b.trials[d].left) << "precondition: the rotation stays below 3x the threshold";
  EXPECT_EQ(b.trials[d].drift_deg, turned) << "the same run";
  EXPECT_LT(b.trials[d].drift_mm, tight.max_drift_mm);
  EXPECT_FALSE(b.trials[d].pass) << kShakeDirections[d] << " turned " << turned << " deg, threshold " << tight.max_drift_deg;
  EXPECT_FALSE(b.pass);
  for (size_t k = 0; k < 6; ++k) {
    const ShakeTrial& t = b.trials[k];
    EXPECT_EQ(t.pass, !t.left && t.drift_mm < tight.max_drift_mm && t.drift_deg < tight.max_drift_deg) << kShakeDirections[k];
  }
}

TEST_F(ShakePinch, RotationPastThreeTimesItsThresholdHasLeft) {
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  const ShakeOptions loose = judgedOnDriftAlone(1.0);
  const Grasp g = offCentrePinch(0.003);
  const ShakeOutcome a = shakeGrasp(*model, scratch, g, loose);
  const size_t d = mostTurned(a);
  const double turned = a.trials[d].drift_deg;
  ASSERT_GT(turned, 1.0) << "precondition: the box swings about the pinch axis";
  // 3x the rotation threshold at 3/4 of the rotation: passed on the way (the millimetre
  // threshold stays at 1 km: only the rotation can say 'left')
  ShakeOptions tight = loose;
  tight.max_drift_deg = turned / 4;
  const ShakeOutcome b = shakeGrasp(*model, scratch, g, tight);
  EXPECT_TRUE(b.trials[d].left) << kShakeDirections[d] << " turned " << turned << " deg, threshold " << tight.max_drift_deg;
  EXPECT_GT(b.trials[d].drift_deg, 3 * tight.max_drift_deg);
  EXPECT_FALSE(b.trials[d].pass);
}

TEST(ShakeSummary, CountsFailuresOnlyInDirectionsThatRan) {
  // three grasps counted by hand: one holds in all six directions; one fails at +y and stops
  // there (-y, +z, -z never ran); one ran every direction and failed in -x and +z
  std::vector<ShakeOutcome> out(3);
  for (ShakeTrial& t : out[0].trials) t.run = t.pass = true;
  out[0].pass = true;
  for (size_t d = 0; d < 3; ++d) out[1].trials[d].run = true;
  out[1].trials[0].pass = out[1].trials[1].pass = true;  // +y (2) failed
  for (size_t d = 0; d < 6; ++d) {
    out[2].trials[d].run = true;
    out[2].trials[d].pass = d != 1 && d != 4;
  }
  const ShakeSummary s = summarizeShake(out);
  EXPECT_EQ(s.shaken, 3u);
  EXPECT_EQ(s.passed, 1u);
  EXPECT_EQ(s.failed, 2u);
  const std::array<std::uint64_t, 6> want = {0, 1, 1, 0, 1, 0};
  EXPECT_EQ(s.failed_by_direction, want);
}

TEST(ShakeWorld, RestoredWorldGoesOnFromTheState) {
  // a world stepped 30 times, and a fresh one restored to its state: both then step alike (only
  // the solver's warm start differs), and far from a world that was not restored
  const auto hand = loadHand(std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml");
  const auto object = buildObjectModel(makeBox(Vec3(0.04, 0.04, 0.04)), "box", ObjectModelOptions{});
  const auto model = makeShakeModel(hand, *object, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  VecX q = hand->q_rest;
  for (int i = 0; i < hand->nq(); ++i) q[i] = hand->q_lower[i] + 0.4 * (hand->q_upper[i] - hand->q_lower[i]);
  Pose far = Pose::Identity();
  far.translation() = Vec3(1, 0, 0);  // no contact: the object falls freely, the fingers swing
  std::vector<double> tau(size_t(hand->nq()), 0.05);
  WorldOptions wo;
  ShakeWorld a(*model, scratch, wo, q, tau, far);
  a.setGravity(Vec3(0, 0, -9.81));
  for (int s = 0; s < 30; ++s) a.step();
  const ShakeWorld::State st = a.state();
  ShakeWorld b(*model, scratch, wo, q, tau, far), c(*model, scratch, wo, q, tau, far);
  b.restore(st);
  b.setGravity(Vec3(0, 0, -9.81));
  c.setGravity(Vec3(0, 0, -9.81));
  for (int s = 0; s < 10; ++s) {
    a.step();
    b.step();
    c.step();
  }
  EXPECT_LT((a.objectPose().translation() - b.objectPose().translation()).norm(), 1e-9);
  EXPECT_LT((a.jointPositions() - b.jointPositions()).norm(), 1e-9);
  EXPECT_GT((a.objectPose().translation() - c.objectPose().translation()).norm(), 1e-3);
  EXPECT_GT((a.jointPositions() - c.jointPositions()).norm(), 1e-3);
}

TEST(ShakeWorld, DrivesTrackAMovingTargetWhenItsRateIsFedForward) {
  // the SAH's joints driven from 0.2 to 0.6 of their ranges in 0.4 s, no object near: a drive
  // without the rate falls a time constant behind (dt / gain: the LEAP Hand's closes lagged
  // 0.064 rad); with it, a tenth of that (the spring's bound, K x error, caps what it pushes)
  const auto hand = loadHand(std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml");
  const auto object = buildObjectModel(makeBox(Vec3(0.04, 0.04, 0.04)), "box", ObjectModelOptions{});
  const auto model = makeShakeModel(hand, *object, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  const VecX span = hand->q_upper - hand->q_lower;
  const VecX qa = hand->q_lower + 0.2 * span, qb = hand->q_lower + 0.6 * span;
  Pose far = Pose::Identity();
  far.translation() = Vec3(1, 0, 0);
  WorldOptions wo;
  const int steps = int(std::lround(0.4 / wo.time_step));
  const VecX qdot = (qb - qa) / (steps * wo.time_step);
  // the largest joint lag behind the target over the second half of the move
  const auto lag = [&](bool feed) {
    ShakeWorld w(*model, scratch, wo, qa, {}, far);
    double worst = 0;
    for (int s = 0; s < steps; ++s) {
      const VecX qt = qa + (qb - qa) * (double(s + 1) / steps);
      w.setDriveTargets(qt, feed ? qdot : VecX());
      w.step();
      if (2 * s < steps) continue;
      const VecX qp = w.jointPositions();
      for (int i = 0; i < qp.size(); ++i)
        if (model->links[size_t(i)].driven)
          worst = std::max(worst, std::abs(qp[i] - jointValue(hand->joints[size_t(model->links[size_t(i)].joint)], qt)));
    }
    return worst;
  };
  const double without = lag(false), with = lag(true);
  EXPECT_GT(without, 0.01) << "precondition: an undriven rate lags";
  EXPECT_LT(with, 0.2 * without) << without;  // 0.0057 vs 0.052 rad here
}

TEST_F(ShakePinch, CancelFlagStopsTheShake) {
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  const std::vector<Grasp> grasps(3, pinch(false));
  ShakeOptions o = options(1.0);
  std::atomic<bool> cancel{true};
  o.cancel = &cancel;
  for (int threads : {1, 2}) {
    o.threads = threads;
    EXPECT_THROW(shakeGrasps(*model, grasps, o), Cancelled);
  }
  cancel = false;  // a flag that stays false changes nothing
  EXPECT_EQ(shakeGrasps(*model, grasps, o).size(), grasps.size());
}

TEST(ApplyShake, HoldingFirstThenUnshakenThenSlipping) {
  // five grasps, the first three shaken: rank 1 slips, 2 holds, 3 slips; 4 and 5 not shaken
  GraspList list;
  for (int i = 0; i < 5; ++i) {
    Grasp g;
    g.rank = i + 1;
    g.frame_index = 10 + i;
    list.grasps.push_back(g);
  }
  std::vector<ShakeOutcome> out(3);
  out[1].pass = true;
  GraspList a = list;
  const ShakeSummary s = applyShake(a, out, false, true);
  EXPECT_EQ(s.shaken, 3u);
  EXPECT_EQ(s.passed, 1u);
  ASSERT_EQ(a.grasps.size(), 5u);
  const std::vector<int> want = {11, 13, 14, 10, 12};  // held, unshaken (in order), slipped (in order)
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(a.grasps[i].frame_index, want[i]) << i;
    EXPECT_EQ(a.grasps[i].rank, int(i + 1));
  }
  EXPECT_FALSE(a.grasps[1].holding.shaken);
  EXPECT_TRUE(a.grasps[3].holding.shaken);
  // keep: only the grasp known to hold stays
  GraspList b = list;
  applyShake(b, out, true, true);
  ASSERT_EQ(b.grasps.size(), 1u);
  EXPECT_EQ(b.grasps[0].frame_index, 11);
  EXPECT_EQ(b.grasps[0].rank, 1);
  // neither: the order stays, every shaken grasp keeps its rank
  GraspList c = list;
  applyShake(c, out, false, false);
  for (size_t i = 0; i < 5; ++i) EXPECT_EQ(c.grasps[i].frame_index, 10 + int(i));
}

TEST(ShakeModel, DenseMeshSimplifiedWithinTheDeviation) {
  // an icosphere of 20480 triangles (r = 4 cm): simplified towards 2000 triangles, never beyond
  // 0.2 mm: every kept vertex is a mesh vertex, so it stays on the sphere; the mass properties
  // are those of the full mesh
  const auto hand = loadHand(std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml");
  const auto object = buildObjectModel(makeIcosphere(0.04, 5), "sphere", ObjectModelOptions{});
  ASSERT_EQ(object->mesh.triangles.size(), 20480u) << "precondition: a dense sphere";
  const auto full = makeShakeModel(hand, *object, 0.2, 0.03, 0);
  const auto simple = makeShakeModel(hand, *object, 0.2, 0.03, 2000, 2e-4);
  EXPECT_EQ(full->indices.size(), 3u * 20480u);
  EXPECT_LT(simple->indices.size(), full->indices.size() / 2);
  EXPECT_GT(simple->simplify_deviation, 0.0);
  EXPECT_LE(simple->simplify_deviation, 2e-4 * 1.01);
  EXPECT_EQ(simple->mass.mass, full->mass.mass);
  EXPECT_NEAR((simple->mass.com_O - full->mass.com_O).norm(), 0.0, 1e-15);
  // the simplified surface: every triangle centroid within 0.2 mm (+ the chord sag of the
  // original 1.2 mm triangles) of the sphere
  for (size_t t = 0; t + 2 < simple->indices.size(); t += 3) {
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const int v = simple->indices[t + size_t(k)];
      c += Vec3(simple->vertices_B[3 * size_t(v)], simple->vertices_B[3 * size_t(v) + 1], simple->vertices_B[3 * size_t(v) + 2]);
    }
    c /= 3;
    EXPECT_GT(c.norm(), 0.04 - 4e-4) << "triangle " << t / 3;
  }
}

// the fast protocol's order (shakeTrialOrder): the directions whose load the touching contacts'
// inward normals oppose least come first, ties in kShakeDirections order; a finger at rest counts
// for nothing; the load frame turns the directions
TEST_F(ShakePinch, FastOrderTriesTheLeastOpposedLoadsFirst) {
  Grasp g = pinch();  // the pinch along x: +-x are opposed by one finger each, +-y and +-z by none
  EXPECT_EQ(shakeTrialOrder(g, Mat3::Identity()), (std::array<int, 6>{2, 3, 4, 5, 0, 1}));
  // a third contact under the box (outward normal -z) opposes a load along -z as well
  g.fingers.push_back(FingerContact{"left", true, ContactStatus::Contact, Vec3(0, 0, -0.02), Vec3(0, 0, -1), 0, 1.0, ""});
  EXPECT_EQ(shakeTrialOrder(g, Mat3::Identity()), (std::array<int, 6>{2, 3, 4, 0, 1, 5}));
  g.fingers.back().status = ContactStatus::Rest;
  EXPECT_EQ(shakeTrialOrder(g, Mat3::Identity()), (std::array<int, 6>{2, 3, 4, 5, 0, 1}));
  // the palm turned 90 deg about z: the pinch axis is the palm's y
  g = pinch();
  g.X_OP.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_EQ(shakeTrialOrder(g, Mat3::Identity()), (std::array<int, 6>{0, 1, 4, 5, 2, 3}));
}

// the fast protocol gives the full one's verdicts on the pinch: every direction holds with
// friction 1, and with friction 0.05 it fails at its first trial, a direction across the pinch
// (the first in its order), where the full protocol first held along +-x
TEST_F(ShakePinch, FastGivesTheVerdictsOfTheFullProtocol) {
  const auto model = makeShakeModel(hand_, *object_, 0.2);
  ShakeScratch scratch = makeShakeScratch(*model);
  for (const double mu : {1.0, 0.05}) {
    const ShakeOutcome full = shakeGrasp(*model, scratch, pinch(), options(mu));
    ShakeOptions o = options(mu);
    o.fast = true;
    const ShakeOutcome fast = shakeGrasp(*model, scratch, pinch(), o);
    EXPECT_EQ(fast.pass, full.pass) << "friction " << mu;
    EXPECT_EQ(fast.pass, mu > 0.5) << "friction " << mu;
    int run = 0;
    for (const ShakeTrial& t : fast.trials) run += t.run;
    EXPECT_EQ(run, mu > 0.5 ? 6 : 1) << "friction " << mu << ": the failing grasp should stop at its first trial";
  }
}
