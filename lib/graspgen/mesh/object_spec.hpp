#pragma once
// Object descriptors: objects/<name>.yaml
//   mesh: box.obj              # relative to the descriptor's folder, or absolute
//   target_size: 0.2           # largest bounding-box side in metres, or
//   scale: 0.001               # a factor (not both)
//   description: a box of tea
#include <string>

#include "graspgen/mesh/mesh_io.hpp"

namespace graspgen {

struct ObjectSpec {
  std::string path;         // the descriptor itself
  std::string mesh_path;    // absolute
  MeshLoadOptions load;     // scale or target size
  std::string description;  // free text
};

// throws Error(path, "line N, key ...") on unknown keys, wrong types or both scale and target_size
ObjectSpec readObjectSpec(const std::string& path);

// true for .yaml / .yml paths
bool isObjectSpecPath(const std::string& path);

}  // namespace graspgen
