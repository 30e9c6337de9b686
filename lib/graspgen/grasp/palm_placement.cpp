#include "graspgen/grasp/palm_placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/grasp/closing_joints.hpp"
#include "graspgen/grasp/hand_object_tests.hpp"
#include "graspgen/grasp/link_certificates.hpp"
#include "graspgen/grasp/stage_timer.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace graspgen {
namespace {

// a touching link stops this far (m, at most) from the surface: a re-check finds the hand free
constexpr double kBackoff = 1e-4;

}  // namespace

bool palmCollides(const PlannerModel& m, PlannerData& d) {
  StageTimer timer(d.outcome.counts.t_collision);
  for (size_t l = 0; l < m.hand.links.size(); ++l) {
    if (m.link_finger_order[l] >= 0) continue;
    if (linkCollides(d.collision, int(l), m.object_collision) || linkBuried(m, d, int(l))) return true;
  }
  return false;
}

bool thumbSurelyMisses(const PlannerModel& m, PlannerData& d, double slack) {
  // conservative advancement along the thumb's first closing sweep: while every moving link's
  // balls clear the surface by more than slack, the link moves that far (less slack) untouched
  const Finger& F = m.hand.fingers[0];
  std::vector<int>& moving = d.closing;
  closingJoints(m.hand, d.locked, 0, moving);
  d.q_start = d.q;
  farLimits(m.hand, moving, d.q_start, d.q_close);
  const double floor = slack + kClearanceMargin;
  bool misses = false;
  double t = 0;
  for (int it = 0; it < 64; ++it) {
    for (int j : moving) d.q[j] = d.q_start[j] + t * (d.q_close[j] - d.q_start[j]);
    fingerForwardKinematics(m.hand, d.hand, d.q, 0);
    double step = std::numeric_limits<double>::infinity();
    for (int l : F.links) {
      const double speed = linkSpeed(m, l, moving, d.q_start, d.q_close);
      if (!(speed > 0)) continue;
      step = std::min(step, ballClearance(m, d, l, floor) / speed);
      if (!(step > 0)) break;
    }
    if (!(step > 0)) break;
    t += step;
    if (t >= 1) { misses = true; break; }
  }
  d.q = d.q_start;
  fingerForwardKinematics(m.hand, d.hand, d.q, 0);
  return misses;
}

Retreat retreatUntilFree(const PlannerModel& m, PlannerData& d) {
  StageTimer timer(d.outcome.counts.t_collision);
  const Vec3 back_O = -(d.X_OP.linear() * m.axis->approach_P);
  const Pose X0 = d.X_OP;
  auto at = [&](double s) {
    d.X_OP = X0;
    d.X_OP.translation() += s * back_O;
    d.X_PO = d.X_OP.inverse();
    poseHand(m.hand, d.hand, d.X_OP, d.collision);
  };
  d.touches.clear();
  // 1 cm steps back, then bisection to 0.3 mm of the first free offset (within contact tolerance)
  constexpr double kStep = 0.01;
  clearCertificates(d);
  d.sweep_step = kStep;
  // already free: the frame's stand-off stands
  if (!handHitsObject(m, d, 0.0)) return m.options.require_thumb && thumbSurelyMisses(m, d, 0.0) ? Retreat::ThumbMisses : Retreat::Free;
  double lo = 0, hi = -1;
  for (double s = kStep; s <= m.retreat_max + 1e-12; s += kStep) {
    at(s);
    if (!handHitsObject(m, d, s)) { hi = s; break; }
    lo = s;
  }
  if (hi < 0) return Retreat::Stuck;
  // the bisection ends within [lo, hi + kBackoff]: when the thumb's first sweep cannot touch the
  // object from anywhere there, the frame is lost (no thumb contact) whatever the other fingers do
  if (m.options.require_thumb && thumbSurelyMisses(m, d, hi - lo)) return Retreat::ThumbMisses;
  for (int it = 0; it < 5; ++it) {
    const double mid = 0.5 * (lo + hi);
    at(mid);
    (handHitsObject(m, d, mid) ? lo : hi) = mid;
  }
  // the palm (and every link no finger moves) touching just before the hand came free holds a
  // contact: where it overlaps the surface at the last colliding offset, 0.3 mm from the free one
  if (lo > 0) {
    at(lo);
    for (size_t l = 0; l < m.hand.links.size(); ++l) {
      LinkTouch c;
      if (m.link_finger_order[l] < 0 && linkCollides(d.collision, int(l), m.object_collision) && linkContact(m, d, -1, int(l), c))
        d.touches.push_back(c);
    }
  }
  at(hi + kBackoff);
  return Retreat::Free;
}


}  // namespace graspgen
