#pragma once
// The only file pair that includes urdfdom (Pinocchio style): URDF -> links, joints and collision
// shapes of the subtree below a given root link (hands) or of the chain between two links (arms),
// one code path for both: the same parse and error explanations, package:// and file:// meshes,
// origin, size, limit and mimic checks.
#include <string>
#include <vector>

#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

struct UrdfTree {
  std::string robot_name;         // <robot name>
  std::vector<HandLink> links;    // topological order, root first; finger = -1
  std::vector<HandJoint> joints;  // topological order; actuated/mimic not yet resolved
  std::vector<std::string> mimic_of;  // [joints] name of the mimicked joint ("" if none)
  std::vector<std::string> mesh_files;  // resolved paths of the collision meshes (for the digest)
};

// a <mesh filename> of a URDF (hands and arms alike): relative to the URDF, file://PATH, or
// package://PKG/REST (looked up in the URDF's folder and its parents, as PKG/REST or REST);
// throws Error(urdf_path, where) when no such regular file exists
std::string resolveUrdfMesh(const std::string& name, const std::string& urdf_path, const std::string& where);

// throws Error(urdf_path, line) when the joints of the URDF text form a cycle; run before urdfdom
// parses the text (it accepts a cycle away from its root, and leaks it)
void refuseUrdfJointCycles(const std::string& xml, const std::string& urdf_path);

// links below the root a URDF may have (README, 'Input limits')
constexpr std::size_t kMaxUrdfLinks = 1000;

// parses urdf_path and keeps the subtree below root_link; throws Error naming the file and the
// element (hand_yaml/where_root name the hand.yaml key that chose root_link)
UrdfTree readUrdfTree(const std::string& urdf_path, const std::string& root_link,
                      const std::string& hand_yaml, const std::string& where_root);

// the chain base_link -> tip_link (arms): links in chain order, base first; joints[i] moves
// links[i + 1]; links hanging off the chain are not read. Throws Error naming the file and the
// element; robot_yaml/where_links name the file and key that chose the links.
UrdfTree readUrdfChain(const std::string& urdf_path, const std::string& base_link, const std::string& tip_link,
                       const std::string& robot_yaml, const std::string& where_links);

}  // namespace graspgen
