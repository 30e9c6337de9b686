#pragma once
// graspgen export --format moveit: a list's grasps as a YAML list of moveit_msgs/Grasp messages
// (ROS 2 field names), read by e.g. `yaml.safe_load` and a message converter. How the list's
// motion maps onto the message: lib/graspgen/io/format/exports.md.
#include <string>

#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

struct MoveitExportOptions {
  std::string frame_id = "object";  // the object's frame (and collision object id) in the planning scene
  double posture_seconds = 1.0;     // time_from_start of each posture point (s, > 0)
  double min_fraction = 1.0;        // GripperTranslation.min_distance = this x desired_distance, in [0, 1]
};

// the text of every grasp of `list` as moveit_msgs/Grasp (best first). A grasp without a planned
// motion is refused: throws Error naming `path` (the list) and the grasp, with the fix "regenerate
// the list with the planner's motions"
std::string moveitGraspsYaml(const GraspList& list, const std::string& path, const MoveitExportOptions& options = {});

}  // namespace graspgen
