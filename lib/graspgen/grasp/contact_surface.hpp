#pragma once
// What the filters (3.6.1) and the ranking (3.6.3) read at a contact point on the object's surface.
#include "graspgen/core/types.hpp"

namespace graspgen {

struct ObjectModel;
struct PlannerModel;

// barycentric coordinates of p (on the triangle's plane) in triangle (a, b, c), clamped inside
Vec3 barycentricWeights(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
// curvature score and patch sharp-edge distance (up to reach) at p on the object's triangle tri
void surfaceProperties(const ObjectModel& object, const Vec3& p, int tri, double reach, double& curvature_score,
                       double& sharp_edge_distance);
// the same up to the planner's sharp-edge filter distance
void surfaceProperties(const PlannerModel& m, const Vec3& p, int tri, double& curvature_score, double& sharp_edge_distance);

}  // namespace graspgen
