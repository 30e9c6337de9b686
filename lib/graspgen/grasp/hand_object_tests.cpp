// The hand against the object and against itself, link by link: the exact tests the stages ask
// (FCL's answers, with cheaper distance queries and ray tests first where they decide the same).
#include "graspgen/grasp/hand_object_tests.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/grasp/contact_surface.hpp"
#include "graspgen/grasp/link_certificates.hpp"
#include "graspgen/grasp/stage_timer.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

namespace graspgen {
namespace {

// the distance queries decide a shape's collision only this far (m) from the boundary case: FCL's
// tests, which decide the rest, would say the same there (its GJK tolerance is 1e-6)
constexpr double kShapeMargin = 1e-5;

// clips [a, b] to the part outside the ball (c, r); false when nothing of it is outside. A segment
// crossing the ball keeps its longer outside part (core segments end in the ball, not through it)
bool clipOutsideBall(Vec3& a, Vec3& b, const Vec3& c, double r) {
  const bool a_in = (a - c).norm() < r, b_in = (b - c).norm() < r;
  if (!a_in && !b_in) return true;
  if (a_in && b_in) return false;
  if (a_in) std::swap(a, b);  // now a outside, b inside: move b to the ball's boundary
  const Vec3 d = b - a;
  const double A = d.squaredNorm(), B = 2 * d.dot(a - c), C = (a - c).squaredNorm() - r * r;
  const double t = (-B - std::sqrt(std::max(0.0, B * B - 4 * A * C))) / (2 * A);  // first entry
  b = a + std::clamp(t, 0.0, 1.0) * d;
  return true;
}

}  // namespace

bool linkBuried(const PlannerModel& m, PlannerData& d, int link) {
  // a shape that does not touch the surface is wholly in or out: a point of it tells which
  for (const LinkShape& s : m.hand.links[link].shapes) {
    const Vec3 c_O = d.X_OP * (d.hand.X_PL[link] * s.X_LS * s.p_S_witness);
    if (m.object.surface().inside(c_O)) return true;
  }
  return false;
}

bool tipLinkCollides(const PlannerModel& m, PlannerData& d, int finger) {
  const Finger& F = m.hand.fingers[finger];
  const Vec3 tip_O = d.X_OP * fingertipCentre(m.hand, d.hand, finger);
  // the fingertip sphere must touch, not sink: exact distance to the mesh, and outside it
  if (m.object.surface().surfaceDistance(tip_O) < F.tip_radius - m.options.contact_tolerance) return true;
  if (m.object.surface().inside(tip_O)) return true;
  // other geometry of the tip link: its core segments outside the fingertip ball must not cross the
  // surface (a cheap certain collision), then FCL, whose contacts inside the ball are the contact
  const double ball = F.tip_radius + m.options.contact_tolerance;
  const Pose X_OL = d.X_OP * d.hand.X_PL[F.tip_link];
  for (const auto& [a_L, b_L] : m.cores[F.tip_link]) {
    Vec3 a = X_OL * a_L, b = X_OL * b_L;
    if (clipOutsideBall(a, b, tip_O, ball) && m.object.surface().segmentCrosses(a, b)) return true;
  }
  fcl::CollisionRequestd req(16, true);
  const auto& objects = d.collision.objects[F.tip_link];
  for (size_t i = 0; i < objects.size(); ++i) {
    if (int(i) == m.tip_sphere_shape[finger]) continue;  // the exact distance test above covers it
    const auto& co = objects[i];
    if (!co->getAABB().overlap(m.object_collision.aabb())) continue;
    {
      fcl::CollisionResultd hit;  // boolean first: most tip shapes touch nothing
      m.object_collision.collide(*co, fcl::CollisionRequestd(), hit);
      if (!hit.isCollision()) continue;
    }
    fcl::CollisionResultd res;
    m.object_collision.collide(*co, req, res);
    for (size_t i = 0; i < res.numContacts(); ++i)
      if ((res.getContact(i).pos - tip_O).norm() > F.tip_radius + m.options.contact_tolerance) return true;
  }
  return false;
}

bool coreCrossesSurface(const PlannerModel& m, PlannerData& d, int link) {
  for (const auto& [a_L, b_L] : m.cores[link]) {
    const Pose X_OL = d.X_OP * d.hand.X_PL[link];
    if (m.object.surface().segmentCrosses(X_OL * a_L, X_OL * b_L)) return true;
  }
  return false;
}

ShapeVerdict shapeVerdict(const PlannerModel& m, PlannerData& d, int l, size_t i, const Pose& X_OL, double margin, double& clear,
                          double clear_cap) {
  const ShapeBounds& sb = m.shape_bounds[l][i];
  const SurfaceQuery& surface = m.object.surface();
  clear = -1;
  if (sb.kind == ShapeBounds::Kind::Other) return ShapeVerdict::Unknown;
  const Vec3 a = X_OL * sb.a;
  if (sb.kind == ShapeBounds::Kind::Sphere) {
    // the exact distance is FCL's sphere-triangle test itself (up to rounding), at any distance:
    // a closing link's bisection ends within the margin, so a band left to FCL would cost most
    const double dist = surface.distanceBeyond(a, sb.r, &d.nearest_triangle[l][i], sb.r + margin + clear_cap);
    if (dist <= sb.r) return ShapeVerdict::Touches;
    clear = dist - sb.r - margin;
    return ShapeVerdict::Free;
  }
  // a cylinder: free when its outer capsule is, touching when a surface point lies in its inner one
  if (!surface.segmentWithin(a, X_OL * sb.b, sb.r + margin)) return ShapeVerdict::Free;
  const double inner = sb.ir - margin;
  if (inner > 0 && surface.segmentWithin(X_OL * sb.ia, X_OL * sb.ib, inner)) return ShapeVerdict::Touches;
  return ShapeVerdict::Unknown;
}

bool linkTouchesObject(const PlannerModel& m, PlannerData& d, int link) {
  const Pose X_OL = d.X_OP * d.hand.X_PL[link];
  const auto& shapes = d.collision.objects[link];
  for (size_t i = 0; i < shapes.size(); ++i) {
    double clear;
    // (a yes/no test: a sphere's distance is not searched past the margin)
    const ShapeVerdict v = shapeVerdict(m, d, link, i, X_OL, kShapeMargin, clear, 0.0);
    if (v == ShapeVerdict::Touches) return true;
    if (v == ShapeVerdict::Free || !shapes[i]->getAABB().overlap(m.object_collision.aabb())) continue;
    fcl::CollisionResultd res;
    m.object_collision.collide(*shapes[i], fcl::CollisionRequestd(), res);
    if (res.isCollision()) return true;
  }
  return false;
}

namespace {

// shape i of link l's bounding segment [p, q] and radius in the palm frame: a sphere's centre, a
// cylinder's axis (its outer capsule), else its bounding ball's centre
double boundingCapsule(const PlannerModel& m, const PlannerData& d, int l, size_t i, Vec3& p, Vec3& q) {
  const ShapeBounds& sb = m.shape_bounds[l][i];
  const Pose& X = d.hand.X_PL[l];
  if (sb.kind == ShapeBounds::Kind::Other) {
    p = q = X * m.link_balls[l][i].first;
    return m.link_balls[l][i].second;
  }
  p = X * sb.a;
  q = X * sb.b;
  return sb.r;
}

}  // namespace

double linksGap(const PlannerModel& m, const PlannerData& d, int a, int b) {
  double gap = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < m.shape_bounds[a].size(); ++i) {
    Vec3 p, q;
    const double ra = boundingCapsule(m, d, a, i, p, q);
    for (size_t j = 0; j < m.shape_bounds[b].size(); ++j) {
      Vec3 u, v;
      const double r = ra + boundingCapsule(m, d, b, j, u, v);
      gap = std::min(gap, std::sqrt(segmentSegmentDistance2(p, q, u, v)) - r - kShapeMargin);
    }
  }
  return gap;
}

bool linksTouch(const PlannerModel& m, PlannerData& d, int a, int b) {
  if (m.hand.collisionAllowed(a, b)) return false;
  const auto &sa = d.collision.objects[a], &sb = d.collision.objects[b];
  for (size_t i = 0; i < sa.size(); ++i) {
    Vec3 p, q;
    const double ra = boundingCapsule(m, d, a, i, p, q);
    for (size_t j = 0; j < sb.size(); ++j) {
      Vec3 u, v;
      const double r = ra + boundingCapsule(m, d, b, j, u, v) + kShapeMargin;
      if (segmentSegmentDistance2(p, q, u, v) > r * r) continue;
      if (!sa[i]->getAABB().overlap(sb[j]->getAABB())) continue;
      fcl::CollisionResultd res;
      fcl::collide(sa[i].get(), sb[j].get(), fcl::CollisionRequestd(), res);
      if (res.isCollision()) return true;
    }
  }
  return false;
}

bool fingerCollides(const PlannerModel& m, PlannerData& d, int finger) {
  StageTimer timer(d.outcome.counts.t_collision);
  const Finger& F = m.hand.fingers[finger];
  // a ray test per link first: a link whose core segment crosses the surface collides for sure.
  // The link that crossed last first: the next candidate, a neighbouring surface point, usually
  // sends the same link through the object (the answer, an OR over the links, is the same)
  int& last = d.core_hit[finger];
  if (last >= 0 && coreCrossesSurface(m, d, last)) { ++d.outcome.counts.finger_object_collisions; return true; }
  for (int l : F.links)
    if (l != F.tip_link && l != last && coreCrossesSurface(m, d, l)) {
      last = l;
      ++d.outcome.counts.finger_object_collisions;
      return true;
    }
  for (int l : F.links) {
    const bool hit = l == F.tip_link ? tipLinkCollides(m, d, finger) : linkTouchesObject(m, d, l);
    if (hit) { ++d.outcome.counts.finger_object_collisions; return true; }
  }
  for (int l : F.links)
    if (linkBuried(m, d, l)) { ++d.outcome.counts.buried_links; return true; }
  // against the palm, the fingers already placed or left at rest (paper: fingers 1..i), and its
  // own non-adjacent links
  for (int l : F.links)
    for (size_t k = 0; k < m.hand.links.size(); ++k) {
      const int owner = m.link_finger_order[k];
      if (owner > finger || (owner == finger && int(k) <= l)) continue;
      if (linksTouch(m, d, l, int(k))) { ++d.outcome.counts.finger_finger_collisions; return true; }
    }
  return false;
}

bool movingLinksHitObject(const PlannerModel& m, PlannerData& d, int finger, const std::vector<int>& moving, double t, int* touched, int first) {
  const Finger& F = m.hand.fingers[finger];
  auto hits = [&](int l) {
    bool moved = false;
    for (int j : moving) moved |= m.moves_link[j][l];
    return moved && linkHitsObject(m, d, l, t, d.link_speed[l], false);
  };
  if (first >= 0 && hits(first)) {
    if (touched) *touched = first;
    return true;
  }
  for (int l : F.links) {
    if (l == first || !hits(l)) continue;
    if (touched) *touched = l;
    return true;
  }
  return false;
}

bool fingerHitsHand(const PlannerModel& m, PlannerData& d, int finger) {
  const Finger& F = m.hand.fingers[finger];
  for (int l : F.links)
    for (size_t k = 0; k < m.hand.links.size(); ++k) {
      const int owner = m.link_finger_order[k];
      if (owner == finger && int(k) <= l) continue;  // own links: each pair once
      if (m.rest_overlap[l][k]) continue;  // touching in the model's own rest pose: not a stop
      if (linksCollide(m.hand, d.collision, l, int(k))) return true;
    }
  return false;
}

bool handHitsObject(const PlannerModel& m, PlannerData& d, double s) {
  // the same OR over every link and test, in a cheaper order: the link that touched last first
  // (the retreat moves the hand by a step between calls), then the ray test of every link (a
  // certain collision), then the rest (links certified at s answer at once: every point moves by
  // |ds| along the retreat)
  const int links = int(m.hand.links.size());
  const int last = d.last_hit_link >= 0 && d.last_hit_link < links ? d.last_hit_link : -1;
  if (last >= 0 && linkHitsObject(m, d, last, s, 1.0, false)) return true;
  for (int l = 0; l < links; ++l)
    if (l != last && !certifiedFree(d, l, s) && coreCrossesSurface(m, d, l)) {
      d.last_hit_link = l;
      return true;
    }
  for (int l = 0; l < links; ++l)
    if (l != last && linkHitsObject(m, d, l, s, 1.0, true)) {
      d.last_hit_link = l;
      return true;
    }
  return false;
}

bool linkContact(const PlannerModel& m, PlannerData& d, int finger, int link, LinkTouch& out) {
  // the link overlaps the surface by the last bisection step: its touch point (linkTouchPoint),
  // snapped onto the mesh (exact closest point and triangle); the normal is the triangle's
  // outward normal (FCL's nearest points are no help here: it leaves them unset at zero distance)
  Vec3 p_link;
  if (!linkTouchPoint(m.hand, d.collision, link, m.object_collision, m.object.mesh, p_link)) return false;
  Vec3 closest;
  int tri = -1;
  if (m.object.surface().surfaceDistance(p_link, &closest, &tri) > m.options.contact_tolerance || tri < 0) return false;
  out.finger = finger;
  out.link = link;
  out.p = closest;
  out.n = m.object.mesh.faceNormal(tri);
  out.triangle = tri;
  double sharp = 0;
  surfaceProperties(m, closest, tri, out.curvature_score, sharp);
  out.passes = sharp >= m.options.sharp_edge_distance;
  return true;
}

}  // namespace graspgen
