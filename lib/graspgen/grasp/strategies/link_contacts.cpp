// contacts: links — power grasps (GraspIt!'s auto-grasp, in graspgen's frames and checks). Each
// finger closes from its rest pose (the pre-shape): its closing joints move together toward their
// far limits; when a link touches the object, the joints that move that link stop and the ones
// beyond it go on (so a proximal contact lets the distal phalanges wrap), until every joint has
// stopped or reached its limit. Every touching link is a point contact with friction, its point
// and normal from the exact nearest points of link and object; force closure over them all.
#include "graspgen/grasp/strategies/link_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "graspgen/core/error.hpp"
#include "graspgen/grasp/closing_joints.hpp"
#include "graspgen/grasp/hand_object_tests.hpp"
#include "graspgen/grasp/link_certificates.hpp"
#include "graspgen/grasp/palm_placement.hpp"
#include "graspgen/grasp/planner_stages.hpp"
#include "graspgen/grasp/stage_timer.hpp"
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {
namespace {

// bisection steps on the closing parameter between the last free and the first touching step
constexpr int kBisections = 14;
// a touching link stops this far (m, at most: travel bounds every point's motion) from the surface
constexpr double kBackoff = 1e-4;

}  // namespace

void closeFingerLinks(const PlannerModel& m, PlannerData& d, int finger) {
  const Finger& F = m.hand.fingers[finger];
  // per-thread scratch, no allocation per sweep: the closing joints, start and far configurations
  std::vector<int>& moving = d.closing;
  closingJoints(m.hand, d.locked, finger, moving);
  while (!moving.empty()) {
    ++d.outcome.counts.closing_sweeps;
    VecX& q0 = d.q_start;
    VecX& q1 = d.q_close;
    q0 = d.q;
    farLimits(m.hand, moving, q0, q1);
    auto at = [&](double t) {
      for (int j : moving) d.q[j] = q0[j] + t * (q1[j] - q0[j]);
      fingerForwardKinematics(m.hand, d.hand, d.q, finger);
      poseFinger(m.hand, d.hand, d.X_OP, finger, d.collision);
    };
    // steps that move any point of the finger by less than a fingertip radius (thinner than a link)
    at(0.0);
    const double reach = (fingertipCentre(m.hand, d.hand, finger) - d.hand.X_PL[F.links.front()].translation()).norm() + F.tip_radius;
    double travel = 0;
    for (int j : moving) travel += std::abs(q1[j] - q0[j]) * (m.prismatic_q[j] ? 1.0 : reach);
    const int n = std::clamp(int(std::ceil(travel / F.tip_radius)), 1, 1000);
    clearCertificates(d);
    for (int l : F.links) d.link_speed[l] = linkSpeed(m, l, moving, q0, q1);
    d.sweep_step = 1.0 / n;
    double lo = 0;
    int touched = -1, hit_link = -1;
    bool hit_hand = false, found = false;
    LinkTouch c;
    {
      StageTimer timer(d.outcome.counts.t_collision);
      int k = 1;
      for (; k <= n; ++k) {
        at(double(k) / n);
        if (movingLinksHitObject(m, d, finger, moving, double(k) / n, &hit_link)) break;
        if (fingerHitsHand(m, d, finger)) { hit_hand = true; break; }
        lo = double(k) / n;
      }
      if (k > n) return;  // closed to the limits without touching: d.q at the far limits
      const double last_step = lo;  // the last step checked free of the object and of the hand
      if (!hit_hand) {
        double hi = double(k) / n;
        for (int it = 0; it < kBisections; ++it) {
          const double mid = 0.5 * (lo + hi);
          at(mid);
          // the link that stopped the step (or the last bisection) first: it usually touches again
          (movingLinksHitObject(m, d, finger, moving, mid, &hit_link, hit_link) ? hi : lo) = mid;
        }
        at(hi);
        found = movingLinksHitObject(m, d, finger, moving, hi, &touched) && linkContact(m, d, finger, touched, c);
      }
      // the last free configuration, backed off by kBackoff: a gap of a micrometre passes FCL's
      // boolean test but not every penetration test (a re-check must find the link free too)
      if (!hit_hand) lo = std::max(0.0, lo - kBackoff / std::max(travel, 1e-9));
      at(lo);
      // the bisection tests the object only: when the finger met the hand first (a thumb tip
      // swinging into the palm on its way to the object), it stops at the last free step instead,
      // as a step that hits the hand does, and the contact beyond is not reached
      if (!hit_hand && fingerHitsHand(m, d, finger)) {
        hit_hand = true;
        touched = -1;
        at(last_step);
      }
      if (!hit_hand && found) d.touches.push_back(c);
    }
    if (hit_hand || touched < 0) return;  // stopped by the hand itself: no contact there
    // the joints that move the touching link stop; those beyond it go on closing
    const size_t before = moving.size();
    moving.erase(std::remove_if(moving.begin(), moving.end(), [&](int j) { return m.moves_link[j][touched]; }), moving.end());
    if (moving.size() == before) return;
  }
}

bool LinkContacts::placePalm(const PlannerModel& m, PlannerData& d) const {
  ensure(m.axis.has_value(), "contacts: links needs a planner model built for them");
  startAtRest(m, d);
  d.outcome.sizeFingers(m.hand.fingers.size());
  const Retreat retreat = retreatUntilFree(m, d);
  if (retreat == Retreat::Stuck) return d.outcome.end(FrameStage::PlacePalm, &PlannerStats::palm_collisions);
  d.thumb_misses = retreat == Retreat::ThumbMisses;
  return true;
}

bool LinkContacts::placeFingers(const PlannerModel& m, PlannerData& d) const {
  PlannerStats& st = d.outcome.counts;
  if (d.thumb_misses) {
    // what closing the thumb would have counted: one sweep, the thumb at rest, the frame dropped
    if (!d.closing.empty()) ++st.closing_sweeps;
    ++st.fingers[0].searched;
    ++st.fingers[0].at_rest;
    ++st.fingers_at_rest;
    return d.outcome.end(FrameStage::PlaceFingers, &PlannerStats::too_few_contacts);
  }
  // d.touches holds the palm's contacts from the retreat
  for (int fi = 0; fi < int(m.hand.fingers.size()); ++fi) {
    const size_t before = d.touches.size();
    closeFingerLinks(m, d, fi);
    for (int j : m.hand.fingers[fi].joints) d.locked[j] = true;
    FingerStats& fs = st.fingers[fi];
    ++fs.searched;
    bool good = false;
    for (size_t i = before; i < d.touches.size(); ++i) good |= d.touches[i].passes;
    ++(d.touches.size() == before ? fs.at_rest : good ? fs.contact : fs.filtered);
    if (d.touches.size() > before) ++st.fingers_placed; else ++st.fingers_at_rest;
    for (size_t i = before; i < d.touches.size(); ++i) st.filtered_sharp_edge += !d.touches[i].passes;
    // as with fingertips (3.5): no grasp without the opposing finger, so a frame whose first finger
    // closes without a contact is dropped before the others close (on the mug and the horse every
    // Barrett force-closure grasp had one; their closing sweeps were ~60 % of the run)
    if (fi == 0 && !good && m.options.require_thumb) return d.outcome.end(FrameStage::PlaceFingers, &PlannerStats::too_few_contacts);
  }
  for (const LinkTouch& t : d.touches)
    if (t.passes) d.contact_points.push_back({t.p, t.n});
  d.placed = int(d.touches.size());
  return true;
}

void LinkContacts::describeContacts(const PlannerModel& m, const PlannerData& d, Grasp& g) const {
  // a finger's most distal contact is its entry in `fingers`; its other contacts follow in
  // link_contacts (d.touches are in finger order, base to tip within a finger)
  for (int fi = 0; fi < int(m.hand.fingers.size()); ++fi) {
    FingerContact fc;
    fc.finger = m.hand.fingers[fi].name;
    fc.status = ContactStatus::Rest;
    int last = -1;
    for (size_t i = 0; i < d.touches.size(); ++i)
      if (d.touches[i].finger == fi) last = int(i);
    if (fi == 0)  // palm contacts first in link_contacts
      for (const LinkTouch& t : d.touches)
        if (t.finger < 0) g.link_contacts.push_back(linkFingerContact(m, t, "palm"));
    for (size_t i = 0; i < d.touches.size(); ++i) {
      if (d.touches[i].finger != fi) continue;
      const FingerContact c = linkFingerContact(m, d.touches[i], fc.finger);
      if (int(i) == last) fc = c;
      else g.link_contacts.push_back(c);
    }
    g.fingers.push_back(fc);
  }
}

FingerContact linkFingerContact(const PlannerModel& m, const LinkTouch& t, const std::string& finger) {
  FingerContact c;
  c.finger = finger;
  c.status = t.passes ? ContactStatus::Contact : ContactStatus::FilteredSharpEdge;
  c.in_contact = t.passes;
  c.link = m.hand.links[t.link].name;
  c.p_O = t.p;
  c.n_O = t.n;
  c.triangle = t.triangle;
  c.curvature_score = t.curvature_score;
  return c;
}

}  // namespace graspgen
