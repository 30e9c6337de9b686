#include "graspgen/hand/kinematics.hpp"

namespace graspgen {

Pose jointMotion(const HandJoint& J, double v) {
  Pose M = Pose::Identity();
  switch (J.type) {
    case JointType::Revolute:
    case JointType::Continuous: M.linear() = Eigen::AngleAxisd(v, J.axis).toRotationMatrix(); break;
    case JointType::Prismatic: M.translation() = v * J.axis; break;
    case JointType::Fixed: break;
  }
  return M;
}

namespace {
inline void updateJoint(const HandModel& model, HandData& data, int j, const VecX& q) {
  const HandJoint& J = model.joints[static_cast<size_t>(j)];
  Pose& X_PJ = data.X_PJ[static_cast<size_t>(j)];
  X_PJ = data.X_PL[static_cast<size_t>(J.parent_link)] * J.X_parent_joint;
  data.X_PL[static_cast<size_t>(J.child_link)] = J.movable() ? X_PJ * jointMotion(J, jointValue(J, q)) : X_PJ;
}
}  // namespace

HandData makeHandData(const HandModel& model) {
  HandData d;
  d.X_PL.assign(model.links.size(), Pose::Identity());
  d.X_PJ.assign(model.joints.size(), Pose::Identity());
  forwardKinematics(model, d, model.q_rest);
  return d;
}

void forwardKinematics(const HandModel& model, HandData& data, const VecX& q) {
  data.X_PL[static_cast<size_t>(model.palm_link)] = Pose::Identity();
  for (size_t j = 0; j < model.joints.size(); ++j) updateJoint(model, data, static_cast<int>(j), q);
}

void fingerForwardKinematics(const HandModel& model, HandData& data, const VecX& q, int finger) {
  for (int j : model.fingers[static_cast<size_t>(finger)].fk_joints) updateJoint(model, data, j, q);
}

void fingerForwardKinematicsFrom(const HandModel& model, HandData& data, const VecX& q, int finger, size_t first) {
  const auto& fk = model.fingers[static_cast<size_t>(finger)].fk_joints;
  for (size_t k = first; k < fk.size(); ++k) updateJoint(model, data, fk[k], q);
}

Vec3 fingertipCentre(const HandModel& model, const HandData& data, int finger) {
  const Finger& F = model.fingers[static_cast<size_t>(finger)];
  return data.X_PL[static_cast<size_t>(F.tip_link)] * F.tip_offset;
}

Eigen::Matrix3Xd fingertipJacobian(const HandModel& model, const HandData& data, int finger) {
  const Finger& F = model.fingers[static_cast<size_t>(finger)];
  Eigen::Matrix3Xd Jac = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(F.joints.size()));
  const Vec3 p = fingertipCentre(model, data, finger);
  for (int j : F.chain) {
    const HandJoint& J = model.joints[static_cast<size_t>(j)];
    if (!J.dependsOnQ()) continue;
    const int a = J.actuated >= 0 ? J.actuated : J.mimic_source;
    const double m = J.actuated >= 0 ? 1.0 : J.mimic_multiplier;
    Eigen::Index col = -1;
    for (size_t k = 0; k < F.joints.size(); ++k)
      if (F.joints[k] == a) col = static_cast<Eigen::Index>(k);
    if (col < 0) continue;  // a chain joint the finger does not plan with (held at its value)
    const Pose& X_PJ = data.X_PJ[static_cast<size_t>(j)];
    const Vec3 axis = X_PJ.linear() * J.axis;
    if (J.type == JointType::Prismatic) Jac.col(col) += m * axis;
    else Jac.col(col) += m * axis.cross(p - X_PJ.translation());
  }
  return Jac;
}

}  // namespace graspgen
