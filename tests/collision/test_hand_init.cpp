// hand-init's fingertip spheres on public-description shapes (scripts/real_hands): a tip link
// that is a sphere (the Allegro's 12 mm tips) is that sphere, and a tip whose geometry lies off
// the line through the link origin (the LEAP's fingertip mesh, 15 mm off it) gets a sphere as
// wide as the geometry, not as wide as its distance from that line. The sphere must hold the
// tip's end: the planner counts a tip-link contact outside the sphere as a collision.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "../test_temp.hpp"
#include "graspgen/collision/hand_init.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

// palm + two one-joint fingers; TIP_A / TIP_B are the tip links' collision elements
std::string initYaml(const std::string& tip_a, const std::string& tip_b) {
  const fs::path dir = test::scratchDir("hand_init");
  std::ofstream u(dir / "two.urdf");
  u << "<robot name=\"two\">\n<link name=\"palm\"><collision><geometry><box size=\"0.08 0.08 0.02\"/></geometry></collision></link>\n"
    << "<link name=\"a\">" << tip_a << "</link>\n<link name=\"b\">" << tip_b << "</link>\n";
  for (const char* side : {"a", "b"})
    u << "<joint name=\"j" << side << "\" type=\"revolute\"><parent link=\"palm\"/><child link=\"" << side << "\"/>"
      << "<origin xyz=\"" << (side[0] == 'a' ? 0.03 : -0.03) << " 0 0.05\"/><axis xyz=\"0 1 0\"/>"
      << "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  u << "</robot>\n";
  u.close();
  HandInitRequest r;
  r.urdf_path = (dir / "two.urdf").string();
  r.palm_link = "palm";
  r.out_path = (dir / "hand.yaml").string();
  r.self_collision_samples = 4;
  return handInitYaml(r);
}

struct Tip {
  double x, y, z, r;
};

Tip tipOf(const std::string& yaml, const std::string& link) {
  const std::regex line("tip_link: " + link + ", tip_offset: \\[([^,]+), ([^,]+), ([^\\]]+)\\], tip_radius: ([^}]+)\\}");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(yaml, m, line)) << yaml;
  if (m.empty()) return {0, 0, 0, 0};
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4])};
}

}  // namespace

TEST(HandInit, TipLinkWithASphereShapeGetsThatSphere) {
  // Allegro: a 12 mm sphere at the tip link's origin (and here a box behind it)
  const std::string y = initYaml(
      "<collision><origin xyz=\"0 0 0.01\"/><geometry><sphere radius=\"0.012\"/></geometry></collision>"
      "<collision><origin xyz=\"0 0 -0.01\"/><geometry><box size=\"0.02 0.02 0.02\"/></geometry></collision>",
      "<collision><geometry><sphere radius=\"0.012\"/></geometry></collision>");
  const Tip a = tipOf(y, "a"), b = tipOf(y, "b");
  EXPECT_NEAR(a.r, 0.012, 1e-6);
  EXPECT_NEAR(a.x, 0, 1e-6);
  EXPECT_NEAR(a.y, 0, 1e-6);
  EXPECT_NEAR(a.z, 0.01, 1e-6);
  EXPECT_NEAR(b.r, 0.012, 1e-6);
  EXPECT_NEAR(b.z, 0, 1e-6);
}

TEST(HandInit, TipSphereOfGeometryOffTheLinkAxisIsAsWideAsTheGeometry) {
  // a 20 x 16 mm fingertip, 40 mm long along z, whose axis is 15 mm off the link origin in x
  const std::string box = "<collision><origin xyz=\"0.015 0 0.02\"/><geometry><box size=\"0.02 0.016 0.04\"/></geometry></collision>";
  const std::string y = initYaml(box, box);
  const Tip a = tipOf(y, "a");
  // the sphere holds the end's cross-section (half the larger side at least, half its diagonal at
  // most), sits on the geometry's axis and reaches its end
  EXPECT_GE(a.r, 0.010 - 1e-6);
  EXPECT_LE(a.r, 0.0129);
  EXPECT_NEAR(a.x, 0.015, 1e-3);
  EXPECT_NEAR(a.y, 0, 1e-3);
  EXPECT_NEAR(a.z + a.r, 0.04, 1.5e-3);
}

namespace {

// the hand.yaml hand-init writes for a URDF given as its body (links and joints)
std::string initYamlOf(const std::string& name, const std::string& body) {
  const fs::path dir = test::scratchDir("hand_init_" + name);
  std::ofstream(dir / (name + ".urdf")) << "<robot name=\"" << name << "\">\n" << body << "</robot>\n";
  HandInitRequest r;
  r.urdf_path = (dir / (name + ".urdf")).string();
  r.palm_link = "palm";
  r.out_path = (dir / "hand.yaml").string();
  r.self_collision_samples = 8;
  return handInitYaml(r);
}

std::string boxLink(const std::string& name, const std::string& size, double z) {
  return "<link name=\"" + name + "\"><collision><origin xyz=\"0 0 " + std::to_string(z) + "\"/><geometry><box size=\"" + size +
         "\"/></geometry></collision></link>\n";
}

std::string joint(const std::string& name, const std::string& parent, const std::string& child, const std::string& xyz,
                  const std::string& rpy, const std::string& axis, double lo, double hi, const std::string& mimic = "") {
  return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz +
         "\" rpy=\"" + rpy + "\"/><axis xyz=\"" + axis + "\"/><limit lower=\"" + std::to_string(lo) + "\" upper=\"" + std::to_string(hi) +
         "\" effort=\"1\" velocity=\"1\"/>" + mimic + "</joint>\n";
}

double restOf(const std::string& yaml, const std::string& joint_name) {
  std::smatch m;
  const std::regex line("\\n  " + joint_name + ": ([-0-9.e]+)");
  EXPECT_TRUE(std::regex_search(yaml, m, line)) << joint_name << " not in the rest of\n" << yaml;
  return m.empty() ? 1e9 : std::stod(m[1]);
}

}  // namespace

TEST(HandInit, GripperLinkageBarsAreNotFingersAndTheRestIsOpen) {
  // a Robotiq-like four-bar: each side an outer knuckle (the actuated joint, tilted outward at 0)
  // carrying a pad through a mimic -1 joint, and a bar beside it that a URDF must end as a branch
  // of its own. Closing swings the pads inward AND forward, so the closed pads are farther from
  // the palm origin than the open ones: "the limit farthest from the palm origin" closed them.
  const std::string mimic = "<mimic joint=\"finger_joint\"/>", back = "<mimic joint=\"finger_joint\" multiplier=\"-1\"/>";
  std::string b = boxLink("palm", "0.08 0.1 0.02", -0.01);
  for (const char* l : {"lo", "ro"}) b += boxLink(l, "0.006 0.006 0.05", 0.025);
  for (const char* l : {"lp", "rp"}) b += boxLink(l, "0.02 0.008 0.03", 0.015);
  for (const char* l : {"lb", "rb"}) b += boxLink(l, "0.006 0.006 0.03", 0.015);
  b += joint("finger_joint", "palm", "lo", "0 -0.03 0.05", "0.4 0 0", "-1 0 0", 0, 0.7);
  b += joint("l_inner", "lo", "lp", "0 0 0.05", "-0.4 0 0", "-1 0 0", -0.7, 0, back);
  b += joint("l_bar", "palm", "lb", "0 -0.015 0.05", "0.4 0 0", "-1 0 0", 0, 0.7, mimic);
  b += joint("r_outer", "palm", "ro", "0 0.03 0.05", "-0.4 0 0", "1 0 0", 0, 0.7, mimic);
  b += joint("r_inner", "ro", "rp", "0 0 0.05", "0.4 0 0", "1 0 0", -0.7, 0, back);
  b += joint("r_bar", "palm", "rb", "0 0.015 0.05", "-0.4 0 0", "1 0 0", 0, 0.7, mimic);
  const std::string y = initYamlOf("gripper", b);
  EXPECT_NE(y.find("tip_link: lp,"), std::string::npos) << y;
  EXPECT_NE(y.find("tip_link: rp,"), std::string::npos) << y;
  EXPECT_EQ(y.find("tip_link: lb,"), std::string::npos) << y;
  EXPECT_EQ(y.find("tip_link: rb,"), std::string::npos) << y;
  EXPECT_NEAR(restOf(y, "finger_joint"), 0.0, 1e-9);
}

TEST(HandInit, OpenRestIsStretchedWhenACurlSwingsTheTipAwayFromThePalmOrigin) {
  // two fingers in front of the palm origin (LEAP-like) curling toward the front: at the flexion's
  // upper limit the tip is farther from the palm origin than stretched, yet the hand is closed
  std::string b = boxLink("palm", "0.1 0.02 0.02", -0.01);
  for (const char* l : {"a", "c"}) b += boxLink(l, "0.012 0.012 0.06", 0.03);
  b += joint("ja", "palm", "a", "0.03 -0.03 0", "0 0 0", "1 0 0", -0.3, 2.2);
  b += joint("jc", "palm", "c", "-0.03 -0.03 0", "0 0 0", "1 0 0", -0.3, 2.2);
  const std::string y = initYamlOf("curl", b);
  EXPECT_NEAR(restOf(y, "ja"), 0.0, 1e-9);
  EXPECT_NEAR(restOf(y, "jc"), 0.0, 1e-9);
}
