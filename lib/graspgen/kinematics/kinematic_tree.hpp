#pragma once
// The kinematic tree of hands and arms alike (Pinocchio style: an immutable model of URDF joints,
// per-thread data with the poses). One FK and one Jacobian serve the fingers (a point on a tip
// link, 3 rows) and the arm (the flange, 6 rows); the iterative IK over them is in
// damped_least_squares.hpp, the closed forms (UR arms, planar fingers) sit beside it as
// specialisations tried first (select/arm_ik, hand/finger_ik).
#include <string>
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

// URDF joint types that the model supports (floating and planar joints are rejected)
enum class JointType { Revolute, Continuous, Prismatic, Fixed };

// one URDF joint; its value is q[actuated], or m*q[mimic_source]+o, or fixed_value
struct TreeJoint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1, child_link = -1;
  Pose X_parent_joint = Pose::Identity();  // joint frame in the parent link frame (URDF origin)
  Vec3 axis = Vec3::UnitX();               // unit, joint frame
  double lower = 0, upper = 0;             // limits (Continuous: -pi..pi)
  int actuated = -1;                       // index into q, -1 for fixed or mimic joints
  int mimic_source = -1;                   // actuated index this joint follows, -1 if none
  double mimic_multiplier = 1, mimic_offset = 0;  // value = m*q[src]+o
  double fixed_value = 0;  // value when neither actuated nor mimic (URDF fixed: 0; hand.yaml fixed_joints)
  bool movable() const { return type != JointType::Fixed; }  // a non-fixed URDF joint
  bool dependsOnQ() const { return actuated >= 0 || mimic_source >= 0; }
};

// the joints of a tree in topological order (a joint's parent link is the root or the child of an
// earlier joint); links are numbered by the model that owns them, the root's pose is the identity
struct KinematicTree {
  std::vector<TreeJoint> joints;
};

// per-thread poses, in the root frame (the palm of a hand, the base of an arm)
struct TreeData {
  std::vector<Pose> X_PL;  // [links] link poses
  std::vector<Pose> X_PJ;  // [joints] joint frames (before the joint motion)
};

// value of joint j for actuated values q (couplings and fixed values applied)
inline double jointValue(const TreeJoint& j, const VecX& q) {
  if (j.actuated >= 0) return q[j.actuated];
  if (j.mimic_source >= 0) return j.mimic_multiplier * q[j.mimic_source] + j.mimic_offset;
  return j.fixed_value;
}

// pose of a joint's motion for value v (rotation about / translation along the joint axis)
Pose jointMotion(const TreeJoint& joint, double v);

// identity poses for `links` links and the tree's joints (call forwardKinematics next)
TreeData makeTreeData(const KinematicTree& tree, std::size_t links);
// every joint, root to leaves
void forwardKinematics(const KinematicTree& tree, TreeData& data, const VecX& q);
// only joints[from..] of the given topological subset (one finger's joints, say): the others
// keep the poses the last FK gave them (valid when only these joints changed since)
void forwardKinematics(const KinematicTree& tree, TreeData& data, const VecX& q, const std::vector<int>& joints,
                       std::size_t from = 0);

// the Jacobian of point p (root frame, moving with the end of `chain`) after FK: column k is the
// derivative by q[columns[k]], couplings folded in (a mimic joint adds multiplier x its column);
// rows 0-2 linear velocity, rows 3-5 (when J has 6 rows) angular velocity. Chain joints that
// depend on no listed column are held. J must be zero on entry (3 or 6 x columns.size()).
void chainJacobian(const KinematicTree& tree, const TreeData& data, const std::vector<int>& chain,
                   const std::vector<int>& columns, const Vec3& p, Eigen::Ref<MatX> J);

}  // namespace graspgen
