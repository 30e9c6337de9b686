#pragma once
// The selection file (config/mug_select.yaml): which grasp list, robot, scene, where the object
// stands, how bases are sampled, how many solutions, where outputs go.
#include <cstdint>
#include <string>

#include "graspgen/core/types.hpp"
#include "graspgen/select/select_options.hpp"

namespace graspgen {

struct SelectJob {
  std::string path;                 // the selection file
  std::string grasps, robot, scene; // resolved paths
  Pose X_WO = Pose::Identity();     // object frame in the world
  // the selection's keys: defaults of the selector (SelectOptions, select_options.hpp)
  RingSpec ring;
  int base_samples = SelectOptions{}.base_samples;
  int max_grasps = SelectOptions{}.max_grasps;  // grasps tried per base, best first (0 = all)
  std::uint64_t seed = SelectOptions{}.seed;
  int solutions = SelectOptions{}.solutions;    // solutions wanted in total
  int solutions_per_base = SelectOptions{}.solutions_per_base;  // at most this many from one base pose
  double clearance = SelectOptions{}.clearance;  // m: smallest gap robot vs scene, object and itself
  int threads = 0;                  // the file's own: 0 = every core (SelectOptions needs >= 1)
  std::string out_dir;              // resolved
  std::string out_name = "selection";  // NAME.yaml, NAME.csv, NAME.summary.json, NAME.scene.ply
};

// reads and validates a selection file (paths relative to it); throws Error naming key and line
SelectJob readSelectJob(const std::string& path);

}  // namespace graspgen
