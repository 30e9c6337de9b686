#pragma once
// The arm: a serial chain of URDF links from base_link to flange_link, the same kinematic tree as
// a hand's (kinematics/kinematic_tree.hpp) with one column per movable joint (Pinocchio style: an
// immutable model loaded once and shared by threads; scratch buffers live in ArmData).
#include <fcl/fcl.h>

#include <memory>
#include <string>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/kinematics/kinematic_tree.hpp"
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

// one collision shape of an arm link: the hand's shape type (geometry, pose in the link, drawing,
// and the witness point the inside test of a buried shape uses)
using ArmShape = LinkShape;

// one link of the chain; link 0 is base_link, the last is flange_link; tree joint i - 1 moves link i
struct ArmLink {
  std::string name;
  int joint = -1;                   // index into ArmModel::joints, -1 for a fixed joint
  int body = 0;                     // movable joints between the base and this link
  std::vector<ArmShape> shapes;     // collision shapes (may be empty)
};

// one movable joint of the chain, in chain order: q[i] is the value of joints[i]
struct ArmJoint {
  std::string name;
  bool prismatic = false;     // revolute otherwise (continuous = revolute with +-inf limits)
  double lower = 0.0, upper = 0.0;
  int link = -1;              // the link this joint moves (tree joint link - 1)
};

struct ArmModel {
  std::string urdf_path;            // as loaded (for messages)
  std::string robot_name;
  std::vector<ArmLink> links;       // [nl] base_link ... flange_link
  std::vector<ArmJoint> joints;     // [nq] movable joints, base to flange
  KinematicTree tree;               // [nl - 1] every URDF joint of the chain (joint i moves link i + 1)
  std::vector<int> chain;           // 0 .. nl - 2: the tree joints, base to flange
  std::vector<int> columns;         // 0 .. nq - 1: the Jacobian's columns
  int nq() const { return static_cast<int>(joints.size()); }
  // index of a chain link by name, -1 when absent
  int linkIndex(const std::string& name) const;
  std::vector<std::string> jointNames() const;
  // true when q is within every joint limit (tolerance tol)
  bool withinLimits(const VecX& q, double tol = 1e-12) const;
};

// loads the chain base_link -> flange_link of a URDF; shapes: box, cylinder, sphere, mesh (via
// loadMesh, with the URDF scale). Links hanging off the chain are ignored. Throws Error naming the
// file and the element: unreadable URDF, missing links, flange not below base, bad limits.
std::shared_ptr<const ArmModel> loadArm(const std::string& urdf_path, const std::string& base_link,
                                        const std::string& flange_link);

// the frame of the first movable joint at any q: X times the fixed joint origins before it
Pose firstJointFrame(const ArmModel& model, Pose X = Pose::Identity());

// per-thread scratch: link poses (X_PL [nl], base frame; X_PJ [nl - 1] joint frames), Jacobian
struct ArmData : TreeData {
  MatX J;                   // [6 x nq] flange Jacobian (linear rows 0-2, angular 3-5), base frame
};

ArmData makeArmData(const ArmModel& model);
// fills data.X_PL and data.X_PJ for joint values q [nq]
void forwardKinematics(const ArmModel& model, ArmData& data, const VecX& q);
// flange pose in the base frame (call forwardKinematics first)
inline const Pose& flangePose(const ArmData& data) { return data.X_PL.back(); }
// geometric Jacobian of the flange origin, base frame (call forwardKinematics first)
void flangeJacobian(const ArmModel& model, ArmData& data);

}  // namespace graspgen
