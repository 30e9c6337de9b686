// List format /3 (issue 22): the grasps' motions (pre-grasp, squeeze, approach, retreat) written,
// read back to the bit, checked by the reader (file, line, fix) and put in the CSV; /2 lists read
// with no motion.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../test_temp.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/digest.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/io/grasp_list.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

// two grasps of two joints; the first with a motion, the second without unless both
GraspList motionList(bool both = true) {
  GraspList l;
  l.header.program_version = "0.1.0";
  l.header.hand_name = "h";
  l.header.hand_yaml = "/h/hand.yaml";
  l.header.object_mesh = "/o/mug.obj";
  for (int i = 0; i < 2; ++i) {
    Grasp g;
    g.rank = i + 1;
    g.frame_index = 7 + i;
    g.X_OP.linear() = Eigen::AngleAxisd(0.4 + i, Vec3(1, -2, 3).normalized()).toRotationMatrix();
    g.X_OP.translation() = Vec3(0.1, 0.2, -1.0 / 3.0);
    g.contact_count = 1;
    g.joints = {{"j_b", 0.5}, {"j_a", -1.0 / 7.0}};  // not in name order: the order is the list's
    FingerContact c;
    c.finger = "thumb";
    c.status = ContactStatus::Contact;
    c.in_contact = true;
    c.n_O = Vec3(0, 0, 1);
    c.triangle = 3;
    g.fingers.push_back(c);
    if (i == 0 || both) {
      GraspMotion& m = g.motion;
      m.planned = true;
      m.pregrasp = {{"j_b", 0.1 / 3.0}, {"j_a", 0.0}};
      m.squeeze = {{"j_b", 0.55 + i}, {"j_a", -0.2}};
      m.approach_O = Vec3(1, 2, -2 + 0.1 * i).normalized();
      m.approach_distance = 0.05;
      m.pregrasp_backoff = 0.01 / 3.0;
      m.close_O = Vec3(0, 0.6, -0.8);  // lifted: not along the approach
      m.retreat_O = -m.approach_O;
      m.retreat_distance = 0.1;
    }
    l.grasps.push_back(g);
  }
  return l;
}

void expectSameMotion(const GraspMotion& a, const GraspMotion& b) {
  EXPECT_EQ(a.planned, b.planned);
  EXPECT_EQ(a.pregrasp, b.pregrasp);
  EXPECT_EQ(a.squeeze, b.squeeze);
  EXPECT_EQ(a.approach_O, b.approach_O);  // exact: 17 digits read back the very doubles
  EXPECT_EQ(a.approach_distance, b.approach_distance);
  EXPECT_EQ(a.pregrasp_backoff, b.pregrasp_backoff);
  EXPECT_EQ(a.close_O, b.close_O);
  EXPECT_EQ(a.retreat_O, b.retreat_O);
  EXPECT_EQ(a.retreat_distance, b.retreat_distance);
}

// a two-grasp list's text sealed again after an edit
std::string sealed(std::string text) {
  text = text.substr(0, text.rfind("\ncheck: {grasps: ") + 1);
  return text + "check: {grasps: 2, digest: \"" + hex16(fnv1a64(text)) + "\"}\n";
}

// the reader's message for text (sealed again after an edit), "" when read
std::string readMessage(const fs::path& p, const std::string& text) {
  writeFileAtomic(p, sealed(text));
  try {
    readGraspList(p.string());
    return "";
  } catch (const Error& e) {
    return e.what();
  }
}

void replaceOnce(std::string& s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

}  // namespace

TEST(GraspMotionList, YamlRoundTripIsExactAndWrittenAsFormat4) {
  const fs::path dir = graspgen::test::scratchDir("motion_yaml");
  const GraspList a = motionList(false);
  const std::string text = graspListYaml(a);
  EXPECT_EQ(text.find("format: \"graspgen-grasp-list/4\"\n"), text.find("format:"));
  // after the grasp's /2 keys; only for the grasp with a motion
  EXPECT_LT(text.find("    fingers:\n"), text.find("    motion:\n"));
  EXPECT_EQ(text.find("    motion:\n", text.find("    motion:\n") + 1), std::string::npos);
  EXPECT_NE(text.find("      pregrasp: {j_b: 0.03333333333333333, j_a: 0}\n"), std::string::npos) << text;
  EXPECT_NE(text.find("      approach: {direction: ["), std::string::npos);
  EXPECT_NE(text.find(", backoff: 0.0033333333333333335, close_direction: [0, 0.6, -0.8]}\n"), std::string::npos) << text;
  writeFileAtomic(dir / "m.yaml", text);
  const GraspList b = readGraspList((dir / "m.yaml").string());
  ASSERT_EQ(b.grasps.size(), 2u);
  expectSameMotion(b.grasps[0].motion, a.grasps[0].motion);
  EXPECT_FALSE(b.grasps[1].motion.planned);
  EXPECT_TRUE(b.grasps[1].motion.pregrasp.empty());
  EXPECT_EQ(graspListYaml(b), text);
  fs::remove_all(dir);
}

TEST(GraspMotionList, ReadsFormat2WithoutMotionFormat3ClosingAlongTheApproachAndRefusesOtherMajors) {
  const fs::path dir = graspgen::test::scratchDir("motion_versions");
  GraspList v2 = motionList();
  for (Grasp& g : v2.grasps) g.motion = GraspMotion();
  v2.header.format = "graspgen-grasp-list/2";  // as graspgen 0.1 wrote it
  writeFileAtomic(dir / "v2.yaml", graspListYaml(v2));
  const GraspList b = readGraspList((dir / "v2.yaml").string());
  ASSERT_EQ(b.grasps.size(), 2u);
  for (const Grasp& g : b.grasps) EXPECT_FALSE(g.motion.planned);
  EXPECT_EQ(b.header.format, "graspgen-grasp-list/4");  // written again as /4
  for (const char* ok : {"graspgen-grasp-list/4.1", "graspgen-grasp-list/2.1"}) {
    GraspList a = motionList();
    a.header.format = ok;
    EXPECT_EQ(readMessage(dir / "ok.yaml", graspListYaml(a)), "") << ok;
  }
  // a /3 list has no close direction: it closes along its approach
  std::string v3 = graspListYaml(motionList());
  replaceOnce(v3, "format: \"graspgen-grasp-list/4\"", "format: \"graspgen-grasp-list/3.2\"");
  replaceOnce(v3, ", close_direction: [0, 0.6, -0.8]", "");
  writeFileAtomic(dir / "v3.yaml", sealed(v3));
  const GraspList c = readGraspList((dir / "v3.yaml").string());
  ASSERT_TRUE(c.grasps[0].motion.planned);
  EXPECT_EQ(c.grasps[0].motion.close_O, c.grasps[0].motion.approach_O);
  EXPECT_NE(readMessage(dir / "v4_without.yaml", v3.replace(v3.find("list/3.2"), 8, "list/4")).find("motion.approach.close_direction"),
            std::string::npos);
  GraspList v5 = motionList();
  v5.header.format = "graspgen-grasp-list/5";
  const std::string m = readMessage(dir / "v5.yaml", graspListYaml(v5));
  EXPECT_NE(m.find("format major version 5"), std::string::npos) << m;
  EXPECT_NE(m.find("reads major versions 2 to 4 only"), std::string::npos) << m;
  fs::remove_all(dir);
}

TEST(GraspMotionList, BadMotionsAreRefusedNamingFileLineAndFix) {
  const fs::path dir = graspgen::test::scratchDir("motion_bad");
  const fs::path p = dir / "bad.yaml";
  const std::string good = graspListYaml(motionList());
  ASSERT_EQ(readMessage(p, good), "");
  const std::string approach = good.substr(good.find("      approach: {direction: ["), good.find("\n", good.find("      approach: {")) - good.find("      approach: {"));
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"distance: 0.05,", "distance: -0.001,", "expected motion.approach.distance >= 0"},
      {"backoff: 0.0033333333333333335", "backoff: -1e-9", "expected motion.approach.backoff >= 0"},
      {"distance: 0.1}", "distance: .nan}", "expected motion.retreat.distance >= 0"},
      {approach, "      approach: {direction: [1, 0, 1e-2], distance: 0.05, backoff: 0, close_direction: [0, 0, 1]}", "expected a unit motion.approach.direction"},
      {"close_direction: [0, 0.6, -0.8]", "close_direction: [0, 0.6, -0.9]", "expected a unit motion.approach.close_direction"},
      {"retreat: {direction: [-0.3333333333333333,", "retreat: {direction: [-0.3334333333333333,", "expected a unit motion.retreat.direction"},
      {"pregrasp: {j_b: 0.03333333333333333, j_a: 0}", "pregrasp: {j_a: 0, j_b: 0.03333333333333333}", "motion.pregrasp names joint 'j_a' where joints has 'j_b'"},
      {"squeeze: {j_b: 0.55, j_a: -0.2}", "squeeze: {j_b: 0.55}", "motion.squeeze has 1 joints, the grasp's joints 2"},
      {"squeeze: {j_b: 0.55", "squeeze: {j_b: .inf", "expected a finite motion.squeeze value of joint 'j_b'"},
      {"      retreat: {", "      retreat_: {", "expected 'motion.retreat', got none"},
      {"      squeeze: {j_b: 0.55, j_a: -0.2}", "      squeeze: [1, 2]", "expected 'motion.squeeze' as a map"},
      {"distance: 0.1}", "distance: far}", "expected 'motion.retreat.distance' as a number, got far"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    replaceOnce(text, c.from, c.to);
    const std::string m = readMessage(p, text);
    EXPECT_NE(m.find(c.message), std::string::npos) << c.to << ": " << m;
    EXPECT_NE(m.find(p.string()), std::string::npos) << m;
    EXPECT_NE(m.find("line "), std::string::npos) << m;
    EXPECT_NE(m.find("regenerate the list with graspgen"), std::string::npos) << m;
  }
  // within 1e-6 of unit: read (a planner's rounding)
  std::string text = good;
  replaceOnce(text, approach, "      approach: {direction: [0, 0, 1.0000005], distance: 0, backoff: 0, close_direction: [0, 0, 1]}");
  EXPECT_EQ(readMessage(p, text), "");
  fs::remove_all(dir);
}

TEST(GraspMotionList, ValueProblemChecksTheStructAsMergeDoes) {
  Grasp g = motionList().grasps[0];
  EXPECT_EQ(graspValueProblem(g), "");
  g.motion.retreat_O = Vec3(0, 0, 1.1);
  EXPECT_NE(graspValueProblem(g).find("unit motion.retreat.direction"), std::string::npos);
  g.motion.planned = false;  // an unplanned motion is not written, so not checked
  EXPECT_EQ(graspValueProblem(g), "");
}

TEST(GraspMotionList, CsvHasTheMotionColumnsLastAndEmptyCellsWithoutAMotion) {
  GraspList none = motionList();
  for (Grasp& g : none.grasps) g.motion = GraspMotion();
  const std::string plain = graspListCsv(none);
  EXPECT_EQ(plain.find("approach_x"), std::string::npos);  // lists without motions keep their columns
  const std::string csv = graspListCsv(motionList(false));
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header, plain.substr(0, plain.find('\n')) +
                        ",approach_x,approach_y,approach_z,approach_distance,pregrasp_backoff,close_x,close_y,close_z,retreat_x,retreat_y,"
                        "retreat_z,retreat_distance,"
                        "pregrasp_j_b,pregrasp_j_a,squeeze_j_b,squeeze_j_a");
  const std::string row1 = csv.substr(header.size() + 1, csv.find('\n', header.size() + 1) - header.size() - 1);
  EXPECT_NE(row1.find(",0.05,0.0033333333333333335,0,0.6,-0.8,"), std::string::npos) << row1;
  EXPECT_EQ(row1.substr(row1.size() - std::string(",0.03333333333333333,0,0.55,-0.2").size()),
            ",0.03333333333333333,0,0.55,-0.2");
  const std::string row2 = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_EQ(row2.substr(row2.size() - 17), std::string(16, ',') + "\n");  // 12 + 2 x 2 empty cells
  EXPECT_EQ(std::count(row1.begin(), row1.end(), ','), std::count(header.begin(), header.end(), ','));
  EXPECT_EQ(std::count(row2.begin(), row2.end(), ','), std::count(header.begin(), header.end(), ','));
}
