#pragma once
// graspgen export --format dexgraspbench: the arrays DexGraspBench (BODex, ICRA 2025) replays
// open-loop, per grasp: the hand as [x, y, z, qw, qx, qy, qz, joints...] at the pre-grasp, the
// grasp and the squeeze; the object by scale, pose and path. The .npy files (a pickled dict) are
// written by the Python module (graspgen.export, numpy); the layout and its sources:
// lib/graspgen/io/format/exports.md.
#include <string>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

struct DexGraspBenchArrays {
  double obj_scale = 1.0;                   // the list's object scale
  std::vector<double> obj_pose;             // 7: the object at the origin, [x, y, z, qw, qx, qy, qz]
  std::string obj_path;                     // the object (a MeshProcess folder for the benchmark)
  std::string hand;                         // the list's hand name
  std::vector<std::string> joint_names;     // the hand's joints, in the order of the list's joints
  std::vector<int> ranks;                   // per grasp
  // per grasp (rows), 7 + joints columns: the palm (hand root link) pose in the object frame, then the joints
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> pregrasp_qpos, grasp_qpos, squeeze_qpos;
};

// the arrays of every grasp; obj_path "" = the list's object mesh. A grasp without a planned
// motion is refused: throws Error naming `path` (the list) and the grasp, with the fix
// "regenerate the list with the planner's motions"
DexGraspBenchArrays dexGraspBenchArrays(const GraspList& list, const std::string& path, const std::string& obj_path = "");

}  // namespace graspgen
