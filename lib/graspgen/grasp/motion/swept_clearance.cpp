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
// a cylinder's capsule distance is searched to within this factor (a lower bound down to D /
// 1.1): near a rough surface the exact one opens many more tree boxes. A looser one shortens
// the steps of long links that hug a smooth object: for the whole run, 0 / 0.1 / 0.25 cost the
// Allegro on glmark2's asteroid-high 2.41 / 2.20 / 2.18 CPU s and the Barrett on the bottle
// 3.56 / 3.71 / 3.92 (the same lists)
constexpr double kCapsuleSlack = 0.1;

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

// the largest of MotionModel::levels in (above, ceiling] at which box shape i of link l grown by
// it is clear of the object (0: none). A box clear grown by a level is clear grown by any lower
// one, so the search may start anywhere: at the level this shape had at its last query
// (MotionScratch::box_level), a link's distance changing little from one step of a sweep to the
// next, then up while clear, else down to the first clear
double grownBoxClear(const PlannerModel& m, PlannerData& d, int l, size_t i, double above, double ceiling) {
  const std::vector<double>& levels = m.motion->levels;
  int hi = 0, lo = int(levels.size()) - 1;  // the levels in range: levels[hi..lo], largest first
  while (hi <= lo && levels[size_t(hi)] > ceiling * (1 + 1e-9)) ++hi;
  while (lo >= hi && levels[size_t(lo)] <= above) --lo;
  if (hi > lo) return 0.0;
  int& last = d.motion.box_level[size_t(l)][i];
  int k = std::clamp(last, hi, lo);
  auto clear = [&](int j) { return !grownBoxTouches(m, d, l, i, size_t(j)); };
  if (clear(k)) {
    while (k > hi && clear(k - 1)) --k;
  } else {
    do ++k; while (k <= lo && !clear(k));
    if (k > lo) return 0.0;
  }
  last = k;
  return levels[size_t(k)];
}

}  // namespace

double linkClearance(const PlannerModel& m, PlannerData& d, int l, double floor, double ceiling) {
  const Pose X_OL = d.X_OP * d.hand.X_PL[l];
  const SurfaceQuery& surface = m.object.surface();
  double clear = std::numeric_limits<double>::infinity();
  bool posed = false;
  for (size_t i = 0; i < m.link_balls[l].size(); ++i) {
    // the bounding ball, up to ceiling (a walk that opens no box farther): exact for a sphere, a
    // lower bound for any shape; one clear by ceiling is done
    const auto& [c_L, r] = m.link_balls[l][i];
    const double ball = surface.distanceBeyond(X_OL * c_L, r + floor, &d.nearest_triangle[l][i], r + ceiling);
    double bound = ball >= r + ceiling ? ceiling : ball - r;
    const ShapeBounds& sb = m.shape_bounds[l][i];
    if (ball >= r + ceiling || sb.kind == ShapeBounds::Kind::Sphere) {
    } else if (sb.kind == ShapeBounds::Kind::Cylinder) {
      // its outer capsule (which holds it): the distance of its axis segment to the surface, up
      // to ceiling, less its radius; one tree walk (FCL's distance of a cylinder to a mesh costs
      // far more, and a ladder of capsule tests gave a bound within a factor 2 for several walks)
      // (at ceiling, farther: clear by ceiling, also when floor = ceiling, handClearBy's test)
      const double s = surface.segmentDistanceBeyond(X_OL * sb.a, X_OL * sb.b, sb.r + floor, sb.r + ceiling, &d.nearest_triangle[l][i], kCapsuleSlack);
      if (s >= sb.r + ceiling) bound = std::max(bound, ceiling);
      else if (s > sb.r + floor) bound = std::max(bound, s - sb.r);
    } else if (!m.motion->grown_boxes[l][i].empty()) {
      bound = std::max(bound, grownBoxClear(m, d, l, i, std::max(bound, floor), ceiling));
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
  // per shape, the cheapest test that decides: its bounding ball (one tree walk), then a
  // sphere's exact distance, a cylinder's outer capsule clear or inner capsule near (one walk
  // each), and FCL only when those do not decide (a grown cylinder or box not touching, FCL's
  // distance for a mesh)
  const Pose X_OL = d.X_OP * d.hand.X_PL[l];
  const SurfaceQuery& surface = m.object.surface();
  bool posed = false;
  auto pose = [&] {
    if (!posed) poseLinkShapes(m, d, l);
    posed = true;
  };
  for (size_t i = 0; i < m.link_balls[l].size(); ++i) {
    const auto& [c_L, r] = m.link_balls[l][i];
    if (surface.distanceBeyond(X_OL * c_L, r + c, &d.nearest_triangle[l][i], r + c) >= r + c) continue;
    const ShapeBounds& sb = m.shape_bounds[l][i];
    if (sb.kind == ShapeBounds::Kind::Sphere) {
      if (surface.surfaceDistance(X_OL * sb.a) - sb.r < c) return false;
    } else if (sb.kind == ShapeBounds::Kind::Cylinder) {
      if (surface.segmentDistanceBeyond(X_OL * sb.a, X_OL * sb.b, sb.r + c, sb.r + c, &d.nearest_triangle[l][i]) >= sb.r + c) continue;
      // the capsule inside the cylinder is within c of the surface, so the cylinder is
      if (surface.segmentWithin(X_OL * sb.ia, X_OL * sb.ib, sb.ir + c)) return false;
      const bool grown = std::abs(m.options.motion.clearance - c) < 1e-12;
      pose();
      if (grown ? grownCylinderTouches(m, d, l, i) : m.object_collision.distance(*d.collision.objects[l][i]) < c) return false;
    } else if (!m.motion->grown_boxes[l][i].empty() && std::abs(m.motion->levels[0] - c) < 1e-12) {
      if (grownBoxTouches(m, d, l, i, 0)) return false;
    } else {
      pose();
      if (m.object_collision.distance(*d.collision.objects[l][i]) < c) return false;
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
  auto clear = [&](int l) { return linkClearBy(m, d, l, c); };
  if (last >= 0 && last < links && !clear(last)) return false;
  for (int l = 0; l < links; ++l)
    if (l != last && !clear(l)) {
      last = l;
      return false;
    }
  for (int l = 0; l < links; ++l)
    if (linkBuried(m, d, l)) {
      last = -1;  // inside, not near: no one link to blame
      return false;
    }
  return true;
}

namespace {

// Conservative advancement from both ends of a step: a point of a link that touched the surface
// at t in [t0, t1] moved at most v (t - t0) from where it was at t0 and v (t1 - t) to where it
// is at t1, so lower bounds D0 and D1 of the link's distance to the surface at t0 and t1 with
// D0 + D1 > v (t1 - t0) show the whole step free (one-sided, D0 alone shows [t0, t0 + D0 / v]).
// A step is aimed where that holds if the distance goes on changing as it did over the last
// step: a link that slides along the object at a constant gap (a finger hugging it while the
// palm comes in) is certified in half the queries; one coming at it falls back to one side
// (LinkMarch, motion_model.hpp, is a link's state).
struct LinkSweep {
  const PlannerModel& m;
  PlannerData& d;
  const HandSweep& s;
  double resolution;

  // the most link l's points move per unit t (never 0: steps divide by it)
  double speed(int l) const { return std::max(s.speed[l], 1e-12); }
  // a lower bound of link l's distance to the surface at t; 0 where it may touch (the hand posed at t)
  double clearanceAt(int l, double t) const {
    s.pose(t);
    const double D = linkClearance(m, d, l, resolution, m.options.motion.clearance);
    return D > resolution ? D - kMargin : 0.0;
  }
  // after an evaluation at k.t0 (the hand still posed there): the next one, or done; false when
  // link l touches the object there
  bool plan(int l, LinkMarch& k) const {
    const double until = s.until[l], v = speed(l);
    k.aimed = false;
    if (k.D0 <= 0) {  // near enough to touch: tested, then a step of the resolution (the last onto until)
      poseLinkShapes(m, d, l);
      if (linkTouchesObject(m, d, l)) return false;
      k.done = k.t0 >= until;
      k.next = std::min(until, k.t0 + resolution / v);
      return true;
    }
    const double one_sided = k.D0 / v;
    k.done = k.t0 + one_sided >= until;
    // D0 + D0 + rate dt > v dt, with a tenth kept in hand
    const double aimed = k.rate < v ? 0.9 * 2 * k.D0 / (v - k.rate) : 0.0;
    k.aimed = aimed > 1.2 * one_sided;
    k.next = k.aimed ? std::min(until, k.t0 + aimed) : k.t0 + one_sided;
    return true;
  }
  // link l evaluated at k.next; false when it touches the object
  bool step(int l, LinkMarch& k) const {
    const double t1 = k.next, D1 = clearanceAt(l, t1);
    k.rate = (D1 - k.D0) / (t1 - k.t0);
    if (k.aimed && !(k.D0 + D1 > speed(l) * (t1 - k.t0))) {
      // not shown free from both ends: on from the one-sided step
      k.next = k.t0 + k.D0 / speed(l);
      k.aimed = false;
      return true;
    }
    k.t0 = t1, k.D0 = D1;
    return plan(l, k);
  }
};

// a blocked sweep's answer (false), with where (optional out) the link of k touched: k.t0
bool touchedAt(const LinkMarch& k, double* touched_at) {
  if (touched_at) *touched_at = k.t0;
  return false;
}

}  // namespace

std::vector<double> sweepStart(const PlannerModel& m, PlannerData& d, const HandSweep& s, double resolution) {
  const LinkSweep sweep{m, d, s, resolution};
  std::vector<double> start(m.hand.links.size(), 0.0);
  for (size_t l = 0; l < start.size(); ++l)
    if (s.until[l] >= 0) start[l] = sweep.clearanceAt(int(l), 0.0);
  return start;
}

bool sweepFree(const PlannerModel& m, PlannerData& d, const HandSweep& s, double resolution, double* touched_at) {
  // every link from t = 0, then always the one whose next evaluation comes first: a blocked
  // sweep ends at its first touch, as soon as a march in time finds it
  const int links = int(m.hand.links.size());
  const LinkSweep sweep{m, d, s, resolution};
  std::vector<LinkMarch>& march = d.motion.march;
  march.assign(links, LinkMarch{});
  if (!s.start.empty()) s.pose(0.0);  // where a link's first step is tested (plan)
  for (int l = 0; l < links; ++l) {
    LinkMarch& k = march[size_t(l)];
    k.done = s.until[l] < 0;
    if (k.done) continue;
    k.D0 = s.start.empty() ? sweep.clearanceAt(l, 0.0) : s.start[size_t(l)];
    if (!sweep.plan(l, k)) return touchedAt(k, touched_at);
  }
  for (;;) {
    int first = -1;
    for (int l = 0; l < links; ++l)
      if (!march[size_t(l)].done && (first < 0 || march[size_t(l)].next < march[size_t(first)].next)) first = l;
    if (first < 0) return true;
    if (!sweep.step(first, march[size_t(first)])) return touchedAt(march[size_t(first)], touched_at);
  }
}

bool sweepSelfFree(const PlannerModel& m, PlannerData& d, const HandSweep& s, const std::vector<double>& joint_speed, double step) {
  const auto& pairs = m.motion->self_pairs;
  double fastest = 0;
  for (double v : joint_speed) fastest = std::max(fastest, v);
  if (fastest <= 0) return true;  // a rigid motion: the hand as it is at the grasp
  const int n = std::max(1, int(std::ceil(fastest / step)));
  std::vector<char>& touched = d.motion.pair_touched;
  std::vector<char>& posed = d.motion.link_posed;
  touched.assign(pairs.size(), 0);
  posed.resize(m.hand.links.size());
  // a pair whose bounding capsules are g apart at t cannot touch before t + g / (their speeds)
  // (palm frame): its samples up to there are apart, not tested
  std::vector<double>& apart_until = d.motion.pair_apart_until;
  apart_until.assign(pairs.size(), -1.0);
  bool any = false;
  for (int k = 0; k <= n; ++k) {
    const double t = double(k) / n;
    s.pose(t);
    std::fill(posed.begin(), posed.end(), 0);
    auto pose = [&](int l) {
      if (!posed[size_t(l)]) poseLinkShapes(m, d, l);
      posed[size_t(l)] = 1;
    };
    for (size_t p = 0; p < pairs.size(); ++p) {
      const auto [a, b] = pairs[p];
      const double v = joint_speed[a] + joint_speed[b];
      if (v <= 0) continue;  // neither moves: as it is at the grasp
      if (k == n && !touched[p]) continue;  // the end decides only for a pair touched on the way
      bool hit = false;
      if (t >= apart_until[p]) {
        if (const double gap = linksGap(m, d, a, b); gap > 0) {
          apart_until[p] = t + gap / v;
        } else {
          pose(a), pose(b);
          hit = linksTouch(m, d, a, b);
        }
      }
      if (k < n && hit) touched[p] = any = true;
      if (k == n && !hit) return false;  // touching on the way, apart at the end
    }
    if (k == n - 1 && !any) return true;  // nothing touched before the end: the end decides nothing
  }
  return true;
}

}  // namespace graspgen
