#include "graspgen/hand/kinematics.hpp"

namespace graspgen {

HandData makeHandData(const HandModel& model) {
  HandData d = makeTreeData(model, model.links.size());
  forwardKinematics(model, d, model.q_rest);
  return d;
}

void forwardKinematics(const HandModel& model, HandData& data, const VecX& q) {
  data.X_PL[static_cast<size_t>(model.palm_link)] = Pose::Identity();
  forwardKinematics(static_cast<const KinematicTree&>(model), data, q);
}

void fingerForwardKinematics(const HandModel& model, HandData& data, const VecX& q, int finger) {
  forwardKinematics(model, data, q, model.fingers[static_cast<size_t>(finger)].fk_joints);
}

void fingerForwardKinematicsFrom(const HandModel& model, HandData& data, const VecX& q, int finger, size_t first) {
  forwardKinematics(model, data, q, model.fingers[static_cast<size_t>(finger)].fk_joints, first);
}

Vec3 fingertipCentre(const HandModel& model, const HandData& data, int finger) {
  const Finger& F = model.fingers[static_cast<size_t>(finger)];
  return data.X_PL[static_cast<size_t>(F.tip_link)] * F.tip_offset;
}

Eigen::Matrix3Xd fingertipJacobian(const HandModel& model, const HandData& data, int finger) {
  const Finger& F = model.fingers[static_cast<size_t>(finger)];
  Eigen::Matrix3Xd Jac = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(F.joints.size()));
  chainJacobian(model, data, F.chain, F.joints, fingertipCentre(model, data, finger), Jac);
  return Jac;
}

}  // namespace graspgen
