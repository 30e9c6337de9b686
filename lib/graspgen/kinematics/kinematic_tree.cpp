#include "graspgen/kinematics/kinematic_tree.hpp"

namespace graspgen {

Pose jointMotion(const TreeJoint& J, double v) {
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
inline void updateJoint(const KinematicTree& tree, TreeData& data, int j, const VecX& q) {
  const TreeJoint& J = tree.joints[static_cast<std::size_t>(j)];
  Pose& X_PJ = data.X_PJ[static_cast<std::size_t>(j)];
  X_PJ = data.X_PL[static_cast<std::size_t>(J.parent_link)] * J.X_parent_joint;
  data.X_PL[static_cast<std::size_t>(J.child_link)] = J.movable() ? X_PJ * jointMotion(J, jointValue(J, q)) : X_PJ;
}
}  // namespace

TreeData makeTreeData(const KinematicTree& tree, std::size_t links) {
  TreeData d;
  d.X_PL.assign(links, Pose::Identity());
  d.X_PJ.assign(tree.joints.size(), Pose::Identity());
  return d;
}

void forwardKinematics(const KinematicTree& tree, TreeData& data, const VecX& q) {
  for (std::size_t j = 0; j < tree.joints.size(); ++j) updateJoint(tree, data, static_cast<int>(j), q);
}

void forwardKinematics(const KinematicTree& tree, TreeData& data, const VecX& q, const std::vector<int>& joints,
                       std::size_t from) {
  for (std::size_t k = from; k < joints.size(); ++k) updateJoint(tree, data, joints[k], q);
}

void chainJacobian(const KinematicTree& tree, const TreeData& data, const std::vector<int>& chain,
                   const std::vector<int>& columns, const Vec3& p, Eigen::Ref<MatX> J) {
  const bool angular = J.rows() == 6;
  for (int j : chain) {
    const TreeJoint& T = tree.joints[static_cast<std::size_t>(j)];
    if (!T.dependsOnQ()) continue;
    const int a = T.actuated >= 0 ? T.actuated : T.mimic_source;
    const double m = T.actuated >= 0 ? 1.0 : T.mimic_multiplier;
    Eigen::Index col = -1;
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == a) col = static_cast<Eigen::Index>(k);
    if (col < 0) continue;  // a chain joint not planned with (held at its value)
    const Pose& X_PJ = data.X_PJ[static_cast<std::size_t>(j)];
    const Vec3 axis = X_PJ.linear() * T.axis;
    if (T.type == JointType::Prismatic) {
      J.block<3, 1>(0, col) += m * axis;
    } else {
      J.block<3, 1>(0, col) += m * axis.cross(p - X_PJ.translation());
      if (angular) J.block<3, 1>(3, col) += m * axis;
    }
  }
}

}  // namespace graspgen
