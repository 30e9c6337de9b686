#pragma once
// The hand's view of the kinematic tree (kinematics/kinematic_tree.hpp): FK of all links or of one
// finger, the fingertip centre and its Jacobian. Const model, per-thread data.
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/kinematics/kinematic_tree.hpp"

namespace graspgen {

// per-thread scratch of the kinematics, palm frame; links that no joint moves are set once at creation
using HandData = TreeData;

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

}  // namespace graspgen
