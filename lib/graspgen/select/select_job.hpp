#pragma once
// The selection file (config/mug_select.yaml): which grasp list, robot, scene, where the object
// stands, how bases are sampled, how many solutions, where outputs go.
#include <cstdint>
#include <string>

#include "graspgen/core/types.hpp"

namespace graspgen {

enum class YawPolicy { FaceObject, Random };

// base poses (x, y, yaw of the mobile base frame) sampled in an annulus around the object
struct RingSpec {
  double inner_radius = 0.5, outer_radius = 1.1;  // m, around the object position (x, y)
  double base_height = 0.0;                       // z of the mobile base frame (floor)
  YawPolicy yaw = YawPolicy::FaceObject;          // face_object: base x axis towards the object
  double yaw_jitter = 0.0;                        // rad, face_object: yaw + uniform[-j, j]
};

struct SelectJob {
  std::string path;                 // the selection file
  std::string grasps, robot, scene; // resolved paths
  Pose X_WO = Pose::Identity();     // object frame in the world
  RingSpec ring;
  int base_samples = 50;
  int max_grasps = 0;               // grasps tried per base, best first (0 = all)
  std::uint64_t seed = 1;
  int solutions = 5;                // solutions wanted in total
  int solutions_per_base = 1;       // at most this many from one base pose
  double clearance = 0.002;         // m: smallest gap robot vs scene, object and itself
  int threads = 0;                  // 0 = every core
  std::string out_dir;              // resolved
  std::string out_name = "selection";  // NAME.yaml, NAME.csv, NAME.summary.json, NAME.scene.ply
};

// reads and validates a selection file (paths relative to it); throws Error naming key and line
SelectJob readSelectJob(const std::string& path);

}  // namespace graspgen
