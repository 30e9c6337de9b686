// graspgen._graspgen: selection (_select: runSelection, writing its outputs like graspselect).
#include <filesystem>

#include "bindings.hpp"
#include "graspgen/select/select_run.hpp"

namespace graspgen::python {
namespace {

namespace fs = std::filesystem;

// every field of a solution (lib/graspgen/io/format/selection_format.md), in the YAML's order
py::dict solutionDict(const SelectSolution& s) {
  py::dict d;
  d["base_index"] = s.base_index;
  d["base"] = py::make_tuple(s.base.x, s.base.y, s.base.yaw);
  d["base_pose"] = poseMatrix(s.X_WM);
  d["arm_base_pose"] = poseMatrix(s.X_WA);
  d["grasp_rank"] = s.grasp_rank;
  d["grasp_index"] = s.grasp_index;
  d["frame"] = s.frame_index;
  d["branch"] = s.branch;
  d["palm_pose"] = poseMatrix(s.X_WP);
  d["flange_pose"] = poseMatrix(s.X_WF);
  d["arm_joints"] = byName(s.arm_joints);
  d["hand_joints"] = byName(s.hand_joints);
  d["clearance"] = s.clearance;
  d["clearance_between"] = s.clearance_between;
  d["joint_limit_margin"] = s.limit_margin;
  d["ipopt_refined"] = s.ipopt_refined;
  d["seconds"] = s.seconds;
  d["cpu_seconds"] = s.cpu_seconds;
  return d;
}

// what was tried and why candidates failed, field by field
py::dict summaryDict(const SelectSummary& S) {
  py::dict summary;
  summary["bases_sampled"] = S.bases_sampled;
  summary["bases_in_collision"] = S.bases_in_collision;
  summary["grasps_in_list"] = S.grasps_in_list;
  summary["grasps_tried"] = S.grasps_tried;
  summary["grasps_hand_in_collision"] = S.grasps_hand_in_collision;
  summary["candidates"] = S.candidates;
  summary["unreachable"] = S.unreachable;
  summary["hand_vs_mobile_base"] = S.hand_vs_mobile_base;
  summary["ik_branches"] = S.ik_branches;
  summary["joint_limits"] = S.joint_limits;
  summary["configurations"] = S.configurations;
  summary["too_close"] = S.clearance;
  summary["valid"] = S.valid;
  summary["ipopt_refined"] = S.ipopt_refined;
  summary["ipopt_no_gain"] = S.ipopt_no_gain;
  summary["ipopt_blocked"] = S.ipopt_blocked;
  summary["reasons"] = S.reasons;
  summary["obstacles"] = S.obstacles;
  summary["links"] = S.links;
  summary["threads"] = S.threads;
  summary["seconds_total"] = S.seconds_total;
  summary["seconds_to_first"] = S.seconds_to_first;
  summary["cpu_seconds_total"] = S.cpu_seconds_total;
  summary["cpu_seconds_to_first"] = S.cpu_seconds_to_first;
  return summary;
}

}  // namespace

void registerSelect(py::module_& m) {
  m.def("_select", [](const std::string& path, py::object threads, py::object seed, py::object out) {
        SelectOverrides ov;
        if (!threads.is_none()) ov.threads = threads.cast<int>();
        if (!seed.is_none()) ov.seed = seed.cast<std::uint64_t>();
        if (!out.is_none()) ov.out_dir = fs::absolute(py::str(out).cast<std::string>()).lexically_normal().string();
        SelectRunReport r = interruptible([&](const std::atomic<bool>* cancel) { return runSelection(path, ov, cancel); });
        py::list sols;
        for (const auto& s : r.result.solutions) sols.append(solutionDict(s));
        py::dict res;
        res["solutions"] = sols;
        res["summary"] = summaryDict(r.result.summary);
        res["message"] = r.message;
        res["outputs"] = r.outputs;
        return res;
      });
}

}  // namespace graspgen::python
