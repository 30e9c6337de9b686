// The replay of a planned motion (physics/shake_replay.cpp) on the slide-hand pinch of a 4 cm box
// (tests/slide_hand.hpp, as tests/physics/test_shake.cpp): palm 10 cm below the box centre, the
// fingertips slide along x at the box's height. The motion: stand-off 3 cm + backoff 1 cm below
// the grasp pose, the palm moves up (+z) with the slides open (q = 0: the tips 2 cm clear of the
// box's sides), closes to q = 0.02 (the tips on the faces x = -+0.02) and squeezes to q = 0.025
// (5 mm in: 5 N at 1000 N/m).
#include <gtest/gtest.h>

#include <cmath>

#include "../slide_hand.hpp"
#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "graspgen/physics/shake.hpp"

using namespace graspgen;

namespace {

class ShakeReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    hand_ = loadHand(test::writeSlideHand(test::scratchDir("shake_replay"), "pinch"));
    object_ = buildObjectModel(makeBox(Vec3(0.04, 0.04, 0.04)), "box", ObjectModelOptions{});
    model_ = makeShakeModel(hand_, *object_, 0.2);
  }
  static void TearDownTestSuite() {
    model_.reset();
    hand_.reset();
    object_.reset();
  }
  // the pinch with its motion; pregrasp: both slides' open value
  static Grasp pinch(double pregrasp = 0.0) {
    Grasp g;
    g.X_OP = Pose::Identity();
    g.X_OP.translation() = Vec3(0, 0, -0.1);
    g.joints = {{"left", 0.02}, {"right", 0.02}};
    g.fingers = {FingerContact{"left", true, ContactStatus::Contact, Vec3(-0.02, 0, 0), Vec3(-1, 0, 0), 0, 1.0, ""},
                 FingerContact{"right", true, ContactStatus::Contact, Vec3(0.02, 0, 0), Vec3(1, 0, 0), 0, 1.0, ""}};
    g.contact_count = 2;
    GraspMotion& m = g.motion;
    m.planned = true;
    m.pregrasp = {{"left", pregrasp}, {"right", pregrasp}};
    m.squeeze = {{"left", 0.025}, {"right", 0.025}};
    m.approach_O = Vec3(0, 0, 1);
    m.approach_distance = 0.03;
    m.pregrasp_backoff = 0.01;
    m.close_O = m.approach_O;
    m.retreat_O = Vec3(0, 0, -1);
    m.retreat_distance = 0.05;
    return g;
  }
  static ShakeOptions options() {
    ShakeOptions o;
    o.friction = 1.0;
    o.max_torque = 5.0;           // N (prismatic)
    o.stiffness_linear = 1000.0;  // N/m
    return o;
  }
  static inline std::shared_ptr<const HandModel> hand_;
  static inline std::shared_ptr<const ObjectModel> object_;
  static inline std::shared_ptr<const ShakeModel> model_;
};

}  // namespace

TEST_F(ShakeReplay, ClearApproachReplaysAndHolds) {
  ShakeScratch scratch = makeShakeScratch(*model_);
  const ShakeOutcome r = shakeGrasp(*model_, scratch, pinch(), options());
  EXPECT_TRUE(r.replayed);
  // the palm swept 4 cm past the resting box without touching it: the box stayed where it rests
  EXPECT_LT(r.pushed_mm, 1.0);
  EXPECT_FALSE(r.pushed);
  EXPECT_TRUE(r.pass) << "drift " << r.drift_mm << " mm, " << r.drift_deg << " deg";
  for (size_t d = 0; d < 6; ++d) EXPECT_GT(r.trials[d].contacts, 0) << kShakeDirections[d];
}

TEST_F(ShakeReplay, LiftedPregraspIsReachedFromTheSideAndClosesAlongItsOwnDirection) {
  // the pre-grasp 5 cm below the grasp (tips under the box), reached along the slides' axis x, then
  // the close up along z: the tips pass under the box and rise to its faces. Backed off along the
  // approach instead, the close would drag a tip 5 cm through the box at its height
  ShakeScratch scratch = makeShakeScratch(*model_);
  Grasp g = pinch();
  g.motion.approach_O = Vec3(1, 0, 0);
  g.motion.close_O = Vec3(0, 0, 1);
  g.motion.pregrasp_backoff = 0.05;
  const ShakeOutcome lifted = shakeGrasp(*model_, scratch, g, options());
  EXPECT_TRUE(lifted.replayed);
  EXPECT_LT(lifted.pushed_mm, 1.0);
  EXPECT_TRUE(lifted.pass) << lifted.drift_mm << " mm";
  g.motion.close_O = g.motion.approach_O;
  const ShakeOutcome along = shakeGrasp(*model_, scratch, g, options());
  EXPECT_GT(along.pushed_mm, 10.0);
}

TEST_F(ShakeReplay, ApproachThroughTheObjectPushesItAndIsReported) {
  // pre-grasp slides closed to 0.03: the tips (centres at x = -+0.02) run into the box's bottom
  // face after 1 cm of the way in and carry it up by the rest of the 4 cm
  ShakeScratch scratch = makeShakeScratch(*model_);
  const ShakeOutcome r = shakeGrasp(*model_, scratch, pinch(0.03), options());
  EXPECT_TRUE(r.replayed);
  EXPECT_GT(r.pushed_mm, 10.0);
  EXPECT_TRUE(r.pushed);
  const ShakeSummary s = summarizeShake({r, shakeGrasp(*model_, scratch, pinch(), options())});
  EXPECT_EQ(s.replayed, 2u);
  EXPECT_EQ(s.pushed, 1u);
  const std::string json = shakeSummaryJson(s, shakeOptionList(options(), true), "in.yaml", "out.yaml");
  EXPECT_NE(json.find("\"pushed\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"approach_speed\""), std::string::npos) << json;
}

TEST_F(ShakeReplay, FromGraspShakesAsWithoutMotion) {
  ShakeScratch scratch = makeShakeScratch(*model_);
  Grasp still = pinch(0.03);
  still.motion = GraspMotion{};
  ShakeOptions o = options();
  const ShakeOutcome today = shakeGrasp(*model_, scratch, still, o);
  o.from_grasp = true;
  const ShakeOutcome kept = shakeGrasp(*model_, scratch, pinch(0.03), o);
  EXPECT_FALSE(today.replayed);
  EXPECT_FALSE(kept.replayed);
  EXPECT_EQ(kept.pushed_mm, 0.0);
  for (size_t d = 0; d < 6; ++d) EXPECT_EQ(kept.trials[d].drift_mm, today.trials[d].drift_mm) << kShakeDirections[d];
  EXPECT_FALSE(replaysMotions({pinch()}, o));
  EXPECT_TRUE(replaysMotions({still, pinch()}, options()));
  // a list shaken as before writes the options as before
  for (const auto& [k, v] : shakeOptionList(options())) EXPECT_NE(k, "approach_speed");
}

TEST_F(ShakeReplay, SameResultForAnyThreadCount) {
  std::vector<Grasp> grasps;
  for (int i = 0; i < 4; ++i) {
    Grasp g = pinch(i == 3 ? 0.03 : 0.0);
    g.X_OP.translation().y() += 0.002 * i;
    grasps.push_back(g);
  }
  ShakeOptions o = options();
  o.friction = 0.3;
  o.threads = 1;
  const auto a = shakeGrasps(*model_, grasps, o);
  o.threads = 3;
  const auto b = shakeGrasps(*model_, grasps, o);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i].replayed);
    EXPECT_EQ(a[i].pushed_mm, b[i].pushed_mm) << "grasp " << i;
    for (size_t d = 0; d < 6; ++d) {
      EXPECT_EQ(a[i].trials[d].drift_mm, b[i].trials[d].drift_mm) << "grasp " << i << " " << kShakeDirections[d];
      EXPECT_EQ(a[i].trials[d].drift_deg, b[i].trials[d].drift_deg) << "grasp " << i << " " << kShakeDirections[d];
    }
  }
}

TEST(ShakePreset, DexGraspBenchSetsThePublishedNumbers) {
  // DexGraspBench main (1e7a5a6): config/task/eval.yaml, src/task/eval_func/fc_mocap.py,
  // src/util/hand_util.py, assets/hand (docs/physics-check.md)
  ShakeOptions o;
  o.threads = 3;
  applyShakePreset(o, "dexgraspbench");
  EXPECT_EQ(o.preset, "dexgraspbench");
  EXPECT_EQ(o.threads, 3);
  const std::vector<std::pair<double, double>> numbers{
      {o.mass, 0.1},          {o.friction, 0.6},      {o.torsional_friction, 0.02}, {o.acceleration, 10.0},
      {o.ramp_time, 0.0},     {o.load_time, 2.0},     {o.max_drift_mm, 50.0},       {o.max_drift_deg, 15.0},
      {o.stiffness, 5.0},     {o.max_torque, 3.0},    {o.max_penetration_mm, 10.0}, {o.close_time, 0.4},
      {o.squeeze_ramp_time, 0.4}, {o.squeeze_time, 0.0}};
  for (size_t i = 0; i < numbers.size(); ++i) EXPECT_EQ(numbers[i].first, numbers[i].second) << "row " << i;
  EXPECT_TRUE(o.preset_friction);
  EXPECT_FALSE(o.replay_approach);
  EXPECT_EQ(o.load_frame, LoadFrame::Object);
  EXPECT_NO_THROW(checkShakeOptions(o));
  // graspgen: today's values
  const ShakeOptions g = shakePreset("graspgen");
  EXPECT_EQ(g.mass, ShakeOptions{}.mass);
  EXPECT_EQ(g.load_frame, LoadFrame::Palm);
  EXPECT_FALSE(g.preset_friction);
  EXPECT_THROW(shakePreset("mujoco"), Error);
}

TEST_F(ShakeReplay, LoadsAlongTheObjectsAxesWhenAsked) {
  // the palm turned 90 deg about z: the pinch axis (palm x) is the object's y. At friction 0.05
  // the pinch slips across its axis (2 mu F = 0.5 N < m g) and holds along it: palm directions
  // +-x hold, object directions +-x (the palm's -+y) slip, and the reverse for +-y
  ShakeScratch scratch = makeShakeScratch(*model_);
  Grasp g = pinch();
  g.X_OP.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  g.X_OP.translation() = Vec3(0, 0, -0.1);
  g.fingers[0].p_O = Vec3(0, -0.02, 0), g.fingers[0].n_O = Vec3(0, -1, 0);
  g.fingers[1].p_O = Vec3(0, 0.02, 0), g.fingers[1].n_O = Vec3(0, 1, 0);
  ShakeOptions o = options();
  o.friction = 0.05;
  o.all_directions = true;
  const ShakeOutcome palm = shakeGrasp(*model_, scratch, g, o);
  o.load_frame = LoadFrame::Object;
  const ShakeOutcome object = shakeGrasp(*model_, scratch, g, o);
  for (size_t d = 0; d < 4; ++d) {
    EXPECT_EQ(palm.trials[d].pass, d < 2) << "palm " << kShakeDirections[d] << " " << palm.trials[d].drift_mm << " mm";
    EXPECT_EQ(object.trials[d].pass, d >= 2) << "object " << kShakeDirections[d] << " " << object.trials[d].drift_mm << " mm";
  }
}

TEST_F(ShakeReplay, DexGraspBenchPresetStartsAtThePregrasp) {
  // no stand-off: the replay starts at the pre-grasp pose; the pinch holds; a pre-grasp in the
  // box fails at once (its penetration check, here at 3 mm: the box is a triangle shell, so a
  // sphere tip shows at most its radius in depth)
  ShakeScratch scratch = makeShakeScratch(*model_);
  ShakeOptions o = options();
  applyShakePreset(o, "dexgraspbench");
  o.stiffness_linear = 1000.0;
  o.max_torque = 5.0;
  const ShakeOutcome held = shakeGrasp(*model_, scratch, pinch(), o);
  EXPECT_TRUE(held.replayed);
  EXPECT_LT(held.pushed_mm, 1.0);
  EXPECT_TRUE(held.pass) << held.drift_mm << " mm";
  Grasp deep = pinch(0.025);  // the tips 5 mm into the box's sides (1 cm below the grasp: the backoff)
  o.max_penetration_mm = 3.0;
  const ShakeOutcome inside = shakeGrasp(*model_, scratch, deep, o);
  EXPECT_TRUE(inside.penetrating);
  EXPECT_FALSE(inside.pass);
  EXPECT_EQ(inside.pushed_mm, 0.0) << "nothing moved: no push to report";
  EXPECT_FALSE(inside.pushed);
  o.max_penetration_mm = 0.0;  // unchecked: it is simulated
  EXPECT_FALSE(shakeGrasp(*model_, scratch, deep, o).penetrating);
}
