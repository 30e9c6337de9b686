// The online phase end to end on the shipped robot and scene with a small grasp list made here
// (hand at rest, hovering next to the shipped mug): solutions re-checked by independent code,
// determinism across thread counts, bad inputs, the fingertip-contact allowance.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "../test_temp.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "graspgen/select/robot_collision.hpp"
#include "graspgen/select/select_output.hpp"
#include "graspgen/select/select_run.hpp"
#include "graspgen/select/selector.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

const std::string kSource = GRASPGEN_SOURCE_DIR;
const std::string kRobot = kSource + "/config/robots/ur5_sah.yaml";
const std::string kScene = kSource + "/config/scenes/mug_table.yaml";
const std::string kMug = kSource + "/objects/mug.obj";

fs::path tempDir() {
  const fs::path d = graspgen::test::scratchDir("selector");
  fs::create_directories(d);
  return d;
}

// largest extent of the hand at rest along palm direction dir (over every shape vertex)
double handExtent(const HandModel& H, const Vec3& dir) {
  HandData d = makeHandData(H);
  forwardKinematics(H, d, H.q_rest);
  double e = -1e9;
  for (std::size_t l = 0; l < H.links.size(); ++l)
    for (const LinkShape& s : H.links[l].shapes)
      for (const Vec3& v : s.mesh.vertices) e = std::max(e, dir.dot(d.X_PL[l] * s.X_LS * v));
  return e;
}

Grasp restGrasp(const HandModel& H, const Pose& X_OP, int rank) {
  Grasp g;
  g.rank = rank;
  g.frame_index = std::uint64_t(100 + rank);
  g.X_OP = X_OP;
  const auto names = H.movableJointNames();
  const VecX v = H.movableJointValues(H.q_rest);
  for (std::size_t i = 0; i < names.size(); ++i) g.joints.emplace_back(names[i], v[Eigen::Index(i)]);
  for (const Finger& f : H.fingers) {
    FingerContact c;
    c.finger = f.name;
    c.status = ContactStatus::Rest;
    g.fingers.push_back(c);
  }
  return g;
}

// hovering grasps around the mug (object frame: axis z, bottom at 0, top at 0.10, handle +x):
// from above at four yaws, from the sides at 90, 180, 270 deg (fingers horizontal, palm up),
// 2 cm clear of the mug; last, one side grasp below the table top (the hand hits the table)
GraspList makeList(const HandModel& H) {
  GraspList list;
  list.header.program_version = "test";
  list.header.job = "test_selector";
  list.header.hand_name = H.name;
  list.header.hand_yaml = H.yaml_path;
  list.header.hand_urdf = H.urdf_path;
  list.header.hand_digest = H.digest;
  list.header.object_mesh = kMug;
  list.header.object_scale = 1.0;
  const double reach_z = handExtent(H, Vec3::UnitZ());  // fingers along palm +z
  int rank = 1;
  for (double yaw : {0.0, M_PI / 2, M_PI, -M_PI / 2}) {
    Pose X = Pose::Identity();
    X.linear() = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(M_PI, Vec3::UnitY())).toRotationMatrix();
    X.translation() = Vec3(0, 0, 0.10 + 0.02 + reach_z);
    list.grasps.push_back(restGrasp(H, X, rank++));
  }
  auto side = [&](double angle, double height) {
    const Vec3 u(std::cos(angle), std::sin(angle), 0);  // from the axis towards the hand
    Mat3 R;
    R.col(0) = Vec3::UnitZ();    // palm side up
    R.col(2) = -u;               // fingers towards the mug axis
    R.col(1) = R.col(2).cross(R.col(0));
    Pose X = Pose::Identity();
    X.linear() = R;
    X.translation() = Vec3(0, 0, height) + u * (0.04 + 0.02 + reach_z);
    return X;
  };
  for (double a : {M_PI / 2, M_PI, -M_PI / 2}) list.grasps.push_back(restGrasp(H, side(a, 0.05), rank++));
  list.grasps.push_back(restGrasp(H, side(M_PI, -0.05), rank++));
  return list;
}

struct Fixture {
  std::shared_ptr<const RobotModel> robot = loadRobot(kRobot);
  Scene scene = loadScene(kScene);
  GraspList list = makeList(*robot->hand);
  TriangleMesh mug = loadMesh(kMug).mesh;
  SelectProblem problem() const {
    SelectProblem P;
    P.robot = robot;
    P.scene = &scene;
    P.grasps = &list;
    P.grasps_path = "in-memory list";
    P.object = meshShape(mug);
    P.X_WO.translation() = Vec3(0, 0, 0.75);
    return P;
  }
  SelectOptions options(int threads) const {
    SelectOptions O;
    O.ring.inner_radius = 0.5;
    O.ring.outer_radius = 1.1;
    O.ring.yaw_jitter = 20 * M_PI / 180;
    O.base_samples = 40;
    O.seed = 3;
    O.solutions = 6;
    O.solutions_per_base = 2;
    O.threads = threads;
    return O;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// a fresh FCL object for (geometry, pose)
fcl::CollisionObjectd object(const std::shared_ptr<fcl::CollisionGeometryd>& g, const Pose& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.linear();
  T.translation() = X.translation();
  return fcl::CollisionObjectd(g, T);
}

bool touch(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd rq;
  fcl::CollisionResultd rs;
  return fcl::collide(&a, &b, rq, rs) > 0;
}

// re-checks a solution from its joint values alone: limits, FK to the palm pose of the grasp,
// and every collision pair the issue lists, with fresh FCL objects
void recheck(const Fixture& F, const SelectSolution& s) {
  const RobotModel& R = *F.robot;
  const ArmModel& A = *R.arm;
  const HandModel& H = *R.hand;
  ASSERT_TRUE(A.withinLimits(s.q_arm));
  ASSERT_EQ(s.arm_joints.size(), 6u);
  VecX q(6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(s.arm_joints[i].first, A.joints[i].name);
    q[i] = s.arm_joints[i].second;
  }
  // base and arm base from the base pose alone
  Pose X_WM = Pose::Identity();
  X_WM.translation() = Vec3(s.base.x, s.base.y, 0);
  X_WM.linear() = Eigen::AngleAxisd(s.base.yaw, Vec3::UnitZ()).toRotationMatrix();
  const Pose X_WA = X_WM * R.X_MA;
  ArmData d = makeArmData(A);
  forwardKinematics(A, d, q);
  const Pose X_WP_fk = X_WA * flangePose(d) * R.X_FP;
  const Pose X_WO = F.problem().X_WO;
  const Pose X_WP = X_WO * F.list.grasps[std::size_t(s.grasp_rank - 1)].X_OP;
  EXPECT_LT((X_WP_fk.translation() - X_WP.translation()).norm(), 1e-6);
  EXPECT_LT(Eigen::AngleAxisd(X_WP_fk.linear().transpose() * X_WP.linear()).angle(), 1e-6);

  // posed shapes
  std::vector<std::pair<int, fcl::CollisionObjectd>> arm, hand;  // (link, object)
  for (std::size_t l = 0; l < A.links.size(); ++l)
    for (const ArmShape& sh : A.links[l].shapes) arm.emplace_back(int(l), object(sh.geometry, X_WA * d.X_PL[l] * sh.X_LS));
  HandData hd = makeHandData(H);
  VecX qh(H.nq());
  for (int i = 0; i < H.nq(); ++i)
    for (const auto& [n, v] : s.hand_joints)
      if (n == H.q_names[i]) qh[i] = v;
  forwardKinematics(H, hd, qh);
  for (std::size_t l = 0; l < H.links.size(); ++l)
    for (const LinkShape& sh : H.links[l].shapes) hand.emplace_back(int(l), object(sh.geometry, X_WP * hd.X_PL[l] * sh.X_LS));
  const auto base = object(R.footprint.geometry, X_WM * R.X_MB);
  const auto mug = object(F.problem().object.geometry, X_WO);
  for (const Obstacle& o : F.scene.obstacles) {
    const auto obs = object(o.shape.geometry, o.X_WS);
    for (const auto& [l, a] : arm) EXPECT_FALSE(touch(a, obs)) << A.links[l].name << " vs " << o.name;
    for (const auto& [l, h] : hand) EXPECT_FALSE(touch(h, obs)) << H.links[l].name << " vs " << o.name;
    EXPECT_FALSE(touch(base, obs)) << "mobile base vs " << o.name;
  }
  for (const auto& [l, a] : arm) {
    EXPECT_FALSE(touch(a, mug)) << A.links[l].name << " vs mug";
    if (A.links[l].body > 0) {
      EXPECT_FALSE(touch(a, base)) << A.links[l].name << " vs mobile base";
    }
    for (const auto& [m, b] : arm) {
      if (std::abs(A.links[l].body - A.links[m].body) >= 2) {
        EXPECT_FALSE(touch(a, b)) << A.links[l].name << " vs " << A.links[m].name;
      }
    }
    if (A.links[l].body < A.links.back().body) {
      for (const auto& [k, h] : hand) EXPECT_FALSE(touch(a, h)) << A.links[l].name << " vs " << H.links[k].name;
    }
  }
  for (const auto& [l, h] : hand) {
    EXPECT_FALSE(touch(h, mug)) << H.links[l].name << " vs mug";
    EXPECT_FALSE(touch(h, base)) << H.links[l].name << " vs mobile base";
  }
  EXPECT_FALSE(touch(base, mug));
}

std::string writeSelection(const std::string& name, const std::string& grasps, const std::string& robot,
                           const std::string& ring) {
  const fs::path p = tempDir() / name;
  std::ofstream(p) << "grasps: " << grasps << "\nrobot: " << robot << "\nscene: " << kScene
                   << "\nobject: {position: [0, 0, 0.75], rpy_deg: [0, 0, 0]}\nring: " << ring
                   << "\nbase_samples: 40\nseed: 3\nsolutions: 3\nthreads: 2\noutput: {dir: out_" << name
                   << ", name: sel}\n";
  return p.string();
}

std::string writeList(const std::string& name, const GraspList& list) {
  const fs::path p = tempDir() / name;
  writeFileAtomic(p, graspListYaml(list));
  return p.string();
}

const char* kRing = "{inner_radius: 0.5, outer_radius: 1.1, yaw: face_object, yaw_jitter_deg: 20}";

}  // namespace

TEST(Selector, ShippedSceneYieldsSolutionsThatRecheck) {
  const Fixture& F = fixture();
  const SelectResult r = selectGrasps(F.problem(), F.options(1));
  ASSERT_GE(r.solutions.size(), 3u) << verdict(r);
  const SelectSummary& S = r.summary;
  // the buried grasp (rank 8) is rejected once, against the table top, before any base
  EXPECT_EQ(S.grasps_hand_in_collision, 1);
  EXPECT_EQ(S.reasons.at("hand_vs_scene"), 1);
  EXPECT_GE(S.obstacles.at("table_top"), 1);
  EXPECT_GT(S.bases_in_collision, 0);  // bases on the table side hit the table
  for (const SelectSolution& s : r.solutions) recheck(F, s);
  // merge order: base index, then grasp rank, then IK branch
  for (std::size_t i = 1; i < r.solutions.size(); ++i) {
    const auto& a = r.solutions[i - 1];
    const auto& b = r.solutions[i];
    EXPECT_TRUE(a.base_index < b.base_index ||
                (a.base_index == b.base_index && (a.grasp_rank < b.grasp_rank ||
                                                  (a.grasp_rank == b.grasp_rank && a.branch < b.branch))));
  }
}

TEST(Selector, SameResultForOneAndTwoThreads) {
  const Fixture& F = fixture();
  const SelectResult a = selectGrasps(F.problem(), F.options(1));
  const SelectResult b = selectGrasps(F.problem(), F.options(2));
  SelectOutputInfo info;
  EXPECT_EQ(solutionsYaml(a, info), solutionsYaml(b, info));
  EXPECT_EQ(solutionsCsv(a), solutionsCsv(b));
  EXPECT_EQ(a.summary.bases_sampled, b.summary.bases_sampled);
  EXPECT_EQ(a.summary.configurations, b.summary.configurations);
  EXPECT_EQ(a.summary.reasons, b.summary.reasons);
  EXPECT_EQ(a.summary.obstacles, b.summary.obstacles);
  EXPECT_EQ(a.summary.links, b.summary.links);
  // and a different seed gives other bases
  SelectOptions o = F.options(2);
  o.seed = 4;
  const SelectResult c = selectGrasps(F.problem(), o);
  ASSERT_FALSE(c.solutions.empty());
  EXPECT_NE(solutionsCsv(a), solutionsCsv(c));
}

// solutions_per_base caps each base's share: with a cap of 1 every base gives at most one solution,
// the first the base gives with a cap of 3 (same seed: the same bases, grasps and branches)
TEST(Selector, SolutionsPerBaseCapsEachBase) {
  const Fixture& F = fixture();
  SelectOptions o = F.options(1);
  o.solutions = 1000;
  o.solutions_per_base = 3;
  const SelectResult three = selectGrasps(F.problem(), o);
  o.solutions_per_base = 1;
  const SelectResult one = selectGrasps(F.problem(), o);
  std::map<int, std::vector<const SelectSolution*>> by_base3, by_base1;
  for (const SelectSolution& s : three.solutions) by_base3[s.base_index].push_back(&s);
  for (const SelectSolution& s : one.solutions) by_base1[s.base_index].push_back(&s);
  int several = 0;
  for (const auto& [b, v] : by_base3) {
    EXPECT_LE(v.size(), 3u) << "base " << b;
    several += v.size() > 1;
  }
  ASSERT_GT(several, 0) << "precondition: some base has more than one solution";
  EXPECT_EQ(by_base1.size(), by_base3.size());
  for (const auto& [b, v] : by_base1) {
    ASSERT_EQ(v.size(), 1u) << "base " << b;
    ASSERT_TRUE(by_base3.count(b)) << "base " << b;
    const SelectSolution& first = *by_base3[b].front();
    EXPECT_EQ(v[0]->grasp_rank, first.grasp_rank) << "base " << b;
    EXPECT_EQ(v[0]->branch, first.branch) << "base " << b;
    EXPECT_EQ(v[0]->q_arm, first.q_arm) << "base " << b;
  }
}

// the numeric IK front end finds valid solutions too (same re-check)
TEST(Selector, CancelFlagStopsTheSelection) {
  const Fixture& F = fixture();
  std::atomic<bool> cancel{true};
  for (int threads : {1, 2}) {
    SelectOptions O = F.options(threads);
    O.cancel = &cancel;
    EXPECT_THROW(selectGrasps(F.problem(), O), Cancelled);
  }
}

TEST(Selector, NumericIkAlsoWorks) {
  const Fixture& F = fixture();
  auto robot = std::make_shared<RobotModel>(*F.robot);
  robot->ik.method = IkMethod::Numeric;
  SelectProblem P = F.problem();
  P.robot = robot;
  SelectOptions O = F.options(2);
  O.solutions = 2;
  const SelectResult r = selectGrasps(P, O);
  ASSERT_EQ(r.solutions.size(), 2u) << verdict(r);
  for (const SelectSolution& s : r.solutions) recheck(F, s);
}

// fingertip allowance: a fingertip sphere pressed 0.5 mm into a box top at its recorded contact
// is the grasp itself; the same pose without the contact, or with the contact recorded 2 cm
// away, is a hand/object collision
TEST(Selector, FingertipTouchesOnlyAtItsContact) {
  const Fixture& F = fixture();
  const HandModel& H = *F.robot->hand;
  HandData d = makeHandData(H);
  forwardKinematics(H, d, H.q_rest);
  // the finger reaching farthest along palm z touches first
  int f = 0;
  double best = -1e9;
  for (std::size_t i = 0; i < H.fingers.size(); ++i) {
    const Vec3 c = d.X_PL[H.fingers[i].tip_link] * H.fingers[i].tip_offset;
    if (c.z() > best) { best = c.z(); f = int(i); }
  }
  const Finger& finger = H.fingers[f];
  const Vec3 c_P = d.X_PL[finger.tip_link] * finger.tip_offset;
  // the box top at z = 0.05 (object frame); fingers down
  Pose X_OP = Pose::Identity();
  X_OP.linear() = Eigen::AngleAxisd(M_PI, Vec3::UnitY()).toRotationMatrix();
  X_OP.translation() = Vec3(0, 0, 0.05 + finger.tip_radius - 0.0005) - X_OP.linear() * c_P;
  const Vec3 p_contact = X_OP * c_P - Vec3(0, 0, finger.tip_radius - 0.0005);
  Scene empty;
  const auto model = makeRobotCollisionModel(F.robot, empty, meshShape(makeBox(Vec3(0.3, 0.3, 0.1))), Pose::Identity());
  RobotCollisionData data = makeRobotCollisionData(model);
  Grasp g = restGrasp(H, X_OP, 1);
  std::vector<std::vector<Pose>> X_WS;
  // no contact recorded: the tip is in the box
  CollisionVerdict v = checkHandStatic(model, data, X_OP, H.q_rest, g, X_WS);
  EXPECT_FALSE(v.free);
  EXPECT_EQ(v.reason, "hand_vs_object");
  EXPECT_EQ(v.links, H.links[finger.tip_link].name);
  // recorded at the touching point: allowed
  for (FingerContact& c : g.fingers)
    if (c.finger == finger.name) { c.in_contact = true; c.status = ContactStatus::Contact; c.p_O = p_contact; c.n_O = Vec3::UnitZ(); }
  v = checkHandStatic(model, data, X_OP, H.q_rest, g, X_WS);
  EXPECT_TRUE(v.free) << v.reason << " " << v.links;
  // a contact dropped by a filter still has the fingertip on the surface there: allowed too
  for (FingerContact& c : g.fingers)
    if (c.finger == finger.name) { c.in_contact = false; c.status = ContactStatus::FilteredForceEllipsoid; }
  v = checkHandStatic(model, data, X_OP, H.q_rest, g, X_WS);
  EXPECT_TRUE(v.free) << v.reason << " " << v.links;
  // recorded 2 cm away: not the grasp's contact
  for (FingerContact& c : g.fingers)
    if (c.finger == finger.name) c.p_O = p_contact + Vec3(0.02, 0, 0);
  v = checkHandStatic(model, data, X_OP, H.q_rest, g, X_WS);
  EXPECT_FALSE(v.free);
}

TEST(SelectRun, WritesOutputsAndDetectsBadInput) {
  const Fixture& F = fixture();
  const std::string list = writeList("list.yaml", F.list);
  const std::string sel = writeSelection("ok.yaml", list, kRobot, kRing);
  const fs::path out = tempDir() / "out_cli";
  SelectOverrides ov;
  ov.out_dir = out.string();
  const SelectRunReport r = runSelection(sel, ov);
  ASSERT_EQ(r.result.solutions.size(), 3u) << r.message;
  for (const char* f : {"sel.yaml", "sel.csv", "sel.summary.json", "sel.scene.ply"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string csv = readFile(out / "sel.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find("shoulder_pan_joint"), std::string::npos);
  EXPECT_NE(readFile(out / "sel.summary.json").find("collisions_by_obstacle"), std::string::npos);

  auto errorOf = [](auto f) -> std::string {
    try {
      f();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      return e.what();
    }
    return "";
  };
  // a list made for another hand
  GraspList other = F.list;
  other.header.hand_digest = "0123456789abcdef";
  const std::string sel2 = writeSelection("other_hand.yaml", writeList("other.yaml", other), kRobot, kRing);
  std::string e = errorOf([&] { runSelection(sel2, ov); });
  EXPECT_NE(e.find("digest"), std::string::npos) << e;
  // the ring far from the object
  const std::string sel3 = writeSelection("far.yaml", list, kRobot, "{inner_radius: 5, outer_radius: 6}");
  e = errorOf([&] { runSelection(sel3, ov); });
  EXPECT_NE(e.find("out of reach from every ring pose"), std::string::npos) << e;
  // a robot whose URDF lacks the named flange
  std::string robot_text = readFile(kRobot);
  robot_text.replace(robot_text.find("flange_link: tool0"), 18, "flange_link: tool9");
  robot_text.replace(robot_text.find("urdf: ur5/ur5.urdf"), 18, "urdf: " + kSource + "/config/robots/ur5/ur5.urdf");
  robot_text.replace(robot_text.find("yaml: ../../hands"), 17, "yaml: " + kSource + "/hands");
  const fs::path bad_robot = tempDir() / "bad_robot.yaml";
  writeFileAtomic(bad_robot, robot_text);
  e = errorOf([&] { runSelection(writeSelection("bad_robot_sel.yaml", list, bad_robot.string(), kRing), ov); });
  EXPECT_NE(e.find("tool9"), std::string::npos) << e;
  // a missing grasp list
  e = errorOf([&] { runSelection(writeSelection("missing.yaml", "nowhere.yaml", kRobot, kRing), ov); });
  EXPECT_NE(e.find("nowhere.yaml"), std::string::npos) << e;
  // grasps lacking a hand joint (all of them: the list reader refuses grasps that name other
  // joints than the first)
  GraspList broken = F.list;
  for (Grasp& g : broken.grasps) g.joints.pop_back();
  e = errorOf([&] { runSelection(writeSelection("broken.yaml", writeList("broken_list.yaml", broken), kRobot, kRing), ov); });
  EXPECT_NE(e.find("grasp rank 1"), std::string::npos) << e;
}

// nothing reachable is no error: the outputs say why
TEST(SelectRun, NoSolutionIsReportedNotThrown) {
  const Fixture& F = fixture();
  GraspList buried = F.list;
  buried.grasps.erase(buried.grasps.begin(), buried.grasps.end() - 1);  // only the grasp in the table
  buried.grasps[0].rank = 1;
  const std::string sel = writeSelection("none.yaml", writeList("buried.yaml", buried), kRobot, kRing);
  const fs::path out = tempDir() / "out_none";
  fs::remove_all(out);
  SelectOverrides ov;
  ov.out_dir = out.string();
  const SelectRunReport r = runSelection(sel, ov);
  EXPECT_TRUE(r.result.solutions.empty());
  EXPECT_NE(r.message.find("hand collides"), std::string::npos) << r.message;
  EXPECT_TRUE(fs::exists(out / "sel.summary.json"));
  EXPECT_FALSE(fs::exists(out / "sel.scene.ply"));
  EXPECT_NE(readFile(out / "sel.summary.json").find("no solution"), std::string::npos);
}

// FCL meshes are hollow: a small sphere wholly inside a mesh ball reports no FCL contact, the
// inside test catches it; the same sphere outside the ball is free
TEST(Selector, ShapeBuriedInAMeshIsCaught) {
  const ShapeGeometry ball = meshShape(makeIcosphere(0.2, 3));
  const SurfaceQuery solid(ball.mesh);
  Pose X_WS = Pose::Identity();
  X_WS.translation() = Vec3(1, 2, 3);
  auto obs = object(ball.geometry, X_WS);
  obs.computeAABB();
  const ShapeGeometry small = sphereShape(0.02);
  Pose X = X_WS;
  X.translation() += Vec3(0.05, 0, 0);
  auto inner = object(small.geometry, X);
  inner.computeAABB();
  EXPECT_FALSE(touch(inner, obs));  // the FCL pitfall
  EXPECT_TRUE(shapeHits(inner, obs, &solid, X_WS));
  EXPECT_FALSE(shapeHits(inner, obs, nullptr, X_WS));
  X.translation() += Vec3(0.3, 0, 0);
  auto outer = object(small.geometry, X);
  outer.computeAABB();
  EXPECT_FALSE(shapeHits(outer, obs, &solid, X_WS));
  X.translation() = X_WS.translation() + Vec3(0.2, 0, 0);  // across the surface
  auto across = object(small.geometry, X);
  across.computeAABB();
  EXPECT_TRUE(shapeHits(across, obs, &solid, X_WS));
}

// a mesh shape whose frame origin lies outside it (a link mesh drawn away from its joint): buried
// in the ball it is caught by its witness point (a vertex), not by its origin, which is outside
TEST(Selector, MeshShapeBuriedAwayFromItsOriginIsCaught) {
  const ShapeGeometry ball = meshShape(makeIcosphere(0.2, 3));
  const SurfaceQuery solid(ball.mesh);
  const Pose X_WS = Pose::Identity();
  auto obs = object(ball.geometry, X_WS);
  obs.computeAABB();
  Pose X_off = Pose::Identity();
  X_off.translation() = Vec3(0.3, 0, 0);
  const TriangleMesh far_mesh = makeIcosphere(0.02, 1).transformed(X_off);
  const ShapeGeometry far = meshShape(far_mesh);
  Pose X = Pose::Identity();
  X.translation() = Vec3(-0.25, 0, 0);  // origin outside the ball, the mesh at x = 0.05 inside it
  auto shape = object(far.geometry, X);
  shape.computeAABB();
  ASSERT_FALSE(solid.inside(X.translation()));
  EXPECT_FALSE(touch(shape, obs));
  EXPECT_FALSE(shapeHits(shape, obs, &solid, X_WS));  // by the origin: missed
  EXPECT_TRUE(shapeHits(shape, obs, &solid, X_WS, far_mesh.vertices.front()));
}

// clearance: a plate put 1 nm behind the mobile base of the first solution (a gap ~0, no
// contact) leaves that solution standing with clearance 0 and reporting the gap; with the
// default clearance the same run rejects it for that pair, and every solution kept has its gap
TEST(Selector, ClearanceRejectsASolutionTouchingTheScene) {
  const Fixture& F = fixture();
  SelectOptions O = F.options(1);
  O.solutions = 1;
  O.clearance = 0.0;
  const SelectResult first = selectGrasps(F.problem(), O);
  ASSERT_EQ(first.solutions.size(), 1u) << verdict(first);
  const SelectSolution& s = first.solutions[0];
  EXPECT_GT(s.clearance, 0.0);
  const Vec3 side = static_cast<const fcl::Boxd&>(*F.robot->footprint.geometry).side;
  Scene scene = F.scene;
  Obstacle plate;
  plate.name = "plate";
  plate.shape = boxShape(Vec3(0.05, 0.3, 0.2));
  Pose X_MP = F.robot->X_MB;
  X_MP.translation() += Vec3(-0.5 * side.x() - 0.025 - 1e-9, 0, 0.1 - 0.5 * side.z() + 0.02);
  plate.X_WS = s.X_WM * X_MP;
  scene.obstacles.push_back(plate);
  SelectProblem P = F.problem();
  P.scene = &scene;
  const SelectResult touching = selectGrasps(P, O);
  ASSERT_EQ(touching.solutions.size(), 1u) << verdict(touching);
  EXPECT_EQ(touching.solutions[0].base_index, s.base_index);
  EXPECT_LT(touching.solutions[0].clearance, 1e-6);
  EXPECT_EQ(touching.solutions[0].clearance_between, "mobile_base|plate");

  O.clearance = 0.002;
  O.solutions = 3;
  const SelectResult kept = selectGrasps(P, O);
  EXPECT_GE(kept.summary.reasons.at("clearance"), 1);
  EXPECT_GE(kept.summary.links.at("mobile_base|plate"), 1);
  for (const SelectSolution& k : kept.solutions) {
    EXPECT_GE(k.clearance, 0.002);
    EXPECT_NE(k.base_index, s.base_index);
  }
}

// the 7-DOF robot on its shipped scene (shelf board above the table): solutions within the
// limits whose FK gives the palm pose, the clearance kept, and the Ipopt refinement used
TEST(Selector, PandaOnTheShelfSceneFindsSolutions) {
  const Fixture& F = fixture();
  const auto robot = loadRobot(kSource + "/config/robots/panda_sah.yaml");
  ASSERT_EQ(robot->arm->nq(), 7);
  ASSERT_EQ(robot->ik.method, IkMethod::NumericIpopt);
  const Scene scene = loadScene(kSource + "/config/scenes/mug_shelf.yaml");
  SelectProblem P = F.problem();
  P.robot = robot;
  P.scene = &scene;
  SelectOptions O = F.options(2);
  O.ring.inner_radius = 0.4;
  O.ring.outer_radius = 0.9;
  O.solutions = 2;
  O.solutions_per_base = 1;
  O.clearance = 0.005;
  const SelectResult r = selectGrasps(P, O);
  ASSERT_EQ(r.solutions.size(), 2u) << verdict(r);
  const SelectSummary& S = r.summary;
  EXPECT_EQ(S.ipopt_refined + S.ipopt_no_gain + S.ipopt_blocked, S.valid);  // every valid one tried
  long refined = 0;
  for (const SelectSolution& s : r.solutions) refined += s.ipopt_refined;
  EXPECT_GE(refined, 1);
  ArmData d = makeArmData(*robot->arm);
  for (const SelectSolution& s : r.solutions) {
    EXPECT_TRUE(robot->arm->withinLimits(s.q_arm));
    EXPECT_GE(s.clearance, 0.005);
    EXPECT_NEAR(s.limit_margin, jointLimitMargin(*robot->arm, s.q_arm), 1e-12);
    forwardKinematics(*robot->arm, d, s.q_arm);
    const Pose X_WP = s.X_WA * flangePose(d) * robot->X_FP;
    EXPECT_LT((X_WP.translation() - s.X_WP.translation()).norm(), 1e-8);
    EXPECT_LT(Eigen::AngleAxisd(X_WP.linear().transpose() * s.X_WP.linear()).angle(), 1e-8);
  }
}

namespace {

// the list's grasps with a way in: the open hand (pre-grasp = the grasp's rest joints) comes
// from `distance` away along approach_O (object frame), or along its palm +z when approach_O is 0
GraspList withApproach(const GraspList& list, double distance, const Vec3& approach_O = Vec3::Zero()) {
  GraspList out = list;
  for (Grasp& g : out.grasps) {
    g.motion.planned = true;
    g.motion.pregrasp = g.joints;
    g.motion.squeeze = g.joints;
    g.motion.approach_O = approach_O.norm() > 0 ? approach_O : Vec3(g.X_OP.linear() * Vec3::UnitZ());
    g.motion.approach_distance = distance;
    g.motion.close_O = g.motion.approach_O;
    g.motion.retreat_O = -g.motion.approach_O;
    g.motion.retreat_distance = distance;
  }
  return out;
}

std::vector<int> ranks(const SelectResult& r) {
  std::vector<int> out;
  for (const SelectSolution& s : r.solutions) out.push_back(s.grasp_rank);
  return out;
}

}  // namespace

// every solution of a list with motions reports the arm at the stand-off: its FK is the stand-off
// flange pose, the palm there is the grasp's moved back along the approach, and the solution at
// the grasp still passes the independent re-check
TEST(Selector, TheArmWalksTheWayInToTheStandOff) {
  const Fixture& F = fixture();
  const GraspList list = withApproach(F.list, 0.08);
  SelectProblem P = F.problem();
  P.grasps = &list;
  const SelectResult r = selectGrasps(P, F.options(1));
  ASSERT_GE(r.solutions.size(), 3u) << verdict(r);
  EXPECT_EQ(r.summary.grasps_without_motion, 0);
  const RobotModel& R = *F.robot;
  for (const SelectSolution& s : r.solutions) {
    recheck(F, s);
    ASSERT_TRUE(s.approach_checked);
    ASSERT_EQ(s.q_arm_standoff.size(), R.arm->nq());
    EXPECT_TRUE(R.arm->withinLimits(s.q_arm_standoff));
    ArmData d = makeArmData(*R.arm);
    forwardKinematics(*R.arm, d, s.q_arm_standoff);
    const Pose X_WF = s.X_WA * flangePose(d);
    EXPECT_LT((X_WF.translation() - s.X_WF_standoff.translation()).norm(), 1e-6);
    const Grasp& g = list.grasps[std::size_t(s.grasp_index)];
    const Vec3 a_W = P.X_WO.linear() * g.motion.approach_O;
    EXPECT_LT((s.X_WP_standoff.translation() - (s.X_WP.translation() - 0.08 * a_W)).norm(), 1e-9);
    EXPECT_LT((s.X_WP_standoff.translation() - s.X_WP.translation()).norm(), 0.08 + 1e-9);
    EXPECT_EQ(s.hand_joints_standoff.size(), g.joints.size());
    // the arm moved between the two: the stand-off is not the grasp configuration
    EXPECT_GT((s.q_arm_standoff - s.q_arm).norm(), 1e-3);
  }
  // one or two threads: the same solutions and stand-offs
  const SelectResult r2 = selectGrasps(P, F.options(2));
  ASSERT_EQ(r2.solutions.size(), r.solutions.size());
  for (std::size_t i = 0; i < r.solutions.size(); ++i)
    EXPECT_EQ(r2.solutions[i].q_arm_standoff, r.solutions[i].q_arm_standoff);
}

// a box beside the top grasps, clear of the hand and the arm at the grasp, stands on the way in
// of a sideways approach: with the way in checked those grasps are dropped and counted; with
// approach_step 0 they are selected
TEST(Selector, AnObstacleOnTheWayInDropsTheGrasp) {
  const Fixture& F = fixture();
  const GraspList list = withApproach(F.list, 0.16, Vec3::UnitX());
  const double palm_z = list.grasps[0].X_OP.translation().z();
  Scene scene = F.scene;
  Obstacle post;
  post.name = "post";
  post.shape = boxShape(Vec3(0.03, 0.03, 0.03));
  post.X_WS = F.problem().X_WO;
  post.X_WS.translation() += Vec3(-0.13, 0, 0.5 * (palm_z + 0.12));  // beside the hanging fingers
  scene.obstacles.push_back(post);
  SelectProblem P = F.problem();
  P.scene = &scene;
  P.grasps = &list;
  SelectOptions O = F.options(1);
  O.approach_step = 0;
  const SelectResult unchecked = selectGrasps(P, O);
  const std::vector<int> before = ranks(unchecked);
  ASSERT_TRUE(std::any_of(before.begin(), before.end(), [](int k) { return k <= 4; }))
      << "precondition: a top grasp is selected when the way in is not checked; " << verdict(unchecked);
  O.approach_step = 0.01;
  const SelectResult checked = selectGrasps(P, O);
  EXPECT_GE(checked.summary.grasps_approach_blocked, 1);
  EXPECT_GE(checked.summary.reasons.at("approach_hand_vs_scene"), 1);
  EXPECT_GE(checked.summary.obstacles.at("post"), 1);
  for (const SelectSolution& s : checked.solutions) EXPECT_TRUE(s.approach_checked);
  for (int k : ranks(checked)) EXPECT_GT(k, 4) << "a top grasp kept although its way in is blocked";
}
