#pragma once
// The selection file (config/mug_select.yaml): which grasp list, robot, scene, where the object
// stands, how bases are sampled, how many solutions, where outputs go.
#include <cstdint>
#include <string>

#include "graspgen/core/types.hpp"
#include "graspgen/select/select_options.hpp"

namespace graspgen {

// the selection's keys are the selector's options themselves (SelectOptions, select_options.hpp:
// ring, base_samples, max_grasps, seed, solutions, solutions_per_base, clearance, threads), their
// defaults the selector's; threads is the file's own: 0 = every core (SelectOptions needs >= 1).
// Each key is a row of selectKeys() (select_keys.hpp), which drives the reader.
struct SelectJob : SelectOptions {
  SelectJob() { threads = 0; }
  std::string path;                 // the selection file
  std::string grasps, robot, scene; // resolved paths
  Pose X_WO = Pose::Identity();     // object frame in the world
  std::string out_dir;              // resolved
  std::string out_name = "selection";  // NAME.yaml, NAME.csv, NAME.summary.json, NAME.scene.ply
};

// reads and validates a selection file (paths relative to it); throws Error naming key and line
SelectJob readSelectJob(const std::string& path);
// the same from text, read as if it were the file at path (tests)
SelectJob readSelectJobText(const std::string& text, const std::string& path);

}  // namespace graspgen
