#pragma once
// The way in of a grasp in the world (issue 22): the list's stand-off, straight approach and close
// (GraspMotion, io/grasp_list.hpp) as palm poses with hand joints, one step every `step` metres.
// The selector checks the hand along them against the scene (and, before the close, the object)
// once per grasp, and walks the arm along them per base (selector.cpp).
#include <string>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

struct ApproachStep {
  Pose X_WP = Pose::Identity();          // palm in the world
  VecX q_hand;                           // [hand nq] actuated joints
  bool closing = false;                  // on the close (the fingers may touch the object near its end)
  std::vector<std::vector<Pose>> X_WS;   // hand shapes in the world (filled by the hand check)
};

// the hand's actuated joints from joints by name (a grasp's joints, its pre-grasp), each within the
// hand's limits; throws Error(path, where) naming the missing or out-of-range joint
VecX actuatedJoints(const HandModel& H, const std::vector<std::pair<std::string, double>>& named, const std::string& path,
                    const std::string& where);

// stand-off first, then towards the grasp; the grasp pose itself is not a step. Empty when the
// grasp has no motion or step <= 0. Throws Error(path) when the pre-grasp lacks an actuated joint
// of the hand or puts one outside its limits.
std::vector<ApproachStep> approachSteps(const HandModel& H, const Grasp& g, const VecX& q_grasp, const Pose& X_WO,
                                        double step, const std::string& path);

}  // namespace graspgen
