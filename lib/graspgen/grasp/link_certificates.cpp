// Clearance certificates: a shape whose bounding ball clears the surface by c is, as long as none
// of its points moves by more than c, free (its origin outside) or buried (inside), so the sweeps
// (the palm's retreat, the links' closing) answer for its link at once over that stretch of their
// parameter: the same answers as the full tests, fewer of them. The parameter's scale: speed, the
// most a link point moves per unit.
#include "graspgen/grasp/link_certificates.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/grasp/hand_object_tests.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

namespace graspgen {

void clearCertificates(PlannerData& d) {
  std::fill(d.free_lo.begin(), d.free_lo.end(), 1.0);
  std::fill(d.free_hi.begin(), d.free_hi.end(), 0.0);
  std::fill(d.hit_lo.begin(), d.hit_lo.end(), 1.0);
  std::fill(d.hit_hi.begin(), d.hit_hi.end(), 0.0);
}

double ballClearance(const PlannerModel& m, PlannerData& d, int l, double floor) {
  const Pose X_OL = d.X_OP * d.hand.X_PL[l];
  double clear = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < m.link_balls[l].size(); ++i) {
    const auto& [c_L, r] = m.link_balls[l][i];
    clear = std::min(clear, m.object.surface().distanceBeyond(X_OL * c_L, r + floor, &d.nearest_triangle[l][i]) - r - floor);
  }
  return clear;
}

void certify(const PlannerModel& m, std::vector<double>& lo, std::vector<double>& hi, int l, double t, double clear, double speed) {
  if (!m.certificates || !(clear > 0) || !(speed > 0)) return;
  lo[l] = t - clear / speed;
  hi[l] = t + clear / speed;
}

double linkSpeed(const PlannerModel& m, int link, const std::vector<int>& moving, const VecX& q0, const VecX& q1) {
  double v = 0;
  for (int j : moving) v += std::abs(q1[j] - q0[j]) * m.link_reach[j][link];
  return v;
}

bool linkHitsObject(const PlannerModel& m, PlannerData& d, int l, double t, double speed, bool core_tested) {
  if (certifiedFree(d, l, t)) {
    // free here: renew the certificate from here when it would not reach the next step
    if (t + d.sweep_step > d.free_hi[l]) certify(m, d.free_lo, d.free_hi, l, t, ballClearance(m, d, l, kClearanceMargin), speed);
    return false;
  }
  if (d.hit_lo[l] <= t && t <= d.hit_hi[l]) return true;
  if (!core_tested && coreCrossesSurface(m, d, l)) return true;
  // the same answer as FCL's test and linkBuried, shape by shape: a shape whose bounds clear the
  // surface cannot touch it, and is buried when a point of it is inside
  const Pose X_OL = d.X_OP * d.hand.X_PL[l];
  const auto& shapes = d.collision.objects[l];
  double clear = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < shapes.size(); ++i) {
    // a sphere: its distance query decides, and gives the certificate's clearance; other shapes:
    // their bounding ball's clearance, then FCL
    double c = -1;
    if (m.shape_bounds[l][i].kind == ShapeBounds::Kind::Sphere) {
      if (shapeVerdict(m, d, l, i, X_OL, kClearanceMargin, c) == ShapeVerdict::Touches) return true;
      clear = std::min(clear, c > 0 ? c : -1.0);  // Free (a sphere is never Unknown)
      continue;
    }
    const Vec3 c_O = X_OL * m.link_balls[l][i].first;
    const double r = m.link_balls[l][i].second + kClearanceMargin;
    c = m.object.surface().distanceBeyond(c_O, r, &d.nearest_triangle[l][i]) - r;
    if (c > 0) {
      clear = std::min(clear, c);
      continue;
    }
    // (a cylinder's capsules, which spare FCL in the fingertip search, cost more than they save
    // here: a closing link ends near the surface, where they cannot tell)
    clear = -1;
    const fcl::CollisionObjectd& o = *shapes[i];
    if (!o.getAABB().overlap(m.object_collision.aabb())) continue;
    fcl::CollisionResultd res;
    m.object_collision.collide(o, fcl::CollisionRequestd(), res);
    if (res.isCollision()) return true;
  }
  for (size_t i = 0; i < shapes.size(); ++i) {
    const LinkShape& shape = m.hand.links[l].shapes[i];
    if (!m.object.surface().inside(X_OL * (shape.X_LS * shape.p_S_witness))) continue;
    const Vec3 c_O = X_OL * m.link_balls[l][i].first;
    // buried: for as long as its ball stays clear of the surface, when it was
    const double r = m.link_balls[l][i].second + kClearanceMargin;
    const double c = m.object.surface().distanceBeyond(c_O, r, &d.nearest_triangle[l][i]) - r;
    certify(m, d.hit_lo, d.hit_hi, l, t, c, speed);
    return true;
  }
  certify(m, d.free_lo, d.free_hi, l, t, clear, speed);
  return false;
}

}  // namespace graspgen
