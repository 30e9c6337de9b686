#include "graspgen/select/shape_geometry.hpp"

#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

namespace graspgen {

// the bounding data of a geometry is computed here, once, while one thread owns it (a
// CollisionObject built later recomputes the same values; they are built before threads start)
template <typename G>
std::shared_ptr<G> built(std::shared_ptr<G> g) {
  g->computeLocalAABB();
  return g;
}

ShapeGeometry boxShape(const Vec3& size) {
  return {built(std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z())), makeBox(size)};
}

ShapeGeometry cylinderShape(double radius, double length) {
  return {built(std::make_shared<fcl::Cylinderd>(radius, length)), makeCylinder(radius, length, 24)};
}

ShapeGeometry sphereShape(double radius) {
  return {built(std::make_shared<fcl::Sphered>(radius)), makeIcosphere(radius, 2)};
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
