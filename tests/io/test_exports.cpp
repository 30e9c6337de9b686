// graspgen export (io/export_moveit.hpp, io/export_dexgraspbench.hpp): the list's motion mapped onto
// moveit_msgs/Grasp and DexGraspBench's qpos arrays; a list without motions refused.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "graspgen/core/error.hpp"
#include "graspgen/io/export_dexgraspbench.hpp"
#include "graspgen/io/export_moveit.hpp"

using namespace graspgen;

namespace {

GraspList listWithMotions() {
  GraspList l;
  l.header.hand_name = "h";
  l.header.object_mesh = "/o/mug.obj";
  l.header.object_scale = 0.5;
  l.header.parameters = {{"squeeze_force", "3.5"}};
  for (int i = 0; i < 2; ++i) {
    Grasp g;
    g.rank = i + 1;
    g.X_OP.linear() = Eigen::AngleAxisd(0.7 + i, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    g.X_OP.translation() = Vec3(0.1, -0.05, 0.2 + i);
    g.epsilon = 0.02 + i;
    g.joints = {{"b", 0.5}, {"a", 0.25}};
    GraspMotion& m = g.motion;
    m.planned = true;
    m.pregrasp = {{"b", 0.1}, {"a", 0.0}};
    m.squeeze = {{"b", 0.6}, {"a", 0.3}};
    m.approach_O = Vec3(0, 0, -1);
    m.approach_distance = 0.05;
    m.pregrasp_backoff = 0.02;
    m.close_O = m.approach_O;
    m.retreat_O = Vec3(0, 1, 0);
    m.retreat_distance = 0.1;
    l.grasps.push_back(g);
  }
  return l;
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ExportMoveit, EveryFieldOfTheMessageFromTheList) {
  const GraspList l = listWithMotions();
  const YAML::Node msgs = YAML::Load(moveitGraspsYaml(l, "/l/list.yaml", {"mug", 0.5, 0.25}));
  ASSERT_TRUE(msgs.IsSequence());
  ASSERT_EQ(msgs.size(), 2u);
  const YAML::Node m = msgs[1];
  EXPECT_EQ(m.size(), 10u);  // every field of moveit_msgs/Grasp
  EXPECT_EQ(m["id"].as<std::string>(), "grasp_2");
  EXPECT_EQ(m["pre_grasp_posture"]["joint_names"][0].as<std::string>(), "b");
  EXPECT_EQ(m["pre_grasp_posture"]["points"].size(), 1u);
  EXPECT_EQ(m["pre_grasp_posture"]["points"][0]["positions"][0].as<double>(), 0.1);
  EXPECT_EQ(m["pre_grasp_posture"]["points"][0]["time_from_start"]["nanosec"].as<long>(), 500000000);
  const YAML::Node close = m["grasp_posture"]["points"];
  ASSERT_EQ(close.size(), 2u);  // the contact posture, then the squeeze
  EXPECT_EQ(close[0]["positions"][1].as<double>(), 0.25);
  EXPECT_EQ(close[1]["positions"][1].as<double>(), 0.3);
  EXPECT_EQ(close[1]["time_from_start"]["sec"].as<int>(), 1);
  const Quat q(l.grasps[1].X_OP.rotation());
  const YAML::Node o = m["grasp_pose"]["pose"]["orientation"];
  EXPECT_EQ(o["x"].as<double>(), q.x());
  EXPECT_EQ(o["y"].as<double>(), q.y());
  EXPECT_EQ(o["z"].as<double>(), q.z());
  EXPECT_EQ(o["w"].as<double>(), q.w());
  EXPECT_EQ(m["grasp_pose"]["pose"]["position"]["z"].as<double>(), 1.2);
  EXPECT_EQ(m["grasp_pose"]["header"]["frame_id"].as<std::string>(), "mug");
  EXPECT_EQ(m["grasp_quality"].as<double>(), 1.02);
  const YAML::Node a = m["pre_grasp_approach"];
  EXPECT_EQ(a["direction"]["header"]["frame_id"].as<std::string>(), "mug");
  EXPECT_EQ(a["direction"]["vector"]["z"].as<double>(), -1.0);
  EXPECT_DOUBLE_EQ(a["desired_distance"].as<double>(), 0.07);  // approach + the close's backoff
  EXPECT_DOUBLE_EQ(a["min_distance"].as<double>(), 0.25 * 0.07);
  EXPECT_EQ(m["post_grasp_retreat"]["direction"]["vector"]["y"].as<double>(), 1.0);
  EXPECT_EQ(m["post_grasp_retreat"]["desired_distance"].as<double>(), 0.1);
  EXPECT_EQ(m["post_place_retreat"]["direction"]["vector"]["z"].as<double>(), 1.0);  // the way in, backwards
  EXPECT_EQ(m["max_contact_force"].as<double>(), 3.5);
  EXPECT_EQ(m["allowed_touch_objects"][0].as<std::string>(), "mug");
}

TEST(ExportMoveit, ALiftedPregraspGivesTheClosesLineAsTheApproach) {
  // backed off along x, reached along -z: the one straight line that ends at the grasp pose is
  // the close's (x, the backoff); MoveIt plans the way to its start
  GraspList l = listWithMotions();
  l.grasps[1].motion.close_O = Vec3(1, 0, 0);
  const YAML::Node m = YAML::Load(moveitGraspsYaml(l, "/l/list.yaml", {"mug", 0.5, 1.0}))[1];
  const YAML::Node a = m["pre_grasp_approach"];
  EXPECT_EQ(a["direction"]["vector"]["x"].as<double>(), 1.0);
  EXPECT_EQ(a["direction"]["vector"]["z"].as<double>(), 0.0);
  EXPECT_EQ(a["desired_distance"].as<double>(), 0.02);
  EXPECT_EQ(m["post_place_retreat"]["direction"]["vector"]["x"].as<double>(), -1.0);
  EXPECT_EQ(m["post_place_retreat"]["desired_distance"].as<double>(), 0.02);
  EXPECT_EQ(m["post_grasp_retreat"]["direction"]["vector"]["y"].as<double>(), 1.0);  // the way out is the list's
}

TEST(ExportMoveit, AListWithoutMotionsIsRefused) {
  GraspList l = listWithMotions();
  l.grasps[1].motion = GraspMotion();
  const std::string m = refusal([&] { moveitGraspsYaml(l, "/l/list.yaml"); });
  EXPECT_NE(m.find("/l/list.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("grasp 2"), std::string::npos) << m;
  EXPECT_NE(m.find("regenerate the list with the planner's motions"), std::string::npos) << m;
  EXPECT_NE(refusal([&] { moveitGraspsYaml(listWithMotions(), "l", {"", 1, 1}); }).find("--frame-id"), std::string::npos);
  EXPECT_NE(refusal([&] { moveitGraspsYaml(listWithMotions(), "l", {"o", 0, 1}); }).find("--posture-seconds"), std::string::npos);
  EXPECT_NE(refusal([&] { moveitGraspsYaml(listWithMotions(), "l", {"o", 1, 1.5}); }).find("--min-fraction"), std::string::npos);
}

TEST(ExportDexGraspBench, QposRowsArePosePlusJointsAndThePregraspIsBackedOff) {
  const GraspList l = listWithMotions();
  const DexGraspBenchArrays a = dexGraspBenchArrays(l, "/l/list.yaml", "/data/mug");
  EXPECT_EQ(a.obj_path, "/data/mug");
  EXPECT_EQ(dexGraspBenchArrays(l, "/l/list.yaml").obj_path, "/o/mug.obj");
  EXPECT_EQ(a.obj_scale, 0.5);
  EXPECT_EQ(a.obj_pose, (std::vector<double>{0, 0, 0, 1, 0, 0, 0}));
  EXPECT_EQ(a.joint_names, (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(a.ranks, (std::vector<int>{1, 2}));
  ASSERT_EQ(a.grasp_qpos.rows(), 2);
  ASSERT_EQ(a.grasp_qpos.cols(), 9);
  const Grasp& g = l.grasps[1];
  const Quat q(g.X_OP.rotation());
  EXPECT_EQ(a.grasp_qpos(1, 3), q.w());  // MuJoCo's order: w first
  EXPECT_EQ(a.grasp_qpos(1, 6), q.z());
  EXPECT_EQ(a.grasp_qpos(1, 2), 1.2);
  EXPECT_EQ(a.grasp_qpos(1, 8), 0.25);
  EXPECT_EQ(a.squeeze_qpos(1, 7), 0.6);
  EXPECT_EQ(a.squeeze_qpos.row(1).head<7>(), a.grasp_qpos.row(1).head<7>());
  EXPECT_EQ(a.pregrasp_qpos(1, 7), 0.1);
  EXPECT_DOUBLE_EQ(a.pregrasp_qpos(1, 2), 1.2 + 0.02);  // backed off along -approach (0, 0, -1)
  EXPECT_EQ(a.pregrasp_qpos.row(1).segment<4>(3), a.grasp_qpos.row(1).segment<4>(3));
}

TEST(ExportDexGraspBench, AListWithoutMotionsIsRefused) {
  GraspList l = listWithMotions();
  l.grasps[0].motion = GraspMotion();
  const std::string m = refusal([&] { dexGraspBenchArrays(l, "/l/list.yaml"); });
  EXPECT_NE(m.find("grasp 1"), std::string::npos) << m;
  EXPECT_NE(m.find("regenerate the list with the planner's motions"), std::string::npos) << m;
}
