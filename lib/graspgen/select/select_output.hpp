#pragma once
// What graspselect writes: the solutions as YAML and CSV (exact numbers, fixed order), a summary
// of what was tried and why candidates failed (JSON), and a scene export of one solution (PLY).
#include <string>

#include "graspgen/io/ply_writer.hpp"
#include "graspgen/select/selector.hpp"

namespace graspgen {

// names written into the outputs
struct SelectOutputInfo {
  std::string selection, grasps, robot, scene;  // input paths
  std::string hand_name, hand_digest;
  std::uint64_t seed = 0;
  std::string message;  // one-line verdict ("3 solutions", "no solution: ...")
};

// solutions as YAML: base pose, arm base, grasp rank/frame, IK branch, palm pose, joints by name
std::string solutionsYaml(const SelectResult& result, const SelectOutputInfo& info);
// one row per solution; arm then hand joint columns by name
std::string solutionsCsv(const SelectResult& result);
// counts per stage and reason, per obstacle and per link; timings under "timing"
std::string summaryJson(const SelectResult& result, const SelectOutputInfo& info);
// a one-line explanation of the result (why nothing was found when nothing was)
std::string verdict(const SelectResult& result);

// the robot at solution s with the hand, object and obstacles as one coloured mesh
PlyMesh sceneMesh(const RobotModel& robot, const Scene& scene, const TriangleMesh& object_mesh,
                  const Pose& X_WO, const SelectSolution& s);

}  // namespace graspgen
