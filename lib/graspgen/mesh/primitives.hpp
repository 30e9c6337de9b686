#pragma once
// Closed, outward-oriented meshes of simple shapes, centred at the origin. Used for the shipped
// objects, for tests with known answers, and to draw URDF primitives in scene exports.
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

TriangleMesh makeBox(const Vec3& size);                                 // full side lengths
TriangleMesh makeIcosphere(double radius, int subdivisions);            // 20 * 4^s triangles
TriangleMesh makeCylinder(double radius, double length, int segments);  // axis z
TriangleMesh makeCapsule(double radius, double length, int segments);   // axis z, length without caps
// a mug: open-top cylindrical cup with a wall and a bottom, and a handle with a through-hole;
// axis z, bottom at z = 0; dimensions in metres
struct MugShape {
  double outer_radius = 0.04, wall = 0.006, height = 0.10, bottom = 0.008;
  double handle_radius = 0.028, handle_thickness = 0.008;  // handle: torus-like arc, tube radius
  // distance from the outer wall to the centre of the handle's half circle: straight arms of this
  // length join the arc to the wall, so the hole is 2 (handle_radius - thickness) high and
  // handle_offset + handle_radius - handle_thickness wide (0.040 x 0.034: a 26 mm fingertip passes)
  double handle_offset = 0.014;
  int segments = 48;
};
// The cup is one closed surface of revolution; the handle is a second closed tube whose flat end
// caps are buried inside the wall (the two surfaces overlap there: use an inside test that counts
// signed crossings, which sees the overlap as inside). Throws Error when the shape is impossible.
TriangleMesh makeMug(const MugShape& shape = {});

}  // namespace graspgen
