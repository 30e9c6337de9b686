#pragma once
// The online phase (paper 3.7): sample mobile-base poses in a ring around the object; for each
// base and each grasp of the list, best first: palm pose X_WP = X_WO X_OP, flange pose
// X_WF = X_WP X_PF, arm IK (every branch), then joint limits and collisions. Parallel over bases;
// the result is merged in a fixed order (base index, grasp rank, IK branch), so it does not
// depend on the thread count.
#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graspgen/io/grasp_list.hpp"
#include "graspgen/select/base_ring.hpp"
#include "graspgen/select/select_options.hpp"
#include "graspgen/select/select_result.hpp"
#include "graspgen/select/robot.hpp"
#include "graspgen/select/scene.hpp"

namespace graspgen {

struct SelectProblem {
  std::shared_ptr<const RobotModel> robot;
  const Scene* scene = nullptr;
  const GraspList* grasps = nullptr;
  std::string grasps_path;       // for messages
  ShapeGeometry object;          // object frame (the grasp list's frame)
  Pose X_WO = Pose::Identity();  // object in the world
};

// runs the selection; throws Error when a grasp lacks a hand joint of the robot's hand
SelectResult selectGrasps(const SelectProblem& problem, const SelectOptions& options);

// arm link poses in the world for a solution (for exports and re-checks) [arm links]
std::vector<Pose> armLinkPoses(const RobotModel& robot, const SelectSolution& s);

}  // namespace graspgen
