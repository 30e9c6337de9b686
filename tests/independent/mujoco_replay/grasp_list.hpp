#pragma once
// The grasp list YAML as this tool reads it (lib/graspgen/io/format/grasp_list_format.md, major
// 2 and 3): the header's hand and object files, per grasp the palm pose, the joints, the touching
// contacts and the optional motion (format /3).
#include <string>
#include <vector>

#include "common.hpp"

namespace replay {

struct ListContact {
  std::string finger;  // finger name of hand.yaml
  std::string link;    // hand link that touches ("" = the finger's tip link, a fingertip contact)
  Vec3 p = Vec3::Zero();  // object frame
  Vec3 n = Vec3::Zero();  // outward normal, object frame
};

struct ListMotion {
  bool present = false;
  JointValues pregrasp, squeeze;
  Vec3 approach = Vec3::Zero();  // unit, object frame: the palm's way in
  double distance = 0.0;         // stand-off -> pre-grasp palm pose (m)
  double backoff = 0.0;          // pre-grasp -> grasp palm pose (m), along `close`
  Vec3 close = Vec3::Zero();     // unit, object frame: the palm during the close (/3: the approach)
};

struct ListGrasp {
  int rank = 0;
  Vec3 palm_position = Vec3::Zero();
  Quat palm_rotation = Quat::Identity();
  JointValues joints;                 // every movable URDF joint
  std::vector<ListContact> contacts;  // every finger and link entry that touches (not at rest)
  ListMotion motion;
};

struct GraspListFile {
  std::string path;
  std::string hand_yaml, hand_urdf, object_mesh;
  double object_scale = 1.0;
  std::vector<ListGrasp> grasps;
};

// reads and checks the list; the seal (last line: count and FNV-1a 64 digest of every byte
// before it) is checked unless unsealed. Throws InputError naming the file and the place.
GraspListFile readGraspList(const std::string& path, bool unsealed);

// hand.yaml keys this tool needs
struct HandYaml {
  std::string palm_link;                         // "" = the URDF's root link
  std::vector<std::pair<std::string, std::string>> finger_tips;  // finger -> tip link
  std::vector<std::string> package_paths;        // absolute
};
HandYaml readHandYaml(const std::string& path);

}  // namespace replay
