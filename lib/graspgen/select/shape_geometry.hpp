#pragma once
// FCL geometry for the shapes graspselect handles (boxes, cylinders, spheres, meshes), paired
// with a triangle mesh of the same shape for scene exports.
#include <fcl/fcl.h>

#include <memory>

#include "graspgen/core/types.hpp"
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

// an FCL collision geometry and its drawing, both in the shape frame
struct ShapeGeometry {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  TriangleMesh mesh;
};

ShapeGeometry boxShape(const Vec3& size);                    // full side lengths, centred
ShapeGeometry cylinderShape(double radius, double length);   // axis z, centred
ShapeGeometry sphereShape(double radius);
// a BVH (OBBRSS) of mesh; FCL meshes are hollow: only surface crossings are reported
ShapeGeometry meshShape(const TriangleMesh& mesh);

// fcl transform of an Eigen pose
inline fcl::Transform3d toFcl(const Pose& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.linear();
  T.translation() = X.translation();
  return T;
}

// true when the two objects (poses already set, AABBs computed) intersect
bool objectsCollide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b);

}  // namespace graspgen
