#pragma once
// The options of the workspace spheres (Algorithm 1, finger_workspace.hpp): plain values, so that
// the job (job/job_options.hpp) and `graspgen hand-info` take their defaults from here.
#include <cstdint>
#include <string>

namespace graspgen {

struct WorkspaceOptions {
  int k_max = 40;        // spheres per finger at most
  double r_min = 0.004;  // smallest sphere radius (m)
  int samples_per_joint = 0;  // 0: auto (about 64,000 interior points per finger)
  std::string cache_dir;      // "" = no cache
  int soundness_samples = 1000;
  std::uint64_t seed = 1;     // soundness sampling
};

}  // namespace graspgen
