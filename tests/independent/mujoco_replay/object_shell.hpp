#pragma once
// The object for MuJoCo. A mesh geom collides as its convex hull, which fills a mug's inside and
// its handle's hole; so the surface is cut into convex pieces that keep every concavity: one
// thin prism per triangle, the triangle itself as the outer face, extruded inward along its
// normal by `depth`. The surface the hand meets is exactly the mesh; the prisms of neighbouring
// triangles meet at the shared edge (they overlap below convex edges and open a wedge below
// concave ones, both under the surface). A hand geom pushed deeper than `depth` into the wall is
// no longer seen (the shell is hollow below it): README.md.
#include <string>

#include "common.hpp"

namespace replay {

struct ObjectShell {
  std::string assets;  // <mesh> per prism
  std::string geoms;   // <geom> per prism
  int pieces = 0;
  Vec3 com = Vec3::Zero();            // object frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // about the COM, object frame
  double volume = 0.0;                // of the closed mesh (m^3); 0: not closed, a box's inertia used
};

// mass (kg) spread uniformly over the mesh's volume (DexGraspBench sets the mass, not the density)
ObjectShell objectShell(const TriMesh& mesh, double depth, double mass);

}  // namespace replay
