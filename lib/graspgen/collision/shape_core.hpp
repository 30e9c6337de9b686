#pragma once
// The core segment of a collision shape: a segment that lies inside the shape (a cylinder's or
// capsule's axis, a box's longest centre line). When it crosses the object's surface, the shape
// certainly collides with the object: a ray test along the segment settles most collisions of
// finger links without the full FCL query.
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

struct ShapeCore {
  bool valid = false;            // false for spheres, meshes and unknown shapes
  Vec3 a_S = Vec3::Zero(), b_S = Vec3::Zero();  // end points, shape frame
};

ShapeCore shapeCore(const LinkShape& shape);

}  // namespace graspgen
