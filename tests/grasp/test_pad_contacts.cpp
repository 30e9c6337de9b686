// contacts: pads (grasp/strategies/pad_contacts.hpp) on the shipped Franka hand: the closing axis read off
// its kinematics, a centred grasp of a box whose numbers follow from the URDF, the centring when
// the box is off the gripper's centre (mimic fingers) or each finger closing alone (independent
// fingers), and a whole run whose every grasp verify accepts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_stages.hpp"
#include "graspgen/grasp/grasp_planner.hpp"
#include "graspgen/grasp/grasp_verify.hpp"
#include "graspgen/grasp/strategies/pad_contacts.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/mesh_validation.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

// one frame through the planner's stages: true when it gives a grasp (st: the frame's counts)
bool planOne(const PlannerModel& pm, const Pose& X_OP, Grasp& g, PlannerStats& st) {
  PlannerData d = makePlannerData(pm);
  const FrameOutcome& o = planFrame(pm, d, 0, X_OP, g);
  st = o.counts;
  return o.grasp;
}

const std::string kFranka = std::string(GRASPGEN_SOURCE_DIR) + "/hands/franka_hand/hand.yaml";
// the URDF's numbers (hands/franka_hand/make_franka_hand_urdf.py): a pad's inner face lies 0.02 mm
// past the finger's joint value toward the other finger, its centre 103.65 mm above the flange
constexpr double kFaceInset = 0.00758 - 0.0152 / 2;  // -0.00002
constexpr double kPadHeight = 0.0584 + 0.04525;
constexpr double kBackoff = 1e-4;

struct Models {
  std::shared_ptr<const HandModel> hand;
  std::shared_ptr<const ObjectModel> object;
  std::shared_ptr<const HandWorkspace> workspace;
};

Models models(const TriangleMesh& mesh, const std::string& hand_yaml = kFranka) {
  Models m;
  m.hand = loadHand(hand_yaml);
  TriangleMesh copy = mesh;
  MeshReport report = validateAndRepair(copy, "test mesh");
  ObjectModelOptions oo;
  oo.sample_step = 0.00375;
  m.object = buildObjectModel(std::move(copy), std::move(report), oo);
  WorkspaceOptions wo;
  wo.cache_dir = graspgen::test::scratchDir("cache").string();
  m.workspace = buildHandWorkspace(*m.hand, wo);
  return m;
}

PlannerOptions padOptions(double torsion = 0.0025) {
  PlannerOptions o;
  o.contacts = ContactKind::Pads;
  o.min_contacts = 2;
  o.torsional_friction = torsion;
  o.sharp_edge_distance = 0.0027;
  return o;
}

// the grasp passes graspgen verify with the pads' stability parameters
void expectVerifies(const Models& m, const Grasp& g, const PlannerOptions& o) {
  VerifyOptions vo;
  vo.torsional_friction = o.torsional_friction;
  vo.min_contacts = 2;
  const GraspCheck c = verifyGrasp(*m.object, *m.hand, g, vo);
  EXPECT_TRUE(c.ok) << (c.problems.empty() ? "" : c.problems.front());
}


// the palm above a box centred at the origin, fingers pointing down (-z), closing along object x,
// the pads' centre at (x_offset, 0, 0)
Pose palmOverBox(double x_offset) {
  Mat3 R;
  R.col(0) = Vec3::UnitY();
  R.col(1) = Vec3::UnitX();  // palm y: the closing axis
  R.col(2) = -Vec3::UnitZ();
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = Vec3(x_offset, 0, kPadHeight);
  return X;
}

double joint(const Grasp& g, const std::string& name) {
  for (const auto& [n, v] : g.joints)
    if (n == name) return v;
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

// a 40 mm (x) box: the pads close on its x faces
const TriangleMesh& box40() {
  static const TriangleMesh b = makeBox(Vec3(0.04, 0.06, 0.06));
  return b;
}

}  // namespace

TEST(PadContacts, TheClosingAxisComesFromTheKinematics) {
  const auto hand = loadHand(kFranka);
  const PadModel m = makePadModel(*hand);
  ASSERT_EQ(m.closing.size(), 1u);  // one actuated joint closes both (the right finger mimics it)
  EXPECT_EQ(m.q_open[0], 0.04);
  EXPECT_EQ(m.q_closed[0], 0.0);
  // left finger (planning order 0) at +y, right at -y: the axis runs left -> right
  EXPECT_NEAR((m.axis.axis_P - Vec3(0, -1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.axis.approach_P - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.axis.centre_P - Vec3(0, 0, kPadHeight)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.axis.opening, 2 * (0.04 + 0.00758), 1e-12);
}

TEST(PadContacts, HandsThatAreNotTwoClosingPadsAreRefusedNamingTheHandFile) {
  // the SAH has four fingers
  try {
    makePadModel(*loadHand(std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml"));
    ADD_FAILURE() << "the SAH is no gripper";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("exactly two fingers"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sah/hand.yaml"), std::string::npos) << e.what();
  }
  // the Franka with its joint's default rest (0: closed) would open when it closes
  const fs::path dir = test::scratchDir("pads_closed_rest");
  fs::copy_file(fs::path(kFranka).parent_path() / "franka_hand.urdf", dir / "franka_hand.urdf", fs::copy_options::overwrite_existing);
  std::ifstream in(kFranka);
  std::stringstream text;
  text << in.rdbuf();
  std::ofstream(dir / "hand.yaml") << std::regex_replace(text.str(), std::regex("panda_finger_joint1: 0.04"), "panda_finger_joint1: 0.0");
  try {
    makePadModel(*loadHand((dir / "hand.yaml").string()));
    ADD_FAILURE() << "a closed rest must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("open 'rest'"), std::string::npos) << e.what();
  }
}

TEST(PadContacts, ACentredBoxIsHeldByBothPadsOnItsFaces) {
  const Models m = models(box40());
  const PlannerOptions o = padOptions();
  const PlannerModel pm = makePlannerModel(*m.object, *m.hand, *m.workspace, o);
  Grasp g;
  PlannerStats st;
  ASSERT_TRUE(planOne(pm, palmOverBox(0.0), g, st)) << "too few " << st.too_few_contacts << ", not fc " << st.not_force_closure;
  EXPECT_EQ(st.closing_sweeps, 1u) << "centred: both pads touch in the same sweep";
  EXPECT_EQ(g.contact_count, 2);
  // the pads' faces on the box faces x = +-0.02, backed off 0.1 mm
  EXPECT_NEAR(joint(g, "panda_finger_joint1"), 0.02 - kFaceInset + kBackoff, 2e-6);
  EXPECT_EQ(joint(g, "panda_finger_joint2"), joint(g, "panda_finger_joint1"));
  EXPECT_NEAR((g.X_OP.translation() - palmOverBox(0.0).translation()).norm(), 0.0, 1e-12) << "the palm stays";
  ASSERT_EQ(g.fingers.size(), 2u);
  for (const FingerContact& fc : g.fingers) {
    EXPECT_TRUE(fc.in_contact) << fc.finger;
    const double side = fc.finger == "left" ? 1.0 : -1.0;  // palm +y (left) is object +x
    EXPECT_NEAR(fc.p_O.x(), side * 0.02, 1e-9) << fc.finger;
    EXPECT_LE(std::abs(fc.p_O.y()), 0.0175 / 2) << fc.finger << ": within the pad";
    EXPECT_LE(std::abs(fc.p_O.z()), 0.0185 / 2) << fc.finger << ": within the pad";
    EXPECT_NEAR((fc.n_O - side * Vec3::UnitX()).norm(), 0.0, 1e-9) << fc.finger;
    EXPECT_EQ(fc.link, fc.finger == "left" ? "panda_leftfinger" : "panda_rightfinger");
  }
  expectVerifies(m, g, o);
  // point contacts: the same two pads are no force closure (no moment about their common normal)
  const PlannerOptions point = padOptions(0.0);
  const PlannerModel pm0 = makePlannerModel(*m.object, *m.hand, *m.workspace, point);
  PlannerStats st0;
  EXPECT_FALSE(planOne(pm0, palmOverBox(0.0), g, st0));
  EXPECT_EQ(st0.with_min_contacts, 1u);
  EXPECT_EQ(st0.not_force_closure, 1u);
}

TEST(PadContacts, ATipSphereThatHoldsThePadTouchesWithThePadFace) {
  // hand-init fits a sphere that holds a mesh fingertip (the public Franka hand: 11.6 mm round a
  // pad whose face is 8.6 mm ahead of the centre): the pad's face touches, not the sphere's front
  // (with the sphere as the face every contact was refused: 0 grasps on every object)
  const fs::path dir = graspgen::test::scratchDir("pad_fat_tip");
  fs::copy_file(fs::path(kFranka).parent_path() / "franka_hand.urdf", dir / "franka_hand.urdf", fs::copy_options::overwrite_existing);
  std::stringstream text;
  text << std::ifstream(kFranka).rdbuf();
  const std::string fat = std::regex_replace(text.str(), std::regex("tip_radius: 0.0075"), "tip_radius: 0.0115");
  ASSERT_NE(fat, text.str());
  std::ofstream(dir / "hand.yaml") << fat;
  const Models m = models(box40(), (dir / "hand.yaml").string());
  const PlannerOptions o = padOptions();
  const PlannerModel pm = makePlannerModel(*m.object, *m.hand, *m.workspace, o);
  EXPECT_NEAR(pm.pads->face_depth[0], 0.0152 / 2, 1e-9)
      << "the face lies half the pad's thickness ahead of its centre";
  Grasp g;
  PlannerStats st;
  ASSERT_TRUE(planOne(pm, palmOverBox(0.0), g, st)) << "too few " << st.too_few_contacts << ", collisions " << st.finger_object_collisions;
  EXPECT_NEAR(joint(g, "panda_finger_joint1"), 0.02 - kFaceInset + kBackoff, 2e-6) << "the pads' faces on the box faces";
  expectVerifies(m, g, o);
}

TEST(PadContacts, AFourBarsPadsTouchWithTheFaceTowardEachOther) {
  // a Robotiq-like four-bar: each pad rides on an outer bar tilted outward at the open rest and
  // stays upright (a mimic -1 joint), so it moves forward as well as inward (23 deg off its face's
  // normal at rest). Its face is the side toward the other pad: measured along the closing motion
  // the 40 mm long pad seemed 11.5 mm deep where it is 4, and every contact was refused.
  const fs::path dir = graspgen::test::scratchDir("pad_four_bar");
  auto box = [](const std::string& name, const std::string& size, double z) {
    return "<link name=\"" + name + "\"><collision><origin xyz=\"0 0 " + std::to_string(z) + "\"/><geometry><box size=\"" + size +
           "\"/></geometry></collision></link>\n";
  };
  auto joint = [](const std::string& name, const std::string& parent, const std::string& child, const std::string& xyz, double roll,
                  const std::string& axis, double lo, double hi, const std::string& mimic) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child + "\"/><origin xyz=\"" +
           xyz + "\" rpy=\"" + std::to_string(roll) + " 0 0\"/><axis xyz=\"" + axis + "\"/><limit lower=\"" + std::to_string(lo) +
           "\" upper=\"" + std::to_string(hi) + "\" effort=\"10\" velocity=\"1\"/>" + mimic + "</joint>\n";
  };
  const std::string same = "<mimic joint=\"finger_joint\"/>", back = "<mimic joint=\"finger_joint\" multiplier=\"-1\"/>";
  std::ofstream(dir / "four_bar.urdf") << "<robot name=\"four_bar\">\n" << box("palm", "0.06 0.12 0.02", -0.01)
      << box("lo", "0.006 0.006 0.05", 0.025) << box("ro", "0.006 0.006 0.05", 0.025) << box("lp", "0.02 0.008 0.04", 0.02)
      << box("rp", "0.02 0.008 0.04", 0.02) << joint("finger_joint", "palm", "lo", "0 -0.03 0.05", 0.4, "-1 0 0", 0, 0.7, "")
      << joint("l_inner", "lo", "lp", "0 0 0.05", -0.4, "-1 0 0", -0.7, 0, back)
      << joint("r_outer", "palm", "ro", "0 0.03 0.05", -0.4, "1 0 0", 0, 0.7, same)
      << joint("r_inner", "ro", "rp", "0 0 0.05", 0.4, "1 0 0", -0.7, 0, back) << "</robot>\n";
  std::ofstream(dir / "hand.yaml") << "name: four_bar\nurdf: four_bar.urdf\npalm_link: palm\nrest:\n  finger_joint: 0\nfingers:\n"
                                   << "  - {name: left, tip_link: lp, tip_offset: [0, 0, 0.02], tip_radius: 0.012}\n"
                                   << "  - {name: right, tip_link: rp, tip_offset: [0, 0, 0.02], tip_radius: 0.012}\n";
  const Models m = models(box40(), (dir / "hand.yaml").string());
  const PlannerOptions o = padOptions();
  const PlannerModel pm = makePlannerModel(*m.object, *m.hand, *m.workspace, o);
  EXPECT_NEAR(pm.pads->face_depth[0], 0.004, 1e-9);
  EXPECT_NEAR(pm.pads->face_depth[1], 0.004, 1e-9);
  // the palm over the box, its y (the closing axis) along object x, the pads' midpoint at the box centre
  Pose X = palmOverBox(0.0);
  X.translation() = -(X.linear() * pm.pads->axis.centre_P);
  Grasp g;
  PlannerStats st;
  ASSERT_TRUE(planOne(pm, X, g, st)) << "too few " << st.too_few_contacts << ", collisions " << st.finger_object_collisions;
  for (const FingerContact& fc : g.fingers) EXPECT_NEAR(std::abs(fc.p_O.x()), 0.02, 1e-9) << fc.finger << ": on the box's x faces";
}

TEST(PadContacts, OffCentreTheMimicGripperCentresItselfOnTheBox) {
  // the box 5 mm nearer the left pad: it touches first (at 15 mm), then the palm follows it while
  // the shared joint closes the right pad, as a compliant gripper does: the palm ends centred
  const Models m = models(box40());
  const PlannerOptions o = padOptions();
  const PlannerModel pm = makePlannerModel(*m.object, *m.hand, *m.workspace, o);
  Grasp g;
  PlannerStats st;
  ASSERT_TRUE(planOne(pm, palmOverBox(0.005), g, st)) << "too few " << st.too_few_contacts << ", palm " << st.palm_collisions;
  EXPECT_EQ(st.closing_sweeps, 2u) << "the closing, then the centring";
  EXPECT_NEAR(g.X_OP.translation().x(), 0.0, 2e-4) << "the palm centred on the box";
  EXPECT_NEAR(g.X_OP.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(g.X_OP.translation().z(), kPadHeight, 1e-12);
  // both pads on their faces, within the backoff
  const double q = joint(g, "panda_finger_joint1");
  EXPECT_NEAR(q, 0.02 - kFaceInset + kBackoff, 2e-4);
  for (const FingerContact& fc : g.fingers) {
    EXPECT_TRUE(fc.in_contact) << fc.finger;
    EXPECT_NEAR(std::abs(fc.p_O.x()), 0.02, 1e-9) << fc.finger;
  }
  expectVerifies(m, g, o);
}

TEST(PadContacts, IndependentFingersEachCloseUntilTheirPadTouches) {
  // the same hand with the right finger on its own joint: no centring, each pad closes alone
  const fs::path dir = test::scratchDir("pads_independent");
  const fs::path src = fs::path(kFranka).parent_path();
  std::stringstream urdf, yaml;
  urdf << std::ifstream(src / "franka_hand.urdf").rdbuf();
  yaml << std::ifstream(kFranka).rdbuf();
  std::ofstream(dir / "franka_hand.urdf") << std::regex_replace(urdf.str(), std::regex("\\s*<mimic[^>]*/>"), "");
  std::ofstream(dir / "hand.yaml") << std::regex_replace(yaml.str(), std::regex("panda_finger_joint1: 0.04"),
                                                         "panda_finger_joint1: 0.04\n  panda_finger_joint2: 0.04");
  const Models m = models(box40(), (dir / "hand.yaml").string());
  ASSERT_EQ(m.hand->nq(), 2);
  const PlannerOptions o = padOptions();
  const PlannerModel pm = makePlannerModel(*m.object, *m.hand, *m.workspace, o);
  EXPECT_EQ(pm.pads->closing.size(), 2u);
  Grasp g;
  PlannerStats st;
  ASSERT_TRUE(planOne(pm, palmOverBox(0.005), g, st)) << "too few " << st.too_few_contacts;
  EXPECT_EQ(st.closing_sweeps, 2u) << "both close, then the right one alone";
  EXPECT_NEAR((g.X_OP.translation() - palmOverBox(0.005).translation()).norm(), 0.0, 1e-12) << "the palm stays";
  EXPECT_NEAR(joint(g, "panda_finger_joint1"), 0.015 - kFaceInset + kBackoff, 2e-6);
  EXPECT_NEAR(joint(g, "panda_finger_joint2"), 0.025 - kFaceInset + kBackoff, 2e-6);
  expectVerifies(m, g, o);
}

TEST(PadContacts, AWholeRunOnACylinderGivesGraspsThatVerifyAndAddUp) {
  const Models m = models(makeCylinder(0.025, 0.1, 48));
  PlannerOptions o = padOptions();
  o.surface.points = 40;
  o.surface.rolls = 4;
  PlannerOptions o2 = o;
  o2.threads = 2;
  const PlannerResult r = planGrasps(*m.object, *m.hand, *m.workspace, o);
  const PlannerResult r2 = planGrasps(*m.object, *m.hand, *m.workspace, o2);
  const PlannerStats& s = r.stats;
  EXPECT_EQ(s.frames, 160u);
  EXPECT_EQ(s.frames, s.palm_collisions + s.too_few_contacts + s.not_force_closure + s.force_closure);
  ASSERT_GT(r.grasps.size(), 20u) << "a 50 mm cylinder fits the 80 mm gripper from most sides";
  EXPECT_EQ(s.force_closure, r.grasps.size());
  for (int f = 0; f < 2; ++f) EXPECT_EQ(s.fingers[f].searched, s.fingers[f].contact + s.fingers[f].filtered + s.fingers[f].at_rest);
  GraspList a, b;
  a.grasps = r.grasps;
  b.grasps = r2.grasps;
  EXPECT_EQ(graspListYaml(a), graspListYaml(b)) << "1 and 2 threads";
  VerifyOptions vo;
  vo.torsional_friction = o.torsional_friction;
  vo.min_contacts = 2;
  for (const Grasp& g : r.grasps) {
    const GraspCheck c = verifyGrasp(*m.object, *m.hand, g, vo);
    EXPECT_TRUE(c.ok) << "grasp " << g.rank << ": " << (c.problems.empty() ? "" : c.problems.front());
    EXPECT_EQ(g.contact_count, 2);
    EXPECT_GT(g.epsilon, 0.0);
  }
}

TEST(PadContacts, GridFramesPutThePadsMidpointOnTheGrid) {
  // the paper's frames: the grasp centre the grid places is the pads' midpoint (not the workspace
  // spheres' centre, which for 1-D fingers says nothing); a 50 mm cylinder from every side
  const Models m = models(makeCylinder(0.025, 0.1, 48));
  PlannerOptions o = padOptions();
  o.frames = FrameKind::Grid;
  o.positions = 4;
  o.orientations = 72;
  const PlannerResult r = planGrasps(*m.object, *m.hand, *m.workspace, o);
  EXPECT_GT(r.grasps.size(), 10u);
  VerifyOptions vo;
  vo.torsional_friction = o.torsional_friction;
  vo.min_contacts = 2;
  for (const Grasp& g : r.grasps) {
    EXPECT_TRUE(verifyGrasp(*m.object, *m.hand, g, vo).ok) << "grasp " << g.rank;
    // the palm's pad midpoint went to a grid point: the frame's pose puts it there before the closing
    const Vec3 mid_O = r.frames->palmPose(g.frame_index) * Vec3(0, 0, kPadHeight);
    EXPECT_LT(Eigen::Vector2d(mid_O.x(), mid_O.y()).norm(), 0.025 + 0.04) << "near the cylinder";
  }
}
