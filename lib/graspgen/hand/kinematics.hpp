#pragma once
// Forward kinematics and fingertip Jacobians (Pinocchio style: const model, per-thread data).
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

// per-thread scratch of the kinematics; links that no joint moves are set once at creation
struct HandData {
  std::vector<Pose> X_PL;  // [links] link poses in the palm frame
  std::vector<Pose> X_PJ;  // [joints] joint frames (before the joint motion) in the palm frame
};

// allocates the buffers and runs FK at q_rest (so static links are valid from the start)
HandData makeHandData(const HandModel& model);

// all links
void forwardKinematics(const HandModel& model, HandData& data, const VecX& q);
// only that finger's links (fast path); other links keep their poses
void fingerForwardKinematics(const HandModel& model, HandData& data, const VecX& q, int finger);
// the same from position `first` of the finger's fk_joints on: the joints before it keep the
// transforms the last FK gave them (when only joints from there on have changed since)
void fingerForwardKinematicsFrom(const HandModel& model, HandData& data, const VecX& q, int finger, size_t first);
// fingertip centre in the palm frame, after FK
Vec3 fingertipCentre(const HandModel& model, const HandData& data, int finger);
// 3 x finger.joints.size(): d(tip centre)/d(actuated q), couplings folded in; after FK
Eigen::Matrix3Xd fingertipJacobian(const HandModel& model, const HandData& data, int finger);

// pose of a joint's motion for value v (rotation about / translation along the joint axis)
Pose jointMotion(const HandJoint& joint, double v);

}  // namespace graspgen
