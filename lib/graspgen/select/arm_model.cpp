#include "graspgen/select/arm_model.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "graspgen/core/error.hpp"
#include "graspgen/hand/urdf_reader.hpp"

namespace graspgen {

int ArmModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> ArmModel::jointNames() const {
  std::vector<std::string> names;
  for (const auto& j : joints) names.push_back(j.name);
  return names;
}

bool ArmModel::withinLimits(const VecX& q, double tol) const {
  for (int i = 0; i < nq(); ++i)
    if (!(q[i] >= joints[i].lower - tol && q[i] <= joints[i].upper + tol)) return false;
  return true;
}

std::shared_ptr<const ArmModel> loadArm(const std::string& urdf_path, const std::string& base_link,
                                        const std::string& flange_link) {
  // the hands' reader: the same parse, checks and mesh resolution (package://, file://)
  UrdfTree tree = readUrdfChain(urdf_path, base_link, flange_link, urdf_path, "base_link, flange_link");
  auto model = std::make_shared<ArmModel>();
  model->urdf_path = urdf_path;
  model->robot_name = tree.robot_name;
  for (std::size_t i = 0; i < tree.links.size(); ++i) {
    ArmLink link;
    link.name = tree.links[i].name;
    for (LinkShape& sh : tree.links[i].shapes) link.shapes.push_back(ArmShape{std::move(sh.geometry), sh.X_LS, std::move(sh.mesh)});
    if (i > 0) {
      const HandJoint& j = tree.joints[i - 1];
      const std::string where = "joint '" + j.name + "'";
      link.parent = static_cast<int>(i) - 1;
      link.X_PJ = j.X_parent_joint;
      link.body = model->links.back().body;
      if (!tree.mimic_of[i - 1].empty())
        throw Error(urdf_path, where, "expected independent arm joints, got a <mimic>", "remove the mimic from the arm chain");
      if (j.movable()) {
        ArmJoint aj;
        aj.name = j.name;
        aj.axis = j.axis;
        aj.prismatic = j.type == JointType::Prismatic;
        if (j.type == JointType::Continuous) {  // the arm IK unwraps these itself
          aj.lower = -std::numeric_limits<double>::infinity();
          aj.upper = std::numeric_limits<double>::infinity();
        } else {
          if (!(j.lower < j.upper))
            throw Error(urdf_path, where + " <limit>", "expected lower < upper", "give the joint a proper range");
          aj.lower = j.lower;
          aj.upper = j.upper;
        }
        aj.link = static_cast<int>(i);
        link.joint = static_cast<int>(model->joints.size());
        link.body += 1;
        model->joints.push_back(aj);
      }
    }
    model->links.push_back(std::move(link));
  }
  if (model->joints.empty())
    throw Error(urdf_path, "link '" + flange_link + "'",
                "expected movable joints between base_link and flange_link, got none",
                "check base_link and flange_link");
  return model;
}

ArmData makeArmData(const ArmModel& model) {
  ArmData d;
  d.X_BL.assign(model.links.size(), Pose::Identity());
  d.X_BJ.assign(model.links.size(), Pose::Identity());
  d.J.setZero(6, model.nq());
  return d;
}

void forwardKinematics(const ArmModel& model, ArmData& data, const VecX& q) {
  data.X_BL[0].setIdentity();
  data.X_BJ[0].setIdentity();
  for (std::size_t i = 1; i < model.links.size(); ++i) {
    const ArmLink& l = model.links[i];
    data.X_BJ[i] = data.X_BL[l.parent] * l.X_PJ;
    if (l.joint < 0) {
      data.X_BL[i] = data.X_BJ[i];
      continue;
    }
    const ArmJoint& j = model.joints[l.joint];
    Pose M = Pose::Identity();
    if (j.prismatic)
      M.translation() = j.axis * q[l.joint];
    else
      M.linear() = Eigen::AngleAxisd(q[l.joint], j.axis).toRotationMatrix();
    data.X_BL[i] = data.X_BJ[i] * M;
  }
}

void flangeJacobian(const ArmModel& model, ArmData& data) {
  const Vec3 p_F = data.X_BL.back().translation();
  for (const ArmJoint& j : model.joints) {
    const Pose& X = data.X_BJ[j.link];
    const Vec3 a = X.linear() * j.axis;
    const int c = static_cast<int>(&j - model.joints.data());
    if (j.prismatic) {
      data.J.block<3, 1>(0, c) = a;
      data.J.block<3, 1>(3, c).setZero();
    } else {
      data.J.block<3, 1>(0, c) = a.cross(p_F - X.translation());
      data.J.block<3, 1>(3, c) = a;
    }
  }
}

}  // namespace graspgen
