#pragma once
// The whole robot of the online phase: mobile base (a footprint box on the floor), the arm on it,
// the hand on the arm flange. Read from a robot description YAML (config/robots/ur5_sah.yaml).
// Separate files (arm URDF + hand.yaml) rather than one combined URDF: the hand is the same
// model graspgen planned with (same file, same digest), so a grasp list can be matched to the
// robot's hand exactly, and the arm chain stays a plain chain the closed-form IK can verify.
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "graspgen/hand/hand_model.hpp"
#include "graspgen/select/arm_ik.hpp"
#include "graspgen/select/arm_model.hpp"
#include "graspgen/select/shape_geometry.hpp"

namespace graspgen {

struct RobotModel {
  std::string path;                              // robot description file
  std::shared_ptr<const ArmModel> arm;
  ArmIkConfig ik;
  std::shared_ptr<const HandModel> hand;
  Pose X_FP = Pose::Identity();                  // palm (hand root) in the arm flange frame
  ShapeGeometry footprint;                       // mobile base box, footprint frame
  Pose X_MB = Pose::Identity();                  // footprint box in the mobile base frame M
  Pose X_MA = Pose::Identity();                  // arm base_link in M (its z: arm base height)
  std::set<std::pair<std::string, std::string>> allowed;  // link pairs never checked (sorted names)
  double reach = 0.0;  // upper bound of |flange - first joint| over all configurations (m)
  bool allowedPair(const std::string& a, const std::string& b) const {
    return allowed.count(a < b ? std::make_pair(a, b) : std::make_pair(b, a)) > 0;
  }
};

// reads the robot description; the UR closed form is checked against the URDF chain.
//   arm: {urdf, base_link, flange_link, ik: ur | numeric | ipopt (> 6 joints: DLS, then Ipopt
//         away from the joint limits), dh: [d1, a2, a3, d4, d5, d6],
//         numeric_solutions: distinct numeric IK solutions per pose (default 4)}
//   hand: {yaml, mount: {position, rpy | rpy_deg | quaternion}}
//   mobile_base: {footprint: {size, position, rpy...}, arm_mount: {position, rpy...}}
//   allowed_collisions: {LINK: [LINK or mobile_base, ...]}  (arm-arm, arm-hand, arm-mobile base)
std::shared_ptr<const RobotModel> loadRobot(const std::string& path);

}  // namespace graspgen
