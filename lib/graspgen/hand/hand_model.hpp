#pragma once
// The hand model (Pinocchio style): an immutable tree of links and joints read from a URDF plus a
// short hand.yaml that names the palm, the fingers (planning order, thumb first) and their tips.
// Shared by all threads; per-thread scratch lives in HandData (hand/kinematics.hpp).
#include <fcl/geometry/collision_geometry.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/kinematics/kinematic_tree.hpp"
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

// one URDF joint of the hand (the tree's joint type)
using HandJoint = TreeJoint;

// one collision shape of a link
struct LinkShape {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;  // FCL geometry in the shape frame
  Pose X_LS = Pose::Identity();                       // shape in link frame
  TriangleMesh mesh;  // the same shape tessellated, in shape frame (for scene export)
  // a point of the shape, shape frame: its centre for primitives, a vertex for meshes (whose
  // origin may lie outside them). A shape that crosses no surface of the object is inside it
  // exactly when this point is.
  Vec3 p_S_witness = Vec3::Zero();
};

// one URDF link
struct HandLink {
  std::string name;
  int parent_joint = -1;           // -1 for the palm
  std::vector<LinkShape> shapes;   // collision shapes (may be empty)
  int finger = -1;                 // finger whose joints move it (-1: palm or static)
};

// what finger IK may exploit, found from the kinematics at load time (finger_ik.cpp)
struct FingerIKStructure {
  bool closed_form = false;  // azimuth joint (optional) + parallel planar joints in 1 or 2 variables
  int azimuth_joint = -1;    // joint index of the azimuth (abduction) joint, -1 if none
  int azimuth_q = -1;        // its actuated index
  int planar_joint = -1;     // first planar joint (driven by q_b alone)
  int q_b = -1, q_c = -1;    // planar variables: q_b drives planar_joint (and all others if q_c < 0)
  std::string reason;        // why the numeric solver is used (empty when closed_form)
};

// a finger of the planner: a chain from the palm to a tip link ending in a fingertip sphere
struct Finger {
  std::string name;
  int tip_link = -1;
  Vec3 tip_offset = Vec3::Zero();  // fingertip centre, tip-link frame
  double tip_radius = 0;
  std::vector<int> joints;         // actuated indices that move this finger, base->tip
  int abduction = -1;              // actuated index left out of the force ellipsoid
  std::vector<int> links;          // links moved by the finger, base->tip (topological)
  std::vector<int> chain;          // joint indices on the path palm->tip link, base->tip
  std::vector<int> fk_joints;      // joints whose child is in links, topological (finger FK)
  FingerIKStructure ik;            // closed-form IK structure (or why not)
};

// the hand's kinematic tree (joints, topological order: joint j's child comes after its parent)
// with its links, fingers and limits
struct HandModel : KinematicTree {
  std::string name, yaml_path, urdf_path, digest;  // digest: hash of URDF+hand.yaml+mesh files
  std::vector<std::string> mesh_files;             // the URDF's mesh files (in the digest)
  int palm_link = 0;
  std::vector<HandLink> links;    // topological order, palm first
  std::vector<std::string> q_names;  // [nq] actuated joint names
  VecX q_lower, q_upper, q_rest;     // [nq] limits (tightened so mimic joints stay in theirs), rest
  VecX ws_lower, ws_upper;           // [nq] limits reduced by workspace_margin (Algorithm 1)
  std::vector<Finger> fingers;       // planning order, thumb first
  // link pairs (a < b) never counted as colliding besides parent/child: hand.yaml
  // allowed_collisions and the SRDF's <disable_collisions> (links that overlap by design), sorted
  std::vector<std::pair<int, int>> allowed_pairs;
  std::vector<std::string> notes;    // what the loader decided that a user should hear (printed by the apps)

  int nq() const { return static_cast<int>(q_names.size()); }
  // every non-fixed URDF joint incl. mimic and planning-fixed ones (replayable by URDF name)
  std::vector<std::string> movableJointNames() const;
  // the values of movableJointNames() for actuated values q
  VecX movableJointValues(const VecX& q) const;
  // both, paired: every movable URDF joint by name with its value (a grasp's joints)
  std::vector<std::pair<std::string, double>> namedJointValues(const VecX& q) const;
  // parent/child links: never counted as colliding
  bool adjacent(int link_a, int link_b) const;
  // the pair is never counted as colliding: the same link, parent/child, or an allowed pair
  bool collisionAllowed(int link_a, int link_b) const;
  int linkIndex(const std::string& name) const;   // -1 if absent
  int jointIndex(const std::string& name) const;  // -1 if absent
};

// reads hand.yaml and its URDF; throws Error naming the file and element on bad input
std::shared_ptr<const HandModel> loadHand(const std::string& hand_yaml_path);

// q with the named joints' values put in (names the hand lacks are ignored): a grasp's joints or a
// motion's postures (by URDF name) back into the actuated vector
VecX namedJointValues(const HandModel& hand, VecX q, const std::vector<std::pair<std::string, double>>& values);

}  // namespace graspgen
