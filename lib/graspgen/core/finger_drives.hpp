#pragma once
// The fingers' position drives, as one set of numbers: the shake drives the joints with them
// (physics/shake_options.hpp), and the planner's squeeze posture (grasp/motion/motion_options.hpp)
// is computed for the softer gain of DexGraspBench's hands (the dexgraspbench shake preset's).
// Here because grasp/ may not include physics/.
namespace graspgen {

struct FingerDrives {
  static constexpr double stiffness = 10.0;         // N m/rad: joint spring of every revolute finger joint
  static constexpr double stiffness_linear = 1000.0;  // N/m: the same for a prismatic joint
  static constexpr double squeeze_force = 5.0;      // N per touching finger (contact)
  // N: the most a prismatic finger drive (a parallel gripper's) pushes with. The low end of the
  // common grippers' grip force (Robotiq 2F-85: 20-235 N; Franka Hand: 70 N continuous)
  static constexpr double max_force = 20.0;
  // N m/rad: DexGraspBench's position actuators (its assets/hand README: kp 5 for every joint)
  static constexpr double dexgraspbench_stiffness = 5.0;
};

}  // namespace graspgen
