#pragma once
// The hand as MJCF, written from urdfdom's parse of the URDF: one body per link below the palm
// link, a hinge or slide per movable joint, a position actuator per joint that no <mimic> drives,
// an equality constraint per mimic joint; collision geometry only (boxes, cylinders, spheres; a
// mesh becomes its convex hull, as every MuJoCo mesh geom does).
#include <map>
#include <string>
#include <vector>

#include "common.hpp"

namespace replay {

// joint gains (DexGraspBench's values, README.md); prismatic joints have no DexGraspBench value
struct JointGains {
  double kp = 5.0;             // N m / rad
  double force = 3.0;          // N m
  double damping = 0.05;       // N m s / rad
  double armature = 0.0002;    // kg m^2
  double frictionloss = 0.01;  // N m
  double kp_prismatic = 1000.0;      // N / m
  double force_prismatic = 20.0;     // N
  double damping_prismatic = 5.0;    // N s / m
};

struct HandJoint {
  std::string name;
  bool prismatic = false;
  bool limited = false;
  double lower = 0.0, upper = 0.0;
  std::string mimic_of;  // "" = actuated
  double multiplier = 1.0, offset = 0.0;
};

struct HandMjcf {
  std::string root_link;
  std::string assets;     // <mesh> elements
  std::string body;       // the palm body and its subtree (no joint on the palm)
  std::string equality;   // <joint> couplings of the mimic joints
  std::string actuators;  // <position> per actuated joint, named as the joint
  std::vector<HandJoint> joints;  // every movable joint, tree order
};

// package_paths: hand.yaml folders, then ROS_PACKAGE_PATH, then beside the URDF and its parents
HandMjcf handMjcf(const std::string& urdf_path, const std::string& palm_link,
                  const std::vector<std::string>& package_paths, const JointGains& gains);

}  // namespace replay
