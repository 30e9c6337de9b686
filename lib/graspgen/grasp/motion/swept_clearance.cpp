#include "graspgen/grasp/motion/swept_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fcl/narrowphase/collision.h>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/grasp/hand_object_tests.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

namespace graspgen {
namespace {

// a certificate keeps this much (m) in hand against rounding in the distance queries
constexpr double kMargin = 1e-6;

}  // namespace

void poseMotionHand(const PlannerModel& m, PlannerData& d, const VecX& q, const Pose& X_OP) {
  forwardKinematics(m.hand, d.hand, q);
  movePalm(d, X_OP);
}

void movePalm(PlannerData& d, const Pose& X_OP) {
  d.X_OP = X_OP;
  d.X_PO = X_OP.inverse();
}

void poseLinkShapes(const PlannerModel& m, PlannerData& d, int l) {
  const Pose X_OL = d.X_OP * d.hand.X_PL[l];
  const auto& shapes = m.hand.links[l].shapes;
  for (size_t i = 0; i < shapes.size(); ++i) {
    fcl::CollisionObjectd& o = *d.collision.objects[l][i];
    o.setTransform(X_OL * shapes[i].X_LS);
    o.computeAABB();
  }
}

namespace {

// o, a grown copy of shape i of link l, placed where that shape is (link l posed at d.X_OP),
// touches the object
bool grownTouches(const PlannerModel& m, PlannerData& d, int l, size_t i, fcl::CollisionObjectd& o) {
  o.setTransform(d.X_OP * d.hand.X_PL[l] * m.hand.links[l].shapes[i].X_LS);
  o.computeAABB();
  if (!o.getAABB().overlap(m.object_collision.aabb())) return false;
  fcl::CollisionResultd res;
  m.object_collision.collide(o, fcl::CollisionRequestd(), res);
  return res.isCollision();
}

// shape i of link l grown by MotionModel::levels[k] touches the object
bool grownBoxTouches(const PlannerModel& m, PlannerData& d, int l, size_t i, size_t k) {
  return grownTouches(m, d, l, i, *d.motion.grown_boxes[l][i][k]);
}

// shape i of link l, a cylinder, grown by the clearance touches the object
bool grownCylinderTouches(const PlannerModel& m, PlannerData& d, int l, size_t i) {
  return grownTouches(m, d, l, i, *d.motion.grown_cylinders[l][i]);
}

}  // namespace

double linkClearance(const PlannerModel& m, PlannerData& d, int l, double floor, double ceiling) {
  const Pose X_OL = d.X_OP * d.hand.X_PL[l];
  const SurfaceQuery& surface = m.object.surface();
  const std::vector<double>& levels = m.motion->levels;
  double clear = std::numeric_limits<double>::infinity();
  bool posed = false;
  for (size_t i = 0; i < m.link_balls[l].size(); ++i) {
    // the bounding ball: exact for a sphere, a lower bound for any shape
    const auto& [c_L, r] = m.link_balls[l][i];
    double bound = surface.distanceBeyond(X_OL * c_L, r + floor, &d.nearest_triangle[l][i]) - r;
    const ShapeBounds& sb = m.shape_bounds[l][i];
    if (bound > ceiling || sb.kind == ShapeBounds::Kind::Sphere) {
    } else if (sb.kind == ShapeBounds::Kind::Cylinder) {
      // its outer capsule (which holds it): the distance of its axis segment to the surface, up
      // to ceiling, less its radius; one tree walk (FCL's distance of a cylinder to a mesh costs
      // far more, and a ladder of capsule tests gave a bound within a factor 2 for several walks)
      // (at ceiling, farther: clear by ceiling, also when floor = ceiling, handClearBy's test)
      const double s = surface.segmentDistanceBeyond(X_OL * sb.a, X_OL * sb.b, sb.r + floor, sb.r + ceiling, &d.nearest_triangle[l][i]);
      if (s >= sb.r + ceiling) bound = std::max(bound, ceiling);
      else if (s > sb.r + floor) bound = std::max(bound, s - sb.r);
    } else if (!m.motion->grown_boxes[l][i].empty()) {
      // a box: the first of its grown boxes (the levels at or below ceiling, largest first) clear
      for (size_t k = 0; k < levels.size(); ++k)
        if (levels[k] <= ceiling * (1 + 1e-9) && levels[k] > floor && !grownBoxTouches(m, d, l, i, k)) {
          bound = std::max(bound, levels[k]);
          break;
        }
    } else {
      if (!posed) poseLinkShapes(m, d, l);
      posed = true;
      bound = std::max(bound, m.object_collision.distance(*d.collision.objects[l][i]));
    }
    clear = std::min(clear, bound);
  }
  return clear;
}

bool linkClearBy(const PlannerModel& m, PlannerData& d, int l, double c) {
  const Pose X_OL = d.X_OP * d.hand.X_PL[l];
  poseLinkShapes(m, d, l);
  for (size_t i = 0; i < m.link_balls[l].size(); ++i) {
    const ShapeBounds& sb = m.shape_bounds[l][i];
    if (sb.kind == ShapeBounds::Kind::Sphere) {
      if (m.object.surface().surfaceDistance(X_OL * sb.a) - sb.r < c) return false;
    } else if (sb.kind == ShapeBounds::Kind::Cylinder && m.object.surface().segmentWithin(X_OL * sb.ia, X_OL * sb.ib, sb.ir + c)) {
      // the capsule inside the cylinder is within c of the surface, so the cylinder is: not clear,
      // decided without FCL's cylinder-to-mesh distance (GJK per triangle, 70 % of a Barrett
      // job's motion stage)
      return false;
    } else if (sb.kind == ShapeBounds::Kind::Cylinder && std::abs(m.options.motion.clearance - c) < 1e-12 &&
               !grownCylinderTouches(m, d, l, i)) {
      // clear: the grown cylinder holds every point within c of it
    } else if (!m.motion->grown_boxes[l][i].empty() && std::abs(m.motion->levels[0] - c) < 1e-12) {
      if (grownBoxTouches(m, d, l, i, 0)) return false;
    } else if (m.object_collision.distance(*d.collision.objects[l][i]) < c) {
      return false;
    }
  }
  return true;
}

bool handClearBy(const PlannerModel& m, PlannerData& d, double c) {
  // the link that failed last first (the next opening or palm pose is usually stopped by it),
  // and the inside tests only once every link is clear. A link whose bounds do not show it clear
  // is tested exactly (FCL)
  const int links = int(m.hand.links.size());
  int& last = d.motion.last_blocker;
  auto clear = [&](int l) { return linkClearance(m, d, l, c, c) >= c || linkClearBy(m, d, l, c); };
  if (last >= 0 && last < links && !clear(last)) return false;
  for (int l = 0; l < links; ++l)
    if (l != last && !clear(l)) {
      last = l;
      return false;
    }
  for (int l = 0; l < links; ++l)
    if (linkBuried(m, d, l)) return false;
  return true;
}

bool sweepFree(const PlannerModel& m, PlannerData& d, const HandSweep& s, double resolution) {
  const int links = int(m.hand.links.size());
  std::vector<double>& free_until = d.motion.free_until;
  free_until.assign(links, -1.0);
  double t = 0;
  for (;;) {
    s.pose(t);
    double next = 1;
    for (int l = 0; l < links; ++l) {
      if (s.until[l] < t) continue;
      if (free_until[l] < t) {
        const double v = std::max(s.speed[l], 1e-12);
        const double D = linkClearance(m, d, l, resolution, m.options.motion.clearance);
        if (D > resolution) {
          free_until[l] = t + (D - kMargin) / v;
        } else {
          poseLinkShapes(m, d, l);
          if (linkTouchesObject(m, d, l)) return false;
          free_until[l] = t + resolution / v;
        }
      }
      if (free_until[l] < s.until[l]) next = std::min(next, free_until[l]);
    }
    if (t >= 1) return true;
    t = std::min(1.0, std::max(next, t + 1e-9));
  }
}

bool sweepSelfFree(const PlannerModel& m, PlannerData& d, const HandSweep& s, const std::vector<double>& joint_speed, double step) {
  const auto& pairs = m.motion->self_pairs;
  double fastest = 0;
  for (double v : joint_speed) fastest = std::max(fastest, v);
  if (fastest <= 0) return true;  // a rigid motion: the hand as it is at the grasp
  const int n = std::max(1, int(std::ceil(fastest / step)));
  std::vector<char> touched(pairs.size(), 0);
  bool any = false;
  for (int k = 0; k <= n; ++k) {
    s.pose(double(k) / n);
    for (int l = 0; l < int(m.hand.links.size()); ++l) poseLinkShapes(m, d, l);
    for (size_t p = 0; p < pairs.size(); ++p) {
      const auto [a, b] = pairs[p];
      if (joint_speed[a] <= 0 && joint_speed[b] <= 0) continue;  // neither moves: as it is at the grasp
      const bool hit = linksTouch(m, d, a, b);
      if (k < n && hit) touched[p] = any = true;
      if (k == n && !hit && touched[p]) return false;  // touching on the way, apart at the end
    }
    if (k == n - 1 && !any) return true;  // nothing touched before the end: the end decides nothing
  }
  return true;
}

}  // namespace graspgen
