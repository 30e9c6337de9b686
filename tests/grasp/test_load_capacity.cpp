// The load capacity (grasp/load_capacity.hpp) on a case computable by hand: a 4 cm box (0.2 kg,
// load m g = 1.962 N) pinched at the centres of two opposite faces (x = -+0.02) by two fingers,
// each a single revolute joint about y right below its contact (the lever arm is L = 0.1 m, along
// z), torque limit T. A finger pushes at most T / L; across the pinch (+-y, +-z) friction carries
// 2 mu T / L (those torques need no joint torque: the lever is parallel to them), along the pinch
// (+-x) one finger carries T / L. So alpha = min(1, 2 mu) T / (L m g).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_temp.hpp"
#include "graspgen/grasp/load_capacity.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

// two one-joint fingers: joints at x = -+0.02 on the palm, axis y; tip spheres 0.1 m above them
std::string writeLeverHand(const fs::path& dir) {
  std::ofstream(dir / "lever.urdf") << R"(<robot name="lever">
  <link name="palm"><collision><origin xyz="0 0 -0.01"/><geometry><box size="0.12 0.04 0.02"/></geometry></collision></link>
  <link name="left_tip"><collision><origin xyz="-0.01 0 0.1"/><geometry><sphere radius="0.01"/></geometry></collision></link>
  <link name="right_tip"><collision><origin xyz="0.01 0 0.1"/><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="left" type="revolute"><parent link="palm"/><child link="left_tip"/>
    <origin xyz="-0.02 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="right" type="revolute"><parent link="palm"/><child link="right_tip"/>
    <origin xyz="0.02 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>
)";
  std::ofstream(dir / "hand.yaml") << R"(name: lever
urdf: lever.urdf
palm_link: palm
fingers:
  - {name: left, tip_link: left_tip, tip_offset: [-0.01, 0, 0.1], tip_radius: 0.01}
  - {name: right, tip_link: right_tip, tip_offset: [0.01, 0, 0.1], tip_radius: 0.01}
)";
  return (dir / "hand.yaml").string();
}

class LoadCapacity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    hand_ = loadHand(writeLeverHand(test::scratchDir("load_capacity")));
    object_ = buildObjectModel(makeBox(Vec3(0.04, 0.04, 0.04)), "box", ObjectModelOptions{});
  }
  static void TearDownTestSuite() {
    hand_.reset();
    object_.reset();
  }
  // the pinch: palm 10 cm below the box centre, both contacts at the box's mid-height
  static Grasp pinch() {
    Grasp g;
    g.X_OP = Pose::Identity();
    g.X_OP.translation() = Vec3(0, 0, -0.1);
    g.joints = {{"left", 0.0}, {"right", 0.0}};
    g.fingers = {FingerContact{"left", true, ContactStatus::Contact, Vec3(-0.02, 0, 0), Vec3(-1, 0, 0), 0, 1.0, ""},
                 FingerContact{"right", true, ContactStatus::Contact, Vec3(0.02, 0, 0), Vec3(1, 0, 0), 0, 1.0, ""}};
    g.contact_count = 2;
    return g;
  }
  static LoadCapacityOptions options(double mu, double torque) {
    LoadCapacityOptions o;
    o.friction = mu;
    o.max_torque = torque;
    o.mass = 0.2;
    o.acceleration = 9.81;
    return o;
  }
  static double alpha(double mu, double torque, double L = 0.1) { return std::min(1.0, 2 * mu) * torque / L / (0.2 * 9.81); }

  static inline std::shared_ptr<const HandModel> hand_;
  static inline std::shared_ptr<const ObjectModel> object_;
};

}  // namespace

TEST_F(LoadCapacity, TorqueLimitOverLeverArmAndFriction) {
  // friction binds across the pinch (2 mu < 1), the finger's push along it
  EXPECT_NEAR(loadCapacity(*hand_, *object_, pinch(), options(0.25, 1.0)), alpha(0.25, 1.0), 1e-6);  // 2.548
  // with mu = 0.5 every direction takes T / L
  EXPECT_NEAR(loadCapacity(*hand_, *object_, pinch(), options(0.5, 1.0)), alpha(0.5, 1.0), 1e-6);  // 5.097
}

TEST_F(LoadCapacity, HalfTheTorqueLimitHalvesIt) {
  const double full = loadCapacity(*hand_, *object_, pinch(), options(0.25, 1.0));
  const double half = loadCapacity(*hand_, *object_, pinch(), options(0.25, 0.5));
  EXPECT_GT(full, 1.0);
  EXPECT_NEAR(half, full / 2, 1e-6);
}

TEST_F(LoadCapacity, LongerLeverArmLowersIt) {
  // the palm 2 cm lower: the levers grow to 0.12 m (still along z), each finger pushes T / 0.12
  Grasp g = pinch();
  g.X_OP.translation().z() = -0.12;
  EXPECT_NEAR(loadCapacity(*hand_, *object_, g, options(0.25, 1.0)), alpha(0.25, 1.0, 0.12), 1e-6);
}

TEST_F(LoadCapacity, NormalForceBoundLimitsIt) {
  LoadCapacityOptions o = options(0.25, 1.0);
  o.max_normal_force = 5.0;  // below T / L = 10 N: friction 2 mu 5 N carries the cross loads
  EXPECT_NEAR(loadCapacity(*hand_, *object_, pinch(), o), 2 * 0.25 * 5.0 / (0.2 * 9.81), 1e-6);
}

TEST_F(LoadCapacity, ADirectionTheContactsCannotResistGivesZero) {
  // no friction: nothing resists a load across the pinch
  EXPECT_EQ(loadCapacity(*hand_, *object_, pinch(), options(0.0, 1.0)), 0.0);
  // one finger only: nothing opposes its push
  Grasp g = pinch();
  g.fingers[1] = FingerContact{"right", false, ContactStatus::Rest, Vec3::Zero(), Vec3::Zero(), -1, 0.0, ""};
  EXPECT_EQ(loadCapacity(*hand_, *object_, g, options(1.0, 1.0)), 0.0);
}

TEST_F(LoadCapacity, LinkContactsLoadTheirLinksChain) {
  // the right finger's contact given as a link contact of its tip link: the same chain, the same value
  Grasp g = pinch();
  FingerContact link = g.fingers[1];
  link.link = "right_tip";
  g.link_contacts = {link};
  g.fingers[1] = FingerContact{"right", false, ContactStatus::Rest, Vec3::Zero(), Vec3::Zero(), -1, 0.0, ""};
  EXPECT_NEAR(loadCapacity(*hand_, *object_, g, options(0.25, 1.0)), alpha(0.25, 1.0), 1e-6);
  // on the palm instead (no joint holds it): the left finger's T / L still limits its push and,
  // since the pinch's normal forces balance, the friction of both contacts
  g.link_contacts[0].link = "palm";
  const double palm = loadCapacity(*hand_, *object_, g, options(0.25, 1.0));
  EXPECT_NEAR(palm, alpha(0.25, 1.0), 1e-6);
}

TEST_F(LoadCapacity, RankingByCapacityThenRobustScore) {
  std::vector<Grasp> gs(3, pinch());
  for (size_t i = 0; i < gs.size(); ++i) gs[i].frame_index = i;
  gs[0].holding.load_capacity = 1.0;
  gs[1].holding.load_capacity = 2.0;
  gs[2].holding.load_capacity = 1.0;
  gs[2].holding.epsilon_fine = 0.5;  // a better robust score breaks the tie
  gs[2].curvature_quality = 1.0;
  rankGraspsHolding(gs);
  EXPECT_EQ(gs[0].frame_index, 1u);
  EXPECT_EQ(gs[1].frame_index, 2u);
  EXPECT_EQ(gs[2].frame_index, 0u);
  EXPECT_EQ(gs[2].rank, 3);
}

TEST(LoadCapacityPrismatic, AGrippersFingersAreBoundByTheForceLimitNotTheTorqueLimit) {
  // the same pinch by a parallel gripper: each finger a prismatic joint along x (the tip sphere
  // slides to the face). A finger pushes at most F (max_force); across the pinch friction needs no
  // joint force (the axis is normal to it). So alpha = min(1, 2 mu) F / (m g), whatever max_torque
  const fs::path dir = test::scratchDir("load_capacity_gripper");
  std::ofstream(dir / "pinch.urdf") << R"(<robot name="pinch">
  <link name="palm"><collision><origin xyz="0 0 -0.01"/><geometry><box size="0.12 0.04 0.02"/></geometry></collision></link>
  <link name="left_tip"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <link name="right_tip"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="left" type="prismatic"><parent link="palm"/><child link="left_tip"/>
    <origin xyz="-0.03 0 0.1"/><axis xyz="1 0 0"/><limit lower="-0.02" upper="0.02" effort="10" velocity="1"/></joint>
  <joint name="right" type="prismatic"><parent link="palm"/><child link="right_tip"/>
    <origin xyz="0.03 0 0.1"/><axis xyz="-1 0 0"/><limit lower="-0.02" upper="0.02" effort="10" velocity="1"/></joint>
</robot>
)";
  std::ofstream(dir / "hand.yaml") << R"(name: pinch
urdf: pinch.urdf
palm_link: palm
fingers:
  - {name: left, tip_link: left_tip, tip_offset: [0, 0, 0], tip_radius: 0.01}
  - {name: right, tip_link: right_tip, tip_offset: [0, 0, 0], tip_radius: 0.01}
)";
  const auto hand = loadHand((dir / "hand.yaml").string());
  const auto object = buildObjectModel(makeBox(Vec3(0.04, 0.04, 0.04)), "box", ObjectModelOptions{});
  Grasp g;
  g.X_OP = Pose::Identity();
  g.X_OP.translation() = Vec3(0, 0, -0.1);
  g.joints = {{"left", 0.0}, {"right", 0.0}};
  g.fingers = {FingerContact{"left", true, ContactStatus::Contact, Vec3(-0.02, 0, 0), Vec3(-1, 0, 0), 0, 1.0, ""},
               FingerContact{"right", true, ContactStatus::Contact, Vec3(0.02, 0, 0), Vec3(1, 0, 0), 0, 1.0, ""}};
  g.contact_count = 2;
  LoadCapacityOptions o;
  o.friction = 0.25;
  o.mass = 0.2;
  o.acceleration = 9.81;
  o.max_torque = 1.0;
  o.max_force = 2.0;
  const double mg = 0.2 * 9.81;
  EXPECT_NEAR(loadCapacity(*hand, *object, g, o), 0.5 * 2.0 / mg, 1e-6);  // 0.51: friction binds
  o.max_torque = 100.0;
  EXPECT_NEAR(loadCapacity(*hand, *object, g, o), 0.5 * 2.0 / mg, 1e-6) << "the torque limit moved a gripper's capacity";
  o.max_force = 20.0;
  EXPECT_NEAR(loadCapacity(*hand, *object, g, o), 0.5 * 20.0 / mg, 1e-6);
}
