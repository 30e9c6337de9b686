#include "graspgen/mesh/surface_query.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspgen {

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

SurfaceQuery::SurfaceQuery(const TriangleMesh& mesh) : mesh_(mesh) { buildTree(); }
SurfaceQuery::SurfaceQuery(const TriangleMesh& mesh, BorrowMesh) : mesh_(mesh, BorrowMesh{}) { buildTree(); }

void SurfaceQuery::buildTree() {
  const auto& triangles = mesh_->triangles;
  std::vector<Aabb> boxes(triangles.size());
  balls_.resize(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    Vec3 c = Vec3::Zero();
    for (int i : triangles[t]) boxes[t].extend(mesh_->vertices[i]), c += mesh_->vertices[i] / 3.0;
    double r = 0;
    for (int i : triangles[t]) r = std::max(r, (mesh_->vertices[i] - c).norm());
    balls_[t] = {c, r};
  }
  tree_.build(boxes, 4);
}

bool SurfaceQuery::ballBeyond(int t, const Vec3& a, const Vec3& b, double r) const {
  const auto& [c, R] = balls_[t];
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  const double gap = r + R;
  return (a + s * ab - c).squaredNorm() > gap * gap;
}

const std::array<Vec3, SurfaceQuery::kRays>& SurfaceQuery::rayDirections() {
  static const std::array<Vec3, kRays> dirs = [] {
    // irrational multiples of pi for the angles: no axis or diagonal, no two close together
    std::array<Vec3, kRays> d;
    const double golden = 2.399963229728653;  // golden angle
    for (int i = 0; i < kRays; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / kRays + 0.0123456789;
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = 0.3183098861837907 + golden * i;
      d[i] = Vec3(r * std::cos(phi), r * std::sin(phi), z).normalized();
    }
    return d;
  }();
  return dirs;
}

double SurfaceQuery::surfaceDistance(const Vec3& p, Vec3* closest, int* triangle) const {
  double best = std::numeric_limits<double>::infinity();
  Vec3 best_point = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  int best_triangle = -1;
  tree_.minimize([&](const Aabb& box) { return box.squaredDistance(p); },
                 [&](int t, double current) {
                   const auto& f = mesh_->triangles[t];
                   const Vec3 q = closestPointOnTriangle(p, mesh_->vertices[f[0]], mesh_->vertices[f[1]], mesh_->vertices[f[2]]);
                   const double d2 = (q - p).squaredNorm();
                   if (d2 < current) { best_point = q; best_triangle = t; }
                   return d2;
                 },
                 best);
  if (closest) *closest = best_point;
  if (triangle) *triangle = best_triangle;
  return std::sqrt(best);
}

double segmentSegmentDistance2(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b) {
  // the closest points p + s d1 and a + t d2, s and t clamped to [0, 1] (Ericson, 5.1.9)
  const Vec3 d1 = q - p, d2 = b - a, r = p - a;
  const double A = d1.squaredNorm(), E = d2.squaredNorm(), F = d2.dot(r);
  double s = 0, t = 0;
  if (A <= 0 && E <= 0) return r.squaredNorm();
  if (A <= 0) {
    t = std::clamp(F / E, 0.0, 1.0);
  } else {
    const double C = d1.dot(r);
    if (E <= 0) {
      s = std::clamp(-C / A, 0.0, 1.0);
    } else {
      const double B = d1.dot(d2), denom = A * E - B * B;
      s = denom > 0 ? std::clamp((B * F - C * E) / denom, 0.0, 1.0) : 0.0;
      t = (B * s + F) / E;
      if (t < 0) {
        t = 0;
        s = std::clamp(-C / A, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((B - C) / A, 0.0, 1.0);
      }
    }
  }
  return (p + s * d1 - (a + t * d2)).squaredNorm();
}

double segmentTriangleDistance2(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double dp = n.dot(p - a), dq = n.dot(q - a);
  if (n.squaredNorm() > 0 && ((dp <= 0) != (dq <= 0) || dp == 0 || dq == 0)) {
    // the segment meets the triangle's plane: inside the triangle there, they cross
    const double den = dp - dq;
    const Vec3 x = den != 0 ? Vec3(p + (dp / den) * (q - p)) : p;
    if ((b - a).cross(x - a).dot(n) >= 0 && (c - b).cross(x - b).dot(n) >= 0 && (a - c).cross(x - c).dot(n) >= 0) return 0.0;
  }
  // apart: the nearest pair has an end of the segment or a point of an edge
  double d2 = std::min((closestPointOnTriangle(p, a, b, c) - p).squaredNorm(), (closestPointOnTriangle(q, a, b, c) - q).squaredNorm());
  d2 = std::min(d2, segmentSegmentDistance2(p, q, a, b));
  d2 = std::min(d2, segmentSegmentDistance2(p, q, b, c));
  return std::min(d2, segmentSegmentDistance2(p, q, c, a));
}

namespace {

// a lower bound of the squared distance from the segment [a, b] to any point of a tree box: the
// box is at least as far as from the segment's own box, and as from the nearest middle of its
// kPieces equal pieces less half a piece
struct SegmentBoxBound {
  SegmentBoxBound(const Vec3& a, const Vec3& b) : half(0.5 * (b - a).norm() / kPieces) {
    seg.extend(a);
    seg.extend(b);
    for (int i = 0; i < kPieces; ++i) mid[i] = a + ((i + 0.5) / kPieces) * (b - a);
  }
  double operator()(const Aabb& box) const {
    const double gap = (box.lo - seg.hi).cwiseMax(seg.lo - box.hi).cwiseMax(0.0).squaredNorm();
    double near2 = box.squaredDistance(mid[0]);
    for (int i = 1; i < kPieces; ++i) near2 = std::min(near2, box.squaredDistance(mid[i]));
    const double m = std::max(0.0, std::sqrt(near2) - half);
    return std::max(gap, m * m);
  }
  // a long segment's one ball round its middle (or its box, slanted) reaches far past it, and
  // the walk opened the boxes in there: with 4 pieces the Allegro's closes on glmark2's cat cost
  // 8 % less (8 no better)
  static constexpr int kPieces = 4;
  Vec3 mid[kPieces];
  double half;
  Aabb seg;
};

}  // namespace

bool SurfaceQuery::segmentWithin(const Vec3& a, const Vec3& b, double dist) const {
  if (!(dist >= 0)) return false;
  const double dist2 = dist * dist;
  // boxes farther than dist are skipped (best starts there); a triangle within dist ends the search
  double best = std::nextafter(dist2, std::numeric_limits<double>::infinity());
  tree_.minimize(
      SegmentBoxBound(a, b),
      [&](int t, double) {
        if (ballBeyond(t, a, b, dist)) return dist2;
        const auto& f = mesh_->triangles[t];
        return segmentTriangleDistance2(a, b, mesh_->vertices[f[0]], mesh_->vertices[f[1]], mesh_->vertices[f[2]]) <= dist2 ? -1.0
                                                                                                                              : dist2;
      },
      best);
  return best < 0;
}

template <class Bound, class D2, class Skip>
void SurfaceQuery::nearestBeyond(Bound&& bound, D2&& d2Of, Skip&& skip, double floor2, int* hint, double& best, int& arg) const {
  arg = -1;
  if (hint && *hint >= 0 && *hint < int(mesh_->triangles.size())) {
    const double d2 = d2Of(*hint);
    if (d2 <= floor2) {
      best = -1;
      return;
    }
    if (d2 < best) best = d2, arg = *hint;
  }
  // a triangle within floor ends the search: its value below every box's bound empties the stack
  tree_.minimize(bound,
                 [&](int t, double current) {
                   if (skip(t, current)) return current;
                   const double d2 = d2Of(t);
                   if (d2 <= floor2) {
                     arg = t;
                     return -1.0;
                   }
                   if (d2 < current) arg = t;
                   return d2;
                 },
                 best);
  if (hint && arg >= 0) *hint = arg;
}

double SurfaceQuery::segmentDistanceBeyond(const Vec3& a, const Vec3& b, double floor, double ceiling, int* hint, double slack) const {
  // with slack, each triangle's distance is taken shrunk by 1 + slack: the least found is then
  // within that factor of the true one, and boxes nearer than the true least are left shut. A
  // triangle whose ball is beyond the (shrunk) best is skipped: it is at least that far, so the
  // answer stays a lower bound
  const double shrink = 1 / ((1 + slack) * (1 + slack));
  auto d2Of = [&](int t) {
    const auto& f = mesh_->triangles[t];
    return shrink * segmentTriangleDistance2(a, b, mesh_->vertices[f[0]], mesh_->vertices[f[1]], mesh_->vertices[f[2]]);
  };
  auto skip = [&](int t, double current) { return ballBeyond(t, a, b, std::sqrt(current)); };
  double best = ceiling * ceiling;
  int arg = -1;
  nearestBeyond(SegmentBoxBound(a, b), d2Of, skip, floor > 0 ? floor * floor : 0.0, hint, best, arg);
  if (best < 0) return std::min(floor, 0.0);
  return arg < 0 ? ceiling : std::sqrt(best);  // no triangle nearer than ceiling: ceiling itself
}

double SurfaceQuery::distanceBeyond(const Vec3& p, double floor, int* hint, double ceiling) const {
  auto d2Of = [&](int t) {
    const auto& f = mesh_->triangles[t];
    return (closestPointOnTriangle(p, mesh_->vertices[f[0]], mesh_->vertices[f[1]], mesh_->vertices[f[2]]) - p).squaredNorm();
  };
  double best = ceiling * ceiling;  // no box farther is opened
  int arg = -1;
  nearestBeyond([&](const Aabb& box) { return box.squaredDistance(p); }, d2Of, [](int, double) { return false; },
                floor > 0 ? floor * floor : 0.0, hint, best, arg);
  if (best < 0) return std::min(floor, 0.0);
  return arg < 0 ? ceiling : std::sqrt(best);
}

namespace {

// the ray p + t inv^-1 (inv: componentwise inverse of the direction) meets the box for some t in [t0, t1]
bool slabHits(const Aabb& box, const Vec3& p, const Vec3& inv, double t0, double t1) {
  for (int k = 0; k < 3; ++k) {
    double a = (box.lo[k] - p[k]) * inv[k], b = (box.hi[k] - p[k]) * inv[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

// Moeller-Trumbore: the line p + t d meets triangle (a, b, c) at parameter t; det < 0 means it
// leaves through the face's front (the side its winding makes outward)
bool rayTriangle(const Vec3& p, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c, double& t, double& det) {
  const Vec3 e1 = b - a, e2 = c - a, q = d.cross(e2);
  det = e1.dot(q);
  if (det == 0.0) return false;
  const Vec3 s = p - a;
  const double u = s.dot(q) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 r = s.cross(e1);
  const double v = d.dot(r) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  t = e2.dot(r) / det;
  return true;
}

}  // namespace

int SurfaceQuery::signedCrossings(const Vec3& p, const Vec3& d) const {
  const Vec3 inv(1.0 / d.x(), 1.0 / d.y(), 1.0 / d.z());
  int sum = 0;
  tree_.visit([&](const Aabb& box) { return slabHits(box, p, inv, 0.0, std::numeric_limits<double>::infinity()); },
              [&](int t) {
                const auto& f = mesh_->triangles[t];
                double tt, det;
                if (rayTriangle(p, d, mesh_->vertices[f[0]], mesh_->vertices[f[1]], mesh_->vertices[f[2]], tt, det) && tt > 0.0)
                  sum += det < 0.0 ? 1 : -1;
                return false;
              });
  return sum;
}

bool SurfaceQuery::segmentCrosses(const Vec3& a, const Vec3& b) const {
  const Vec3 d = b - a;
  const double l = d.norm();
  double t;
  int tri;
  return l > 0 && firstHit(a, d / l, 0.0, t, tri, l);
}

bool SurfaceQuery::firstHit(const Vec3& p, const Vec3& d, double t_min, double& t_hit, int& triangle, double t_max) const {
  const Vec3 inv(1.0 / d.x(), 1.0 / d.y(), 1.0 / d.z());
  double best = t_max;
  int best_tri = -1;
  tree_.visit([&](const Aabb& box) { return slabHits(box, p, inv, t_min, best); },  // pruned by the nearest hit
              [&](int t) {
                const auto& f = mesh_->triangles[t];
                double tt, det;
                if (rayTriangle(p, d, mesh_->vertices[f[0]], mesh_->vertices[f[1]], mesh_->vertices[f[2]], tt, det) && tt > t_min && tt < best) {
                  best = tt;
                  best_tri = t;
                }
                return false;
              });
  if (best_tri < 0) return false;
  t_hit = best;
  triangle = best_tri;
  return true;
}

bool SurfaceQuery::inside(const Vec3& p) const {
  int in = 0, out = 0;
  for (const Vec3& d : rayDirections()) {
    (signedCrossings(p, d) != 0 ? in : out) += 1;
    if (2 * in > kRays) return true;
    if (2 * out > kRays) return false;
  }
  return 2 * in > kRays;
}

double SurfaceQuery::signedDistance(const Vec3& p) const {
  const double d = surfaceDistance(p);
  return inside(p) ? -d : d;
}

namespace {
// the point where segment [p, q] passes through triangle (a, b, c), if it does
bool segmentThroughTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& hit) {
  double t = 0, det = 0;
  if (!rayTriangle(p, q - p, a, b, c, t, det) || t < 0 || t > 1) return false;
  hit = p + t * (q - p);
  return true;
}
}  // namespace

void triangleCrossings(const std::array<Vec3, 3>& t, const std::array<Vec3, 3>& u, std::vector<Vec3>& out) {
  Vec3 hit;
  for (int k = 0; k < 3; ++k) {
    if (segmentThroughTriangle(t[k], t[(k + 1) % 3], u[0], u[1], u[2], hit)) out.push_back(hit);
    if (segmentThroughTriangle(u[k], u[(k + 1) % 3], t[0], t[1], t[2], hit)) out.push_back(hit);
  }
}

}  // namespace graspgen
