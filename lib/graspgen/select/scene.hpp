#pragma once
// The scene around the object: named obstacles (box, cylinder, sphere, mesh) with world poses,
// read from a scene YAML file. Geometry is shared and immutable; poses are fixed.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "graspgen/mesh/surface_query.hpp"
#include "graspgen/select/shape_geometry.hpp"

namespace graspgen {

struct Obstacle {
  std::string name;                               // key in the scene file, used in summaries
  ShapeGeometry shape;                            // geometry and drawing in the obstacle frame
  Pose X_WS = Pose::Identity();                   // obstacle frame in the world
  std::array<std::uint8_t, 3> color{150, 120, 90};  // scene export colour
  // meshes only: inside test (FCL meshes are hollow; a robot shape wholly inside is caught by it)
  std::shared_ptr<const SurfaceQuery> solid;
};

struct Scene {
  std::string path;                 // file it came from
  std::vector<Obstacle> obstacles;  // in file order
};

// reads a scene file:
//   obstacles:
//     NAME: {box: [sx, sy, sz] | cylinder: [radius, length] | sphere: radius |
//            mesh: PATH (relative to the file) with scale: s or size: largest side,
//            position: [x, y, z], rpy | rpy_deg | quaternion, color: [r, g, b]}
// throws Error naming key and line on unknown keys, wrong types, bad numbers or missing meshes
Scene loadScene(const std::string& path);

}  // namespace graspgen
