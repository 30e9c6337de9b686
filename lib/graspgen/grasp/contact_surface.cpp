#include "graspgen/grasp/contact_surface.hpp"

#include <algorithm>

#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

namespace graspgen {

// barycentric coordinates of p (on the triangle's plane) in triangle (a, b, c)
Vec3 barycentricWeights(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double den = d00 * d11 - d01 * d01;
  if (den <= 0) return Vec3(1, 0, 0);
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  // clamp rounding just outside the triangle, then renormalise (the sum stays >= 1 after clamping)
  const Vec3 weights = Vec3(1 - v - w, v, w).cwiseMax(0.0);
  return weights / weights.sum();
}

void surfaceProperties(const ObjectModel& object, const Vec3& p, int tri, double reach, double& curvature_score,
                       double& sharp_edge_distance) {
  const auto& t = object.mesh.triangles[tri];
  const Vec3 bary = barycentricWeights(p, object.mesh.vertices[t[0]], object.mesh.vertices[t[1]], object.mesh.vertices[t[2]]);
  curvature_score = object.curvatureScore(tri, bary);
  sharp_edge_distance = object.sharp_edges().patchDistance(p, tri, reach);
}

void surfaceProperties(const PlannerModel& m, const Vec3& p, int tri, double& curvature_score, double& sharp_edge_distance) {
  surfaceProperties(m.object, p, tri, m.options.sharp_edge_distance, curvature_score, sharp_edge_distance);
}

}  // namespace graspgen
