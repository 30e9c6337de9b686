// verifyGrasp's joint checks against the URDF's own numbers, on the slide hand (tests/slide_hand.hpp):
// the left slide is limited to [0, 0.05] m, the right one mimics it (q_right = q_left). A joint
// past its limit or off its coupling by 0.1 mm, far beyond rounding, is a reported problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "../slide_hand.hpp"
#include "../test_temp.hpp"
#include "graspgen/grasp/grasp_verify.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;

namespace {

std::shared_ptr<const HandModel> slides() {
  return loadHand(graspgen::test::writeSlideHand(graspgen::test::scratchDir("verify_hand"), "slides", true));
}

// the problems verify reports for a grasp of the given joint values (no contacts)
std::vector<std::string> problems(const HandModel& hand, double left, double right) {
  static const auto object = [] {
    ObjectModelOptions o;
    o.collision_geometry = true;  // the checks after the joints' need it
    return buildObjectModel(makeBox(Vec3(0.04, 0.04, 0.04)), "box", o);
  }();
  Grasp g;
  g.X_OP = Pose::Identity();
  g.joints = {{"left", left}, {"right", right}};
  return verifyGrasp(*object, hand, g, VerifyOptions{}).problems;
}

bool has(const std::vector<std::string>& p, const std::string& s) { return std::find(p.begin(), p.end(), s) != p.end(); }

}  // namespace

TEST(GraspVerify, AJointPastItsLimitIsReported) {
  const auto hand = slides();
  ASSERT_EQ(hand->nq(), 1) << "precondition: the right slide mimics the left one";
  ASSERT_DOUBLE_EQ(hand->q_upper[0], 0.05);
  EXPECT_FALSE(has(problems(*hand, 0.05, 0.05), "joint left outside its limits"));
  EXPECT_TRUE(has(problems(*hand, 0.05 + 1e-4, 0.05 + 1e-4), "joint left outside its limits"));
  EXPECT_TRUE(has(problems(*hand, -1e-4, -1e-4), "joint left outside its limits"));
}

TEST(GraspVerify, AJointOffItsCouplingIsReported) {
  const auto hand = slides();
  EXPECT_FALSE(has(problems(*hand, 0.02, 0.02), "joint right breaks its coupling"));
  EXPECT_TRUE(has(problems(*hand, 0.02, 0.02 + 1e-4), "joint right breaks its coupling"));
}
