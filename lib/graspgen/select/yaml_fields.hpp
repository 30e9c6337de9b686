#pragma once
// Small readers on top of YamlMap for the selection, robot and scene files: fixed-size number
// lists, poses (position + rpy / rpy_deg / quaternion) and paths relative to the file.
#include <string>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/io/yaml_reader.hpp"

namespace graspgen {

// list of exactly n numbers at key, each in [lo, hi]; throws Error naming key and line
std::vector<double> readNumbers(YamlMap& m, const std::string& key, std::size_t n, double lo, double hi);
// a Vec3 at key (required)
Vec3 readVec3(YamlMap& m, const std::string& key, double lo = -1e6, double hi = 1e6);
// pose from keys position (default 0), and at most one of rpy (rad), rpy_deg, quaternion
// [w, x, y, z] (normalised; a zero or far-from-unit quaternion is an Error)
Pose readPose(YamlMap& m);
// path at key resolved against the folder of m's file (required)
std::string readPath(YamlMap& m, const std::string& key);

}  // namespace graspgen
