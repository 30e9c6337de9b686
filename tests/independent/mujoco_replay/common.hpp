#pragma once
// Shared types of the independent MuJoCo replay. It shares no code with lib/graspgen: it reads
// the files a user has (the list YAML, the hand's URDF and meshes, the object mesh) by itself.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace replay {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using JointValues = std::vector<std::pair<std::string, double>>;

// bad input (a file, a key, a value): exit 2 with this message
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// a triangle mesh, vertices in metres
struct TriMesh {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

// every mesh assimp reads (STL, OBJ, DAE ...), node transforms and the COLLADA unit applied, the
// COLLADA up axis not (as RViz and the URDF convention read them), times scale per axis
TriMesh loadMesh(const std::string& path, const Vec3& scale);

// value printed with up to 17 significant digits (MJCF text and reports)
std::string num(double v);

}  // namespace replay
