#include "graspgen/collision/shape_core.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>

namespace graspgen {

ShapeCore shapeCore(const LinkShape& shape) {
  ShapeCore c;
  const auto* g = shape.geometry.get();
  if (!g) return c;
  switch (g->getNodeType()) {
    case fcl::GEOM_CYLINDER: {
      const double h = 0.5 * static_cast<const fcl::Cylinderd*>(g)->lz;
      c = {true, Vec3(0, 0, -h), Vec3(0, 0, h)};
      break;
    }
    case fcl::GEOM_CAPSULE: {  // lz excludes the caps
      const double h = 0.5 * static_cast<const fcl::Capsuled*>(g)->lz;
      c = {true, Vec3(0, 0, -h), Vec3(0, 0, h)};
      break;
    }
    case fcl::GEOM_BOX: {  // side lengths; the centre line along the longest side
      const Vec3 side = static_cast<const fcl::Boxd*>(g)->side;
      int k = 0;
      side.maxCoeff(&k);
      Vec3 h = Vec3::Zero();
      h[k] = 0.5 * side[k];
      c = {true, -h, h};
      break;
    }
    default:
      break;
  }
  return c;
}

}  // namespace graspgen
