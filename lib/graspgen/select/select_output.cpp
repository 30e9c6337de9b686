#include "graspgen/select/select_output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

#include "graspgen/hand/kinematics.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/io/text_quote.hpp"

namespace graspgen {
namespace {

std::string num(double v) { return formatDouble(v); }

std::string quote(const std::string& s) { return yamlQuoted(s); }

std::string flow(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

// quaternion (w, x, y, z) with w >= 0 so equal rotations print equally
Eigen::Vector4d wxyz(const Pose& X) {
  Quat q(X.linear());
  q.normalize();
  Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
  return v[0] < 0 ? Eigen::Vector4d(-v) : v;
}

std::string poseFlow(const Pose& X) {
  const Vec3 p = X.translation();
  const Eigen::Vector4d q = wxyz(X);
  return "{position: " + flow(p.data(), 3) + ", quaternion: " + flow(q.data(), 4) + "}";
}

std::string jointsFlow(const std::vector<std::pair<std::string, double>>& joints) {
  std::string s = "{";
  for (std::size_t i = 0; i < joints.size(); ++i) s += (i ? ", " : "") + yamlScalar(joints[i].first) + ": " + num(joints[i].second);
  return s + "}";
}

void appendShape(PlyMesh& out, const TriangleMesh& mesh, const Pose& X, std::array<std::uint8_t, 3> c) {
  PlyMesh m;
  const TriangleMesh t = mesh.transformed(X);
  m.vertices = t.vertices;
  m.triangles = t.triangles;
  appendMesh(out, m, c);
}

}  // namespace

std::string verdict(const SelectResult& r) {
  const SelectSummary& S = r.summary;
  if (!r.solutions.empty()) return std::to_string(r.solutions.size()) + " solution(s) found";
  std::ostringstream s;
  s << "no solution: ";
  if (S.grasps_tried == 0) return s.str() + "the grasp list is empty";
  if (S.grasps_hand_in_collision == S.grasps_tried)
    return s.str() + "the hand collides with the scene or the object at every grasp (" + std::to_string(S.grasps_tried) + " grasps)";
  if (S.bases_in_collision == S.bases_sampled)
    return s.str() + "every sampled base pose (" + std::to_string(S.bases_sampled) + ") collides with the scene or the object";
  s << S.bases_sampled << " base poses (" << S.bases_in_collision << " in collision), " << S.candidates
    << " base/grasp pairs: " << S.unreachable << " unreachable, " << S.joint_limits << " IK branches outside joint limits, "
    << S.hand_vs_mobile_base << " hand vs mobile base, " << S.configurations << " configurations checked ("
    << S.clearance << " collision-free but closer than the clearance)";
  // the most frequent reason
  std::string top;
  long best = 0;
  for (const auto& [k, v] : S.reasons)
    if (v > best) { best = v; top = k; }
  if (!top.empty()) s << "; most frequent: " << top << " (" << best << ")";
  return s.str();
}

std::string solutionsYaml(const SelectResult& r, const SelectOutputInfo& info) {
  std::ostringstream s;
  s << "# graspselect solutions, in merge order (base index, grasp rank, IK branch)\n";
  s << "format: \"graspselect-solutions/1.1\"\n";
  s << "selection: " << quote(info.selection) << "\n";
  s << "grasps: " << quote(info.grasps) << "\n";
  s << "robot: " << quote(info.robot) << "\n";
  s << "scene: " << quote(info.scene) << "\n";
  s << "hand: {name: " << quote(info.hand_name) << ", digest: " << quote(info.hand_digest) << "}\n";
  s << "seed: " << info.seed << "\n";
  s << "result: " << quote(info.message) << "\n";
  s << "solutions:" << (r.solutions.empty() ? " []\n" : "\n");
  for (std::size_t i = 0; i < r.solutions.size(); ++i) {
    const SelectSolution& x = r.solutions[i];
    s << "  - solution: " << i << "\n";
    s << "    base: {index: " << x.base_index << ", x: " << num(x.base.x) << ", y: " << num(x.base.y)
      << ", yaw: " << num(x.base.yaw) << "}\n";
    s << "    mobile_base_pose: " << poseFlow(x.X_WM) << "\n";
    s << "    arm_base_pose: " << poseFlow(x.X_WA) << "\n";
    s << "    grasp: {rank: " << x.grasp_rank << ", index: " << x.grasp_index << ", frame_index: " << x.frame_index << "}\n";
    s << "    ik_branch: " << x.branch << "\n";
    s << "    palm_pose: " << poseFlow(x.X_WP) << "\n";
    s << "    flange_pose: " << poseFlow(x.X_WF) << "\n";
    s << "    arm_joints: " << jointsFlow(x.arm_joints) << "\n";
    s << "    hand_joints: " << jointsFlow(x.hand_joints) << "\n";
    s << "    clearance: {distance: " << num(x.clearance) << ", between: " << quote(x.clearance_between) << "}\n";
    s << "    joint_limit_margin: " << num(x.limit_margin) << "\n";
    s << "    ipopt_refined: " << (x.ipopt_refined ? "true" : "false") << "\n";
    if (x.approach_checked) {
      s << "    standoff:\n";
      s << "      palm_pose: " << poseFlow(x.X_WP_standoff) << "\n";
      s << "      flange_pose: " << poseFlow(x.X_WF_standoff) << "\n";
      s << "      arm_joints: " << jointsFlow(x.arm_joints_standoff) << "\n";
      s << "      hand_joints: " << jointsFlow(x.hand_joints_standoff) << "\n";
    }
  }
  return s.str();
}

std::string solutionsCsv(const SelectResult& r) {
  std::ostringstream s;
  s << "solution,base_index,base_x,base_y,base_yaw,grasp_rank,grasp_index,frame_index,ik_branch,"
       "palm_x,palm_y,palm_z,palm_qw,palm_qx,palm_qy,palm_qz,clearance,joint_limit_margin";
  // the stand-off's arm joints when every solution has one (the way in was checked)
  const bool standoff = !r.solutions.empty() &&
                        std::all_of(r.solutions.begin(), r.solutions.end(), [](const SelectSolution& x) { return x.approach_checked; });
  if (!r.solutions.empty()) {
    for (const auto& j : r.solutions.front().arm_joints) s << "," << csvField(j.first);
    for (const auto& j : r.solutions.front().hand_joints) s << "," << csvField(j.first);
    if (standoff)
      for (const auto& j : r.solutions.front().arm_joints_standoff) s << "," << csvField("standoff_" + j.first);
  }
  s << "\n";
  for (std::size_t i = 0; i < r.solutions.size(); ++i) {
    const SelectSolution& x = r.solutions[i];
    const Vec3 p = x.X_WP.translation();
    const Eigen::Vector4d q = wxyz(x.X_WP);
    s << i << "," << x.base_index << "," << num(x.base.x) << "," << num(x.base.y) << "," << num(x.base.yaw) << ","
      << x.grasp_rank << "," << x.grasp_index << "," << x.frame_index << "," << x.branch;
    for (int k = 0; k < 3; ++k) s << "," << num(p[k]);
    for (int k = 0; k < 4; ++k) s << "," << num(q[k]);
    s << "," << num(x.clearance) << "," << num(x.limit_margin);
    for (const auto& j : x.arm_joints) s << "," << num(j.second);
    for (const auto& j : x.hand_joints) s << "," << num(j.second);
    if (standoff)
      for (const auto& j : x.arm_joints_standoff) s << "," << num(j.second);
    s << "\n";
  }
  return s.str();
}

std::string summaryJson(const SelectResult& r, const SelectOutputInfo& info) {
  const SelectSummary& S = r.summary;
  nlohmann::ordered_json j;
  j["format"] = "graspselect-summary/1.1";
  j["selection"] = info.selection;
  j["grasps"] = info.grasps;
  j["robot"] = info.robot;
  j["scene"] = info.scene;
  j["seed"] = info.seed;
  j["result"] = info.message;
  j["solutions"] = r.solutions.size();
  j["bases"] = {{"sampled", S.bases_sampled}, {"in_collision", S.bases_in_collision},
                {"used", S.bases_sampled - S.bases_in_collision}};
  j["grasps_considered"] = {{"in_list", S.grasps_in_list}, {"tried", S.grasps_tried},
                            {"hand_in_collision", S.grasps_hand_in_collision}};
  j["candidates"] = {{"base_grasp_pairs", S.candidates}, {"unreachable", S.unreachable},
                     {"hand_vs_mobile_base", S.hand_vs_mobile_base}};
  j["configurations"] = {{"ik_branches", S.ik_branches}, {"joint_limits", S.joint_limits},
                         {"checked", S.configurations}, {"too_close", S.clearance},
                         {"collision_free", S.valid}, {"ipopt_refined", S.ipopt_refined},
                         {"ipopt_no_gain", S.ipopt_no_gain}, {"ipopt_blocked", S.ipopt_blocked}};
  j["approach"] = {{"grasps_without_motion", S.grasps_without_motion}, {"grasps_blocked", S.grasps_approach_blocked},
                   {"unreachable", S.approach_unreachable}, {"collisions", S.approach_collision}};
  j["failures_by_reason"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : S.reasons) j["failures_by_reason"][k] = v;
  j["collisions_by_obstacle"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : S.obstacles) j["collisions_by_obstacle"][k] = v;
  j["collisions_by_link"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : S.links) j["collisions_by_link"][k] = v;
  j["timing"] = {{"threads", S.threads}, {"seconds_total", S.seconds_total},
                 {"seconds_to_first_solution", S.seconds_to_first}, {"cpu_seconds_total", S.cpu_seconds_total},
                 {"cpu_seconds_to_first_solution", S.cpu_seconds_to_first}};
  // paths are bytes: one that is not UTF-8 is written with U+FFFD for its invalid bytes (JSON
  // holds text only), never an exception after the whole run
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

PlyMesh sceneMesh(const RobotModel& robot, const Scene& scene, const TriangleMesh& object_mesh,
                  const Pose& X_WO, const SelectSolution& s) {
  PlyMesh out;
  for (const Obstacle& o : scene.obstacles) appendShape(out, o.shape.mesh, o.X_WS, o.color);
  appendShape(out, object_mesh, X_WO, {230, 200, 60});
  appendShape(out, robot.footprint.mesh, s.X_WM * robot.X_MB, {70, 70, 80});
  const std::vector<Pose> X_WL = armLinkPoses(robot, s);
  for (std::size_t l = 0; l < X_WL.size(); ++l)
    for (const ArmShape& sh : robot.arm->links[l].shapes) appendShape(out, sh.mesh, X_WL[l] * sh.X_LS, {90, 140, 200});
  const HandModel& H = *robot.hand;
  HandData hd = makeHandData(H);
  forwardKinematics(H, hd, s.q_hand);
  for (std::size_t l = 0; l < H.links.size(); ++l)
    for (const LinkShape& sh : H.links[l].shapes)
      appendShape(out, sh.mesh, s.X_WP * hd.X_PL[l] * sh.X_LS, {200, 90, 80});
  return out;
}

}  // namespace graspgen
