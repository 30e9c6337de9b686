// loadHand on bad input: every error names the file and the element (YAML line, URDF element).
#include <gtest/gtest.h>

#include <filesystem>

#include "../test_temp.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/hand/hand_model.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {
const fs::path kSahDir = fs::path(GRASPGEN_SOURCE_DIR) / "hands/sah";

// a copy of the SAH with hand.yaml / sah.urdf text replaced; returns the hand.yaml path
std::string variant(const std::string& name, const std::string& yaml_from, const std::string& yaml_to,
                    const std::string& urdf_from = {}, const std::string& urdf_to = {},
                    const std::string& yaml_from2 = {}, const std::string& yaml_to2 = {}) {
  const fs::path d = fs::path(GRASPGEN_BINARY_DIR) / "test_tmp/hand_model" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  std::string y = readFile(kSahDir / "hand.yaml"), u = readFile(kSahDir / "sah.urdf");
  if (!yaml_from.empty()) {
    const size_t at = y.find(yaml_from);
    EXPECT_NE(at, std::string::npos) << yaml_from;
    y.replace(at, yaml_from.size(), yaml_to);
  }
  if (!yaml_from2.empty()) y.replace(y.find(yaml_from2), yaml_from2.size(), yaml_to2);
  if (!urdf_from.empty()) {
    const size_t at = u.find(urdf_from);
    EXPECT_NE(at, std::string::npos) << urdf_from;
    u.replace(at, urdf_from.size(), urdf_to);
  }
  writeFileAtomic(d / "hand.yaml", y);
  writeFileAtomic(d / "sah.urdf", u);
  return (d / "hand.yaml").string();
}

// loadHand must throw an Error whose text contains every piece
void expectError(const std::string& path, const std::vector<std::string>& pieces) {
  try {
    loadHand(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const Error& e) {
    for (const auto& p : pieces) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << "\n  missing: " << p;
  }
}
}  // namespace

TEST(LoadHand, ShippedHandsLoad) {
  EXPECT_NO_THROW(loadHand((kSahDir / "hand.yaml").string()));
  EXPECT_NO_THROW(loadHand(std::string(GRASPGEN_SOURCE_DIR) + "/hands/barrett/hand.yaml"));
}

TEST(LoadHand, YamlErrorsNameFileAndLine) {
  expectError(variant("unknown_key", "name: sah", "name: sah\ncolour: red"), {"hand.yaml", "line 5", "colour", "unknown key"});
  expectError(variant("unknown_finger_key", "    abduction_joint: fore_abduction", "    abduction_joint: fore_abduction\n    stiffness: 3"),
              {"hand.yaml", "fingers[1].stiffness", "unknown key"});
  expectError(variant("tip_link", "tip_link: ring_distal", "tip_link: ring_nail"), {"hand.yaml", "tip_link", "ring_nail", "not below the palm"});
  expectError(variant("palm", "palm_link: palm", "palm_link: wrist"), {"hand.yaml", "palm_link", "wrist"});
  expectError(variant("joint_above_palm", "palm_link: palm", "palm_link: fore_proximal"), {"hand.yaml", "thumb_opposition", "not below the palm"});
  expectError(variant("tip_above_palm", "fixed_joints:\n  thumb_opposition: 1.5707963267948966", "", "", "", "palm_link: palm", "palm_link: fore_base"),
              {"hand.yaml", "tip_link", "thumb_distal", "not below the palm link 'fore_base'"});
  expectError(variant("fixed_unknown", "thumb_opposition: 1.5707963267948966", "thumb_oppose: 1.5"), {"hand.yaml", "fixed_joints.thumb_oppose", "unknown joint"});
  expectError(variant("fixed_range", "thumb_opposition: 1.5707963267948966", "thumb_opposition: 2.5"), {"hand.yaml", "fixed_joints.thumb_opposition", "expected a value in"});
  expectError(variant("abduction", "abduction_joint: ring_abduction", "abduction_joint: fore_abduction"), {"hand.yaml", "abduction_joint", "fore_abduction"});
  expectError(variant("rest", "name: sah", "name: sah\nrest:\n  fore_distal: 0.2"), {"hand.yaml", "rest.fore_distal", "not an actuated joint"});
  expectError(variant("margin", "workspace_margin: 5%", "workspace_margin: lots"), {"hand.yaml", "workspace_margin", "lots"});
  expectError(variant("tip_offset", "tip_offset: [0, 0.0295, 0]", "tip_offset: [0, 0.0295]"), {"hand.yaml", "tip_offset", "[x, y, z]"});
  expectError(variant("no_urdf", "urdf: sah.urdf", "urdf: nothere.urdf"), {"hand.yaml", "nothere.urdf", "does not exist"});
  // a finger whose only moving joints are held fixed for planning
  expectError(variant("no_joint", "  thumb_opposition: 1.5707963267948966",
                      "  thumb_opposition: 1.5707963267948966\n  ring_abduction: 0\n  ring_proximal: 0\n  ring_middle: 0.1\n  ring_distal: 0.1"),
              {"hand.yaml", "ring", "no movable joint"});
}

TEST(LoadHand, UrdfErrorsNameFileAndElement) {
  // a revolute joint without <limit>
  expectError(variant("no_limit", "", "", "<limit lower=\"-0.2617993877991494\" upper=\"0.2617993877991494\" effort=\"2\" velocity=\"1\"/>", ""),
              {"sah.urdf", "joint 'thumb_abduction'", "<limit"});
  // a second parent for a link (a cycle)
  expectError(variant("two_parents", "", "", "<parent link=\"fore_base\"/><child link=\"fore_proximal\"/>",
                      "<parent link=\"fore_base\"/><child link=\"middle_proximal\"/>"),
              {"sah.urdf", "middle_proximal", "already has parent joint"});
  // malformed XML
  expectError(variant("xml", "", "", "</robot>", "</robt>"), {"sah.urdf", "line", "malformed XML"});
  // not XML at all
  expectError(variant("not_xml", "", "", "<?xml version=\"1.0\"?>", "hello"), {"sah.urdf", "line 1", "XML"});
  // a joint naming a link that does not exist
  expectError(variant("no_link", "", "", "<child link=\"ring_distal\"/>", "<child link=\"ring_tip\"/>"), {"sah.urdf", "ring_tip"});
}

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "graspgen/hand/finger_ik.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/mesh/primitives.hpp"

TEST(LoadHand, MeshCollisionGeometryWithScale) {
  // the palm box replaced by a mesh file of a unit cube scaled to the same sides, found via
  // package:// relative to the URDF; the mesh content enters the digest
  const std::string box = "<geometry><box size=\"0.03 0.11 0.11\"/></geometry>";
  const std::string mesh = "<geometry><mesh filename=\"package://sah/meshes/cube.obj\" scale=\"0.03 0.11 0.11\"/></geometry>";
  const std::string yaml = variant("mesh", "", "", box, mesh);
  const fs::path dir = fs::path(yaml).parent_path();
  fs::create_directories(dir / "meshes");
  saveMesh((dir / "meshes/cube.obj").string(), makeBox(Vec3(1, 1, 1)));
  const auto H = loadHand(yaml);
  const LinkShape& s = H->links[0].shapes.at(0);
  const auto* bvh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(s.geometry.get());
  ASSERT_NE(bvh, nullptr);
  EXPECT_EQ(bvh->num_tris, 12);
  const Aabb b = s.mesh.bounds();
  EXPECT_LT((b.size() - Vec3(0.03, 0.11, 0.11)).norm(), 1e-9);
  // a changed mesh file changes the digest
  const std::string d1 = H->digest;
  saveMesh((dir / "meshes/cube.obj").string(), makeBox(Vec3(1, 1, 0.9)));
  EXPECT_NE(loadHand(yaml)->digest, d1);
  // a missing mesh names the link
  fs::remove(dir / "meshes/cube.obj");
  expectError(yaml, {"sah.urdf", "link 'palm'", "cube.obj", "not found"});
}

TEST(LoadHand, OneMeshFileForSeveralShapes) {
  // both palm boxes become the same unit-cube file, each at its own scale: the file is loaded
  // once per URDF (urdf_reader.cpp), every shape keeps its own scale, and each use is listed
  const std::string box1 = "<geometry><box size=\"0.03 0.11 0.11\"/></geometry>";
  const std::string box2 = "<geometry><box size=\"0.016 0.11 0.0115\"/></geometry>";
  const auto mesh = [](const std::string& scale) {
    return "<geometry><mesh filename=\"meshes/cube.obj\" scale=\"" + scale + "\"/></geometry>";
  };
  const std::string yaml = variant("mesh_shared", "", "", box1, mesh("0.03 0.11 0.11"));
  const fs::path dir = fs::path(yaml).parent_path();
  std::string u = readFile(dir / "sah.urdf");
  const size_t at = u.find(box2);
  ASSERT_NE(at, std::string::npos);
  u.replace(at, box2.size(), mesh("0.016 -0.11 0.0115"));  // mirrored: its triangles flip, not the first's
  writeFileAtomic(dir / "sah.urdf", u);
  fs::create_directories(dir / "meshes");
  saveMesh((dir / "meshes/cube.obj").string(), makeBox(Vec3(1, 1, 1)));
  const auto H = loadHand(yaml);
  ASSERT_EQ(H->links[0].shapes.size(), 2u);
  const TriangleMesh &a = H->links[0].shapes[0].mesh, &b = H->links[0].shapes[1].mesh;
  EXPECT_LT((a.bounds().size() - Vec3(0.03, 0.11, 0.11)).norm(), 1e-9);
  EXPECT_LT((b.bounds().size() - Vec3(0.016, 0.11, 0.0115)).norm(), 1e-9);
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(a.triangles[0][1], b.triangles[0][2]);
  EXPECT_EQ(a.triangles[0][2], b.triangles[0][1]);
  EXPECT_EQ(H->mesh_files.size(), 2u);
}

TEST(LoadHand, FingerJointSubset) {
  // planning the fore finger without its abduction: 2 joints, the numeric solver, abduction kept
  const auto H = loadHand(variant("subset", "    abduction_joint: fore_abduction", "    joints: [fore_proximal, fore_middle]"));
  const Finger& F = H->fingers[1];
  ASSERT_EQ(F.joints.size(), 2u);
  EXPECT_FALSE(F.ik.closed_form);
  HandData d = makeHandData(*H);
  VecX qt = H->q_rest;
  qt[F.joints[0]] = 0.5;
  qt[F.joints[1]] = 0.8;
  fingerForwardKinematics(*H, d, qt, 1);
  const Vec3 target = fingertipCentre(*H, d, 1);
  VecX q = H->q_rest;
  EXPECT_TRUE(solveFingerIK(*H, d, 1, target, q).reached);
  EXPECT_LT((q - qt).cwiseAbs().maxCoeff(), 1e-5);  // only proximal and middle moved, back to where they were (unique: middle > 0)
  expectError(variant("subset_bad", "    abduction_joint: fore_abduction", "    joints: [fore_proximal, ring_middle]"),
              {"hand.yaml", "joints", "ring_middle", "does not move finger 'fore'"});
}

// mimic joints: the URDF multiplier and offset reach the model (a multiplier read as 1 fails
// here), and a mimic of a mimic folds into one linear map of the actuated joint
TEST(LoadHand, MimicMultipliersAndChainsFold) {
  const fs::path barrett = fs::path(GRASPGEN_SOURCE_DIR) / "hands/barrett";
  const auto H = loadHand((barrett / "hand.yaml").string());
  const int j12 = H->jointIndex("j12"), j13 = H->jointIndex("j13");
  ASSERT_GE(j12, 0);
  ASSERT_GE(j13, 0);
  const HandJoint& distal = H->joints[static_cast<size_t>(j13)];
  EXPECT_EQ(distal.actuated, -1);
  EXPECT_EQ(distal.mimic_source, H->joints[static_cast<size_t>(j12)].actuated);
  EXPECT_DOUBLE_EQ(distal.mimic_multiplier, 0.344);
  VecX q = H->q_rest;
  q[distal.mimic_source] = 1.5;
  EXPECT_DOUBLE_EQ(jointValue(distal, q), 0.344 * 1.5);

  // j13 mimics j12 (x0.344); make j23 mimic j13 with x0.5 and offset 0.1 rad: j23 = 0.172 q12 + 0.1
  const fs::path d = graspgen::test::scratchDir("mimic_chain");
  std::string u = readFile(barrett / "barrett.urdf");
  const std::string from = "<mimic joint=\"j22\" multiplier=\"0.344\" offset=\"0\"/>";
  const size_t at = u.find(from);
  ASSERT_NE(at, std::string::npos);
  u.replace(at, from.size(), "<mimic joint=\"j13\" multiplier=\"0.5\" offset=\"0.1\"/>");
  writeFileAtomic(d / "barrett.urdf", u);
  writeFileAtomic(d / "hand.yaml", readFile(barrett / "hand.yaml"));
  const auto C = loadHand((d / "hand.yaml").string());
  const HandJoint& j23 = C->joints[static_cast<size_t>(C->jointIndex("j23"))];
  EXPECT_EQ(j23.mimic_source, C->joints[static_cast<size_t>(C->jointIndex("j12"))].actuated);
  EXPECT_NEAR(j23.mimic_multiplier, 0.172, 1e-15);
  EXPECT_NEAR(j23.mimic_offset, 0.1, 1e-15);
  VecX qc = C->q_rest;
  qc[j23.mimic_source] = 1.0;
  EXPECT_NEAR(jointValue(j23, qc), 0.272, 1e-15);
}
