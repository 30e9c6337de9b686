#pragma once
// Mass properties of the object for the shake test: centre of mass and inertia of a homogeneous
// solid of given mass. Closed, outward meshes: exact polyhedral integrals by the divergence theorem
// (one signed tetrahedron per triangle, origin as apex). Open meshes (boundary or non-manifold
// edges, or a non-positive volume): the solid bounding box of the mesh, centred on it.
#include "graspgen/core/types.hpp"
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

struct MassProperties {
  double mass = 0;               // kg
  double volume = 0;             // m^3 of the solid used (mesh or box)
  Vec3 com_O = Vec3::Zero();     // centre of mass, object frame
  Mat3 inertia_com = Mat3::Zero();  // inertia tensor about com_O, object axes (kg m^2)
  Pose X_OB = Pose::Identity();  // principal body frame B: origin com_O, axes the principal axes
  Vec3 principal = Vec3::Zero(); // principal moments (diagonal of the inertia in B), ascending
  bool from_mesh = false;        // false: bounding-box fallback
};

// mesh_closed: the mesh report says closed (no boundary or non-manifold edge); mass > 0
MassProperties massProperties(const TriangleMesh& mesh, bool mesh_closed, double mass);

}  // namespace graspgen
