#pragma once
// The arm: a serial chain of URDF links from base_link to flange_link (Pinocchio style: an
// immutable model loaded once and shared by threads; scratch buffers live in ArmData).
#include <fcl/fcl.h>

#include <memory>
#include <string>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

// one collision shape of an arm link
struct ArmShape {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;  // in the shape frame (FCL conventions)
  Pose X_LS = Pose::Identity();                        // shape frame in the link frame
  TriangleMesh mesh;                                   // the shape drawn, shape frame (exports)
};

// one link of the chain; link 0 is base_link, the last is flange_link
struct ArmLink {
  std::string name;
  int parent = -1;                  // previous link in the chain (-1 for the base)
  Pose X_PJ = Pose::Identity();     // URDF joint origin: joint frame in the parent link frame
  int joint = -1;                   // index into ArmModel::joints, -1 for a fixed joint
  int body = 0;                     // movable joints between the base and this link
  std::vector<ArmShape> shapes;     // collision shapes (may be empty)
};

// one movable joint of the chain, in chain order
struct ArmJoint {
  std::string name;
  Vec3 axis = Vec3::UnitZ();  // unit axis in the joint frame
  bool prismatic = false;     // revolute otherwise (continuous = revolute with +-inf limits)
  double lower = 0.0, upper = 0.0;
  int link = -1;              // the link this joint moves
};

struct ArmModel {
  std::string urdf_path;            // as loaded (for messages)
  std::string robot_name;
  std::vector<ArmLink> links;       // [nl] base_link ... flange_link
  std::vector<ArmJoint> joints;     // [nq] movable joints, base to flange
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

// per-thread scratch: link poses, Jacobian
struct ArmData {
  std::vector<Pose> X_BL;   // [nl] link frames in the base frame, after forwardKinematics
  std::vector<Pose> X_BJ;   // [nl] joint frames (before the joint motion) in the base frame
  MatX J;                   // [6 x nq] flange Jacobian (linear rows 0-2, angular 3-5), base frame
};

ArmData makeArmData(const ArmModel& model);
// fills data.X_BL and data.X_BJ for joint values q [nq]
void forwardKinematics(const ArmModel& model, ArmData& data, const VecX& q);
// flange pose in the base frame (call forwardKinematics first)
inline const Pose& flangePose(const ArmData& data) { return data.X_BL.back(); }
// geometric Jacobian of the flange origin, base frame (call forwardKinematics first)
void flangeJacobian(const ArmModel& model, ArmData& data);

}  // namespace graspgen
