#pragma once
// Point queries against the object surface: closest point / distance, and inside or outside.
// FCL meshes are hollow (a finger sunk in the object reports no contact), hence this test.
//
// Inside test: signed ray crossings (+1 leaving through an outward face, -1 entering) along five
// fixed directions; a ray votes "inside" when its sum is not zero, and the majority decides. On a
// closed outward mesh every ray's sum is the winding number, so overlapping closed parts (a mug
// handle sunk into the wall) count as inside and cavity walls (inward) as outside. A ray that
// grazes an edge, or escapes through a small defect (a hole, non-manifold edges), changes one
// vote, not the answer. An open sheet (large boundary) has no inside: the answer there means
// little. Both queries are const and allocation-free: safe from any thread.
#include <array>
#include <limits>
#include <utility>
#include <vector>

#include "graspgen/mesh/aabb_tree.hpp"
#include "graspgen/mesh/mesh_ref.hpp"
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

class SurfaceQuery {
 public:
  SurfaceQuery() = default;
  // keeps its own copy of the mesh
  explicit SurfaceQuery(const TriangleMesh& mesh);
  // reads mesh in place
  SurfaceQuery(const TriangleMesh& mesh, BorrowMesh);

  // unsigned distance from p to the surface; optionally the closest point and its triangle
  double surfaceDistance(const Vec3& p, Vec3* closest = nullptr, int* triangle = nullptr) const;
  // the distance from p to the surface when it exceeds floor, otherwise some value <= floor (the
  // search stops at the first triangle within floor: a clearance test that fails cheaply)
  // hint (in and out): a triangle to try first, then the nearest one found (-1: none). Queries
  // from nearby points in turn (a moving link) pass the same hint: its distance bounds the search
  // from the start. The answer does not depend on it. With a ceiling: ceiling when the surface is
  // farther (boxes beyond it are never opened: a test that a point is clear by that much).
  double distanceBeyond(const Vec3& p, double floor, int* hint = nullptr,
                        double ceiling = std::numeric_limits<double>::infinity()) const;
  // some surface point lies within dist of the segment [a, b] (the capsule of radius dist around
  // it meets the surface); only the tree boxes that near are opened
  bool segmentWithin(const Vec3& a, const Vec3& b, double dist) const;
  // the distance from the segment [a, b] to the surface when it lies in (floor, ceiling); some
  // value <= floor when it is nearer (the search stops at the first triangle within floor), and
  // ceiling when it is farther (boxes beyond ceiling are never opened). hint as distanceBeyond's.
  // slack > 0: a lower bound as low as the distance / (1 + slack) may come instead (the floor
  // and ceiling tests on it), the search opening fewer boxes: a moving link's conservative
  // advancement needs no more
  double segmentDistanceBeyond(const Vec3& a, const Vec3& b, double floor, double ceiling, int* hint = nullptr, double slack = 0) const;
  // majority of the five ray votes
  bool inside(const Vec3& p) const;
  // -distance inside, +distance outside
  double signedDistance(const Vec3& p) const;
  // sum of signed crossings of the ray p + t d, t > 0 (the winding number on a closed mesh)
  int signedCrossings(const Vec3& p, const Vec3& d) const;
  // the nearest face hit by the ray p + t d with t > t_min (d unit): true with t and the triangle
  bool firstHit(const Vec3& p, const Vec3& d, double t_min, double& t, int& triangle,
                double t_max = std::numeric_limits<double>::infinity()) const;
  // the segment [a, b] crosses the surface
  bool segmentCrosses(const Vec3& a, const Vec3& b) const;

  static constexpr int kRays = 5;
  // the fixed vote directions (unit, irrational-looking components, spread over the sphere)
  static const std::array<Vec3, kRays>& rayDirections();

 private:
  void buildTree();
  // the triangle's bounding ball (centroid, farthest corner) is farther than r from the segment
  bool ballBeyond(int t, const Vec3& a, const Vec3& b, double r) const;
  // the distance queries' search: the least d2Of(t) below best (in: the value to beat), hint's
  // triangle first, then best first over the tree boxes by bound(box); skip(t, best) a cheaper
  // test that t cannot beat best. A triangle within floor2 ends it with best = -1. arg: the
  // triangle of best (-1: none beat it); hint set to it
  template <class Bound, class D2, class Skip>
  void nearestBeyond(Bound&& bound, D2&& d2Of, Skip&& skip, double floor2, int* hint, double& best, int& arg) const;
  MeshRef mesh_;
  AabbTree tree_;
  // [triangles] centroid and farthest corner's distance: a cheap test before the exact
  // segment-triangle distance, most of a capsule query's cost on a fine mesh
  std::vector<std::pair<Vec3, double>> balls_;
};

// closest point to p on triangle (a, b, c) (Voronoi regions of the corners, edges and face)
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
// squared distance between the segments [p, q] and [a, b]
double segmentSegmentDistance2(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b);
// squared distance between the segment [p, q] and triangle (a, b, c): 0 where the segment crosses
// it, else the nearest of its ends to the triangle and of its distances to the three edges
double segmentTriangleDistance2(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);
// where the triangles t and u cross: each edge of one that passes through the other gives its
// crossing point (on both triangles), appended to out; none when they do not cross or lie in one
// plane
void triangleCrossings(const std::array<Vec3, 3>& t, const std::array<Vec3, 3>& u, std::vector<Vec3>& out);

}  // namespace graspgen
