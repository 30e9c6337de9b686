#pragma once
// The only file pair that includes urdfdom (Pinocchio style): URDF -> links, joints and collision
// shapes of the subtree below a given root link, in topological order.
#include <string>
#include <vector>

#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

struct UrdfTree {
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

}  // namespace graspgen
