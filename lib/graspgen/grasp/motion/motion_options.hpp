#pragma once
// The options of the motion stage (grasp/motion/plan_motion.hpp): plain values, so that the job
// (job/job_options.cpp, motion.*) takes its defaults from here.
#include "graspgen/core/finger_drives.hpp"

namespace graspgen {

struct MotionOptions {
  bool plan = true;                // false: no motion is planned, no grasp dropped for want of one
  double clearance = 0.01;         // m: every link of the pre-grasp posture is at least this far from the object
  double approach_distance = 0.1;  // m: stand-off -> pre-grasp palm pose
  double retreat_distance = 0.1;   // m: the way out, joints at the grasp
  double squeeze_force = FingerDrives::squeeze_force;  // N: the most normal force of a contact (balanced forces)
  // joint stiffness of the position-controlled fingers the squeeze posture is planned for:
  // DexGraspBench's position actuators (kp 5, the softest controller the lists are known to be
  // replayed on), half the shake's drives (FingerDrives::stiffness), where the posture presses
  // twice as hard. Planned for the shake's 10, a kp-5 hand pressed half the force: the
  // independent replay held 13 of the Barrett capsule's first 30, 29 planned for 5
  double stiffness = FingerDrives::dexgraspbench_stiffness;  // N m/rad, revolute joints
  double stiffness_linear = FingerDrives::stiffness_linear;  // N/m, prismatic joints
};

}  // namespace graspgen
