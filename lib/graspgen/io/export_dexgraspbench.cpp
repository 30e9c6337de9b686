#include "graspgen/io/export_dexgraspbench.hpp"

#include "graspgen/core/error.hpp"

namespace graspgen {
namespace {

// [x, y, z, qw, qx, qy, qz] of X then the joint values: MuJoCo's free-joint order, which the
// benchmark's mocap hand reads (qpos[:3] position, qpos[3:7] quaternion w first)
Eigen::RowVectorXd qpos(const Pose& X, const std::vector<std::pair<std::string, double>>& joints) {
  const Quat q(X.rotation());
  const Vec3 t = X.translation();
  Eigen::RowVectorXd row(Eigen::Index(7 + joints.size()));
  row.head<7>() << t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z();
  for (std::size_t j = 0; j < joints.size(); ++j) row[Eigen::Index(7 + j)] = joints[j].second;
  return row;
}

}  // namespace

DexGraspBenchArrays dexGraspBenchArrays(const GraspList& list, const std::string& path, const std::string& obj_path) {
  DexGraspBenchArrays a;
  a.obj_scale = list.header.object_scale;
  a.obj_pose = {0, 0, 0, 1, 0, 0, 0};  // the list's frame is the object's
  a.obj_path = obj_path.empty() ? list.header.object_mesh : obj_path;
  a.hand = list.header.hand_name;
  if (!list.grasps.empty())
    for (const auto& j : list.grasps.front().joints) a.joint_names.push_back(j.first);
  const Eigen::Index n = Eigen::Index(list.grasps.size()), cols = Eigen::Index(7 + a.joint_names.size());
  for (auto* m : {&a.pregrasp_qpos, &a.grasp_qpos, &a.squeeze_qpos}) m->setZero(n, cols);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Grasp& g = list.grasps[std::size_t(i)];
    const GraspMotion& m = g.motion;
    if (!m.planned)
      throw Error(path, "grasp " + std::to_string(g.rank), "the grasp has no motion (pre-grasp, squeeze): DexGraspBench replays pre-grasp, grasp and squeeze",
                  "regenerate the list with the planner's motions (run its job again with this graspgen)");
    // a list built in code (not read) is held to the reader's rules: one joint set, in one order
    std::string problem = graspValueProblem(g);
    if (problem.empty() && g.joints.size() != a.joint_names.size()) problem = "names other joints than grasp 1";
    if (!problem.empty()) throw Error(path, "grasp " + std::to_string(g.rank), problem, "regenerate the list with graspgen");
    a.ranks.push_back(g.rank);
    // the pre-grasp palm pose: the grasp's, backed off along the close (grasp_list.hpp)
    const Pose pre = pregraspPalmPose(g);
    // the reader checked that every grasp names the first's joints and its postures the same
    a.pregrasp_qpos.row(i) = qpos(pre, m.pregrasp);
    a.grasp_qpos.row(i) = qpos(g.X_OP, g.joints);
    a.squeeze_qpos.row(i) = qpos(g.X_OP, m.squeeze);
  }
  return a;
}

}  // namespace graspgen
