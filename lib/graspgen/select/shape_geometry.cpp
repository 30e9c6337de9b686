#include "graspgen/select/shape_geometry.hpp"

#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

namespace graspgen {

ShapeGeometry boxShape(const Vec3& size) {
  return {std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()), makeBox(size)};
}

ShapeGeometry cylinderShape(double radius, double length) {
  return {std::make_shared<fcl::Cylinderd>(radius, length), makeCylinder(radius, length, 24)};
}

ShapeGeometry sphereShape(double radius) {
  return {std::make_shared<fcl::Sphered>(radius), makeIcosphere(radius, 2)};
}

ShapeGeometry meshShape(const TriangleMesh& mesh) {
  return {makeCollisionMesh(mesh), mesh};
}

bool objectsCollide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;  // one contact is enough to say "collides"
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

}  // namespace graspgen
