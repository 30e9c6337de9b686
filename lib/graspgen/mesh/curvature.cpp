#include "graspgen/mesh/curvature.hpp"

#include <algorithm>
#include <cmath>

namespace graspgen {
namespace {

double clampedCot(const Vec3& u, const Vec3& v) {  // cot of the angle between u and v
  const double s = u.cross(v).norm();
  const double c = u.dot(v);
  if (!(s > 0.0)) return c >= 0.0 ? kMaxCot : -kMaxCot;
  return std::clamp(c / s, -kMaxCot, kMaxCot);
}

}  // namespace

VertexCurvature computeMeanCurvature(const TriangleMesh& mesh, const EdgeTopology& topo) {
  const int nv = static_cast<int>(mesh.vertices.size());
  std::vector<Vec3> lap(nv, Vec3::Zero()), normal(nv, Vec3::Zero());
  std::vector<double> area(nv, 0.0);
  for (const auto& f : mesh.triangles) {
    const Vec3* x[3] = {&mesh.vertices[f[0]], &mesh.vertices[f[1]], &mesh.vertices[f[2]]};
    const Vec3 n = (*x[1] - *x[0]).cross(*x[2] - *x[0]);
    const double A = 0.5 * n.norm();
    double cot[3];
    for (int k = 0; k < 3; ++k) cot[k] = clampedCot(*x[(k + 1) % 3] - *x[k], *x[(k + 2) % 3] - *x[k]);
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;  // edge (i, j) is opposite corner k
      const Vec3 d = *x[i] - *x[j];
      lap[f[i]] += cot[k] * d;
      lap[f[j]] -= cot[k] * d;
    }
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      normal[f[k]] += n;  // area-weighted (|n| = 2 A)
      const bool obtuse_here = (*x[i] - *x[k]).dot(*x[j] - *x[k]) < 0.0;
      const bool obtuse_other = (*x[k] - *x[i]).dot(*x[j] - *x[i]) < 0.0 || (*x[k] - *x[j]).dot(*x[i] - *x[j]) < 0.0;
      if (obtuse_here) area[f[k]] += 0.5 * A;
      else if (obtuse_other) area[f[k]] += 0.25 * A;
      else  // Voronoi area: (|x_k - x_i|^2 cot_j + |x_k - x_j|^2 cot_i) / 8
        area[f[k]] += ((*x[k] - *x[i]).squaredNorm() * cot[j] + (*x[k] - *x[j]).squaredNorm() * cot[i]) / 8.0;
    }
  }
  VertexCurvature out;
  out.mean.assign(nv, 0.0);
  std::vector<char> regular(nv, 1);
  for (int e = 0; e < topo.edgeCount(); ++e)
    if (topo.faceCount(e) != 2) regular[topo.edges[e][0]] = regular[topo.edges[e][1]] = 0;
  for (int i = 0; i < nv; ++i) {
    if (!(area[i] > 0.0) || !lap[i].allFinite()) regular[i] = 0;
    if (!regular[i]) { ++out.irregular_vertices; continue; }
    // |lap| = 4 A H; its sign against the vertex normal tells convex (+) from concave (-)
    const double h = lap[i].norm() / (4.0 * area[i]);
    out.mean[i] = lap[i].dot(normal[i]) >= 0.0 ? h : -h;
  }
  // irregular vertices: mean of already known neighbours, ring by ring inward from regular ones
  if (out.irregular_vertices > 0) {
    std::vector<std::vector<int>> nbr(nv);
    for (const auto& e : topo.edges) { nbr[e[0]].push_back(e[1]); nbr[e[1]].push_back(e[0]); }
    std::vector<char> known = regular;
    bool progress = true;
    while (progress) {
      progress = false;
      std::vector<std::pair<int, double>> fill;
      for (int i = 0; i < nv; ++i) {
        if (known[i]) continue;
        double s = 0.0;
        int n = 0;
        for (int j : nbr[i])
          if (known[j]) { s += out.mean[j]; ++n; }
        if (n > 0) fill.emplace_back(i, s / n);
      }
      for (const auto& [i, h] : fill) { out.mean[i] = h; known[i] = 1; progress = true; }
    }
  }
  std::vector<double> mag(nv);
  for (int i = 0; i < nv; ++i) mag[i] = std::abs(out.mean[i]);
  out.normalized.assign(nv, 0.0);
  if (nv == 0) return out;
  out.abs_lo = *std::min_element(mag.begin(), mag.end());
  std::vector<double> sorted = mag;
  const std::size_t k = std::min<std::size_t>(nv - 1, static_cast<std::size_t>(kCurvaturePercentile * (nv - 1) + 0.5));
  std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
  out.abs_hi = sorted[k];
  // below this spread the values are rounding noise (a plate: ~1e-15) or one constant (a sphere)
  const double diag = mesh.bounds().size().norm();
  const double noise = 1e-9 * std::max(out.abs_hi, diag > 0.0 ? 1.0 / diag : 0.0);
  const double range = out.abs_hi - out.abs_lo;
  if (range > noise)
    for (int i = 0; i < nv; ++i) out.normalized[i] = std::clamp((mag[i] - out.abs_lo) / range, 0.0, 1.0);
  return out;
}

double interpolateCurvature(const VertexCurvature& c, const TriangleMesh& mesh, int t, const Vec3& bary) {
  const auto& f = mesh.triangles[t];
  return bary[0] * c.normalized[f[0]] + bary[1] * c.normalized[f[1]] + bary[2] * c.normalized[f[2]];
}

}  // namespace graspgen
