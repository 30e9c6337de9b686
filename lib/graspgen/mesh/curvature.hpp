#pragma once
// Mean curvature per vertex (paper 3.6.3) by the cotangent Laplacian with mixed Voronoi areas
// (Meyer, Desbrun, Schroeder, Barr 2003): K(x_i) = 1/(2 A_mixed) sum_j (cot a_ij + cot b_ij)
// (x_i - x_j) = 2 H n. Choices:
// - the signed H is kept (positive where the surface bulges outward, e.g. 1/r on a sphere); the
//   normalised value uses |H|, since the paper ranks low curvature as good whatever its sign;
// - cotangents are clamped to [-kMaxCot, kMaxCot] (angles below about 1 degree: slivers);
// - vertices on boundary or non-manifold edges, or with no mixed area, have no meaningful
//   Laplacian: they take the mean of their regular neighbours, spread ring by ring; a piece with
//   no regular vertex at all gets 0;
// - normalisation: curv = (|H| - lo) / (hi - lo) clamped to [0, 1], lo = min |H|, hi = the 99th
//   percentile of |H| (a few corner spikes would otherwise squash every other value to 0); when
//   hi - lo is below 1e-9 max(hi, 1 / bounding-box diagonal) (rounding noise on a plate, one
//   constant value), every curv is 0.
#include <vector>

#include "graspgen/mesh/mesh_topology.hpp"
#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

struct VertexCurvature {
  std::vector<double> mean;        // [nv] signed mean curvature H (1/m)
  std::vector<double> normalized;  // [nv] curv in [0, 1] from |H|
  double abs_lo = 0.0, abs_hi = 0.0;  // the |H| range mapped to [0, 1]
  int irregular_vertices = 0;         // boundary / non-manifold / zero-area vertices filled in
};

constexpr double kMaxCot = 57.28996163075943;  // cot(1 deg)
constexpr double kCurvaturePercentile = 0.99;

VertexCurvature computeMeanCurvature(const TriangleMesh& mesh, const EdgeTopology& topo);

// curv at a point of triangle t with barycentric coordinates bary (weights of its 3 corners)
double interpolateCurvature(const VertexCurvature& c, const TriangleMesh& mesh, int t, const Vec3& bary);

}  // namespace graspgen
