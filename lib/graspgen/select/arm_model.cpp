#include "graspgen/select/arm_model.hpp"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"
#include "graspgen/hand/urdf_reader.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/select/shape_geometry.hpp"

namespace graspgen {
namespace {

Pose toPose(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  X.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  X.linear() = Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized()
                   .toRotationMatrix();
  return X;
}

ArmShape makeShape(const std::string& urdf, const std::string& link, const urdf::Collision& c) {
  if (!c.geometry)
    throw Error(urdf, "link '" + link + "' <collision>", "expected a <geometry>, got none");
  ShapeGeometry g;
  const std::string where = "link '" + link + "' <collision>";
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      const Vec3 s(b.dim.x, b.dim.y, b.dim.z);
      if (!(s.minCoeff() > 0)) throw Error(urdf, where, "expected box sides > 0", "fix the <box size>");
      g = boxShape(s);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      if (!(y.radius > 0 && y.length > 0))
        throw Error(urdf, where, "expected cylinder radius and length > 0", "fix the <cylinder>");
      g = cylinderShape(y.radius, y.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*c.geometry);
      if (!(s.radius > 0)) throw Error(urdf, where, "expected sphere radius > 0", "fix the <sphere>");
      g = sphereShape(s.radius);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      // the hands' resolver: package:// and file:// work for arms too
      LoadedMesh loaded = loadMesh(resolveUrdfMesh(m.filename, urdf, "link '" + link + "' <mesh>"));
      const Vec3 scale(m.scale.x, m.scale.y, m.scale.z);
      if (!scale.allFinite() || !(scale.cwiseAbs().minCoeff() > 0))
        throw Error(urdf, where, "expected a finite, non-zero <mesh scale>", "fix the scale (e.g. 0.001 for millimetres)");
      for (auto& v : loaded.mesh.vertices) v = v.cwiseProduct(scale);
      if (scale.prod() < 0)  // a mirroring scale flips the triangle orientation
        for (auto& t : loaded.mesh.triangles) std::swap(t[1], t[2]);
      g = meshShape(loaded.mesh);
      break;
    }
  }
  ArmShape s;
  s.geometry = g.geometry;
  s.mesh = std::move(g.mesh);
  s.X_LS = toPose(c.origin);
  return s;
}

}  // namespace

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
  // a folder, FIFO or device is refused before it is opened
  const std::string xml = readInputFile(urdf_path, "an arm URDF file", kMaxUrdfBytes);
  refuseUrdfJointCycles(xml, urdf_path);
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf)
    throw Error(urdf_path, "", "expected a valid URDF, the urdfdom parser rejected it",
                "check the XML: every revolute joint needs a <limit>, links and joints unique names");
  if (!urdf->getLink(base_link))
    throw Error(urdf_path, "base_link", "expected a link named '" + base_link + "', got none",
                "name an existing link as base_link in the robot file");
  if (!urdf->getLink(flange_link))
    throw Error(urdf_path, "flange_link", "expected a link named '" + flange_link + "', got none",
                "name an existing link as flange_link in the robot file");

  // walk up from the flange to the base
  std::vector<urdf::LinkConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr l = urdf->getLink(flange_link); l; l = l->getParent()) {
    chain.push_back(l);
    if (l->name == base_link) break;
    // a joint whose child is an ancestor makes the walk up endless
    if (chain.size() > urdf->links_.size())
      throw Error(urdf_path, "link '" + flange_link + "'", "the joints above it form a cycle (a child is its own ancestor)",
                  "remove the joint that closes the cycle");
  }
  if (chain.back()->name != base_link)
    throw Error(urdf_path, "link '" + flange_link + "'",
                "expected flange_link below base_link in the tree, got no path from '" + base_link +
                    "' to it", "pick base_link and flange_link on one branch of the tree");
  std::reverse(chain.begin(), chain.end());

  auto model = std::make_shared<ArmModel>();
  model->urdf_path = urdf_path;
  model->robot_name = urdf->getName();
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const auto& l = chain[i];
    ArmLink link;
    link.name = l->name;
    if (i > 0) {
      const auto& j = *l->parent_joint;
      const std::string where = "joint '" + j.name + "'";
      link.parent = static_cast<int>(i) - 1;
      link.X_PJ = toPose(j.parent_to_joint_origin_transform);
      link.body = model->links.back().body;
      if (j.mimic)
        throw Error(urdf_path, where, "expected independent arm joints, got a <mimic>",
                    "remove the mimic from the arm chain");
      if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
          j.type == urdf::Joint::PRISMATIC) {
        ArmJoint aj;
        aj.name = j.name;
        aj.axis = Vec3(j.axis.x, j.axis.y, j.axis.z);
        if (!(aj.axis.norm() > 1e-9))
          throw Error(urdf_path, where, "expected a non-zero <axis>", "fix the axis");
        aj.axis.normalize();
        aj.prismatic = j.type == urdf::Joint::PRISMATIC;
        if (j.type == urdf::Joint::CONTINUOUS) {
          aj.lower = -std::numeric_limits<double>::infinity();
          aj.upper = std::numeric_limits<double>::infinity();
        } else {
          if (!j.limits || !(j.limits->lower < j.limits->upper))
            throw Error(urdf_path, where + " <limit>", "expected lower < upper",
                        "give the joint a proper range");
          aj.lower = j.limits->lower;
          aj.upper = j.limits->upper;
        }
        aj.link = static_cast<int>(i);
        link.joint = static_cast<int>(model->joints.size());
        link.body += 1;
        model->joints.push_back(aj);
      } else if (j.type != urdf::Joint::FIXED) {
        throw Error(urdf_path, where, "expected a revolute, continuous, prismatic or fixed joint",
                    "floating and planar joints cannot be part of an arm chain");
      }
    }
    for (const auto& c : l->collision_array)
      if (c) link.shapes.push_back(makeShape(urdf_path, l->name, *c));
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
