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
  // N m/rad: DexGraspBench's position actuators (its assets/hand README: kp 5 for every joint)
  static constexpr double dexgraspbench_stiffness = 5.0;
};

}  // namespace graspgen
