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

namespace {
// the q-space view of movable URDF joint j, which moves link `link`
ArmJoint armJoint(const HandJoint& j, int link, const std::string& urdf_path) {
  ArmJoint aj;
  aj.name = j.name;
  aj.prismatic = j.type == JointType::Prismatic;
  if (j.type == JointType::Continuous) {  // the arm IK unwraps these itself
    aj.lower = -std::numeric_limits<double>::infinity();
    aj.upper = std::numeric_limits<double>::infinity();
  } else {
    if (!(j.lower < j.upper))
      throw Error(urdf_path, "joint '" + j.name + "' <limit>", "expected lower < upper", "give the joint a proper range");
    aj.lower = j.lower;
    aj.upper = j.upper;
  }
  aj.link = link;
  return aj;
}
}  // namespace

Pose firstJointFrame(const ArmModel& model, Pose X) {
  for (int l = 1; l <= model.joints.front().link; ++l) X = X * model.tree.joints[static_cast<std::size_t>(l - 1)].X_parent_joint;
  return X;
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
    link.shapes = std::move(tree.links[i].shapes);
    if (i > 0) {
      HandJoint j = tree.joints[i - 1];
      link.body = model->links.back().body;
      if (!tree.mimic_of[i - 1].empty())
        throw Error(urdf_path, "joint '" + j.name + "'", "expected independent arm joints, got a <mimic>", "remove the mimic from the arm chain");
      if (j.movable()) {
        j.actuated = static_cast<int>(model->joints.size());
        link.joint = j.actuated;
        link.body += 1;
        model->joints.push_back(armJoint(j, static_cast<int>(i), urdf_path));
      }
      model->chain.push_back(static_cast<int>(model->tree.joints.size()));
      model->tree.joints.push_back(j);
    }
    model->links.push_back(std::move(link));
  }
  for (int c = 0; c < model->nq(); ++c) model->columns.push_back(c);
  if (model->joints.empty())
    throw Error(urdf_path, "link '" + flange_link + "'",
                "expected movable joints between base_link and flange_link, got none",
                "check base_link and flange_link");
  return model;
}

ArmData makeArmData(const ArmModel& model) {
  ArmData d;
  static_cast<TreeData&>(d) = makeTreeData(model.tree, model.links.size());
  d.J.setZero(6, model.nq());
  return d;
}

void forwardKinematics(const ArmModel& model, ArmData& data, const VecX& q) {
  data.X_PL[0].setIdentity();
  forwardKinematics(model.tree, data, q);
}

void flangeJacobian(const ArmModel& model, ArmData& data) {
  data.J.setZero();
  chainJacobian(model.tree, data, model.chain, model.columns, data.X_PL.back().translation(), data.J);
}

}  // namespace graspgen
