#pragma once
// The selector's options (selectGrasps, selector.hpp) and the base ring: plain values, so that the
// selection file (select_job.hpp) takes its defaults from here.
#include <atomic>
#include <cstdint>

namespace graspgen {

enum class YawPolicy { FaceObject, Random };

// base poses (x, y, yaw of the mobile base frame) sampled in an annulus around the object
struct RingSpec {
  double inner_radius = 0.5, outer_radius = 1.1;  // m, around the object position (x, y)
  double base_height = 0.0;                       // z of the mobile base frame (floor)
  YawPolicy yaw = YawPolicy::FaceObject;          // face_object: base x axis towards the object
  double yaw_jitter = 0.0;                        // rad, face_object: yaw + uniform[-j, j]
};

struct SelectOptions {
  RingSpec ring;
  int base_samples = 50;
  int max_grasps = 0;           // 0 = all
  std::uint64_t seed = 1;
  int solutions = 5;
  int solutions_per_base = 1;
  // a collision-free configuration is kept only when its exact clearance (robotClearance: robot
  // vs scene, object and itself; FCL distance queries) is at least this (m)
  double clearance = 0.002;
  // the way in (grasps with a motion: list format /3): the hand and the arm are checked along the
  // stand-off, the straight approach and the close at steps of at most approach_step (m; 0: the
  // way in is not checked); between two steps no arm joint may move more than approach_joint_step
  // (rad, or m), so that the arm follows the straight line without flipping its branch
  double approach_step = 0.01;
  double approach_joint_step = 0.2;
  int threads = 1;              // >= 1
  // set by another thread: selectGrasps throws Cancelled within a (base, grasp) pair (core/error.hpp)
  const std::atomic<bool>* cancel = nullptr;
};

}  // namespace graspgen
