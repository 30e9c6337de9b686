#include "graspgen/grasp/motion/plan_motion.hpp"

#include <utility>
#include <vector>

#include "graspgen/grasp/motion/approach.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/pregrasp_posture.hpp"
#include "graspgen/grasp/motion/retreat.hpp"
#include "graspgen/grasp/motion/squeeze_posture.hpp"
#include "graspgen/grasp/stage_timer.hpp"
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {
namespace {

// the link of a contact entry: its named link, else the finger's tip link (a fingertip sphere)
int contactLink(const HandModel& hand, const FingerContact& c, int finger) {
  if (!c.link.empty()) return hand.linkIndex(c.link);
  return finger >= 0 ? hand.fingers[finger].tip_link : -1;
}

// d.motion.contact: the links that touch the object at the grasp (filtered contacts touch too)
void markContactLinks(const PlannerModel& m, PlannerData& d, const Grasp& g) {
  d.motion.contact.assign(m.hand.links.size(), 0);
  for (size_t f = 0; f < g.fingers.size(); ++f)
    if (g.fingers[f].status != ContactStatus::Rest)
      if (const int l = contactLink(m.hand, g.fingers[f], int(f)); l >= 0) d.motion.contact[l] = 1;
  for (const FingerContact& c : g.link_contacts)
    if (const int l = contactLink(m.hand, c, -1); l >= 0) d.motion.contact[l] = 1;
}

// the squeeze posture of the grasp's counted contacts (its force-closure set)
VecX squeezeOf(const PlannerModel& m, PlannerData& d, const Grasp& g) {
  std::vector<SqueezeContact> contacts;
  for (const auto* list : {&g.fingers, &g.link_contacts})
    for (size_t i = 0; i < list->size(); ++i) {
      const FingerContact& c = (*list)[i];
      const int l = contactLink(m.hand, c, list == &g.fingers ? int(i) : -1);
      if (c.in_contact && l >= 0) contacts.push_back({l, d.motion.X_grasp.inverse() * c.p_O, d.motion.X_grasp.linear().transpose() * c.n_O});
    }
  forwardKinematics(m.hand, d.hand, d.motion.q_grasp);
  const MotionOptions& o = m.options.motion;
  return squeezePosture(m.hand, d.hand, d.motion.q_grasp, contacts, o.squeeze_force, o.stiffness, o.stiffness_linear);
}

// how many times a backoff found by doubling is halved toward the blocked one before it
constexpr int kBackoffHalvings = 2;

// how far a grasp's tries got: what is counted when none found a way in (Out: no way out at all,
// so none was looked for)
enum class Reached { Nothing, Pregrasp, Closing, Out };

// a way in: the approach along approach_O to the pre-grasp palm pose, backoff before the grasp's
// along close_O, then the close along close_O (GraspMotion); q_pre its pre-grasp posture
struct WayIn {
  Vec3 approach_O = Vec3::Zero(), close_O = Vec3::Zero();
  double backoff = 0;
  Vec3 retreat_O = Vec3::Zero();  // the way out after it (WayOut)
};

// the way in w and its pre-grasp q_pre, found at backoff `free` (tryAt(free) true), with the
// backoff bisected toward `blocked` kBackoffHalvings times (tryAt(b) sets w and q_pre when
// true): the shorter the palm's slide while the fingers close, the less a finger that touches
// before the end drags the object (doubling alone left the Barrett's at 8 cm)
template <class TryAt>
void shortenBackoff(TryAt&& tryAt, double blocked, double free, WayIn& w, VecX& q_pre) {
  WayIn best = w;
  VecX q_best = q_pre;
  for (int i = 0; i < kBackoffHalvings; ++i) {
    const double mid = 0.5 * (blocked + free);
    if (tryAt(mid)) {
      free = mid, best = w, q_best = q_pre;
    } else {
      blocked = mid;
    }
  }
  w = best;
  q_pre = q_best;
}

// a free way in (pre-grasp, closing, approach) along one of the candidates whose way out is free
// (a way in with no way out is of no use, and the hooked closed fingers of a grasp on a rough
// object often leave none: testing that first spares the search): w and d.motion.q_pre set
bool findWayIn(const PlannerModel& m, PlannerData& d, const Grasp& g, WayIn& w, Reached& reached) {
  MotionScratch& s = d.motion;
  auto advance = [&](Reached r) { reached = std::max(reached, r); };
  const ApproachCandidates candidates = approachCandidates(m, g);
  const std::vector<Vec3>& dirs = candidates.dirs;
  WayOut out(m, d, dirs);
  if (!out.any()) {
    reached = Reached::Out;
    return false;
  }
  // in place: the posture and its closing do not depend on the approach
  bool in_place = false;
  const bool clear_in_place = clearPregrasp(m, d, s.X_grasp);
  if (clear_in_place) {
    advance(Reached::Pregrasp);
    in_place = closingFree(m, d, Vec3::Zero(), 0.0);
    if (in_place) advance(Reached::Closing);
  }
  const VecX q_in_place = s.q_pre;
  // the open hand backed off by b along dirs[k]: its posture clear, its closing and approach
  // free. Along the hand's own axis (k = 0), a pre-grasp whose close is free but whose approach
  // is blocked is also tried from every other candidate: lift, then slide. When the open fingers
  // cage less than the object (the Barrett's tips, bent in at rest, leave 2.6 cm) no approach
  // along the hand's axis passes them, but the hand backed off along it can be reached from the
  // side (a tilt through the openings between thumb and fingers) and close along its axis from
  // there; rigid sweeps only, the close is checked
  auto backedOff = [&](size_t k, double b) {
    const Vec3& a = dirs[k];
    const Pose X_pre = palmBackedOff(s.X_grasp, a, b);
    if (!clearPregrasp(m, d, X_pre)) return false;
    advance(Reached::Pregrasp);
    if (!closingFree(m, d, a, b)) return false;
    advance(Reached::Closing);
    if (out.after(k) && approachFree(m, d, a, X_pre)) {
      w = {a, a, b, out.retreat(k)};
      return true;
    }
    if (k != 0) return false;
    for (size_t j = 1; j < dirs.size(); ++j)
      if (out.after(j) && approachFree(m, d, dirs[j], X_pre)) {
        w = {dirs[j], a, b, out.retreat(j)};
        return true;
      }
    return false;
  };
  // along candidate k: in place, else backed off along it (the close goes on along it) by the
  // clearance x 1, 2, 4, ... up to the first past the hand's length. Where a posture in place
  // is clear, backed off along the first two candidates only (the hand's axis and toward the
  // contacts; the tilted ones are for a blocked approach): a palm touching at the grasp is never
  // clear in place
  auto alongCandidate = [&](size_t k) {
    const Vec3& a = dirs[k];
    if (k != 0 && !out.after(k)) return false;  // every way in along it would come in along it
    s.q_pre = q_in_place;
    if (in_place && out.after(k) && approachFree(m, d, a, 0.0)) {
      w = {a, a, 0.0, out.retreat(k)};
      return true;
    }
    if (k >= 2 && clear_in_place) return false;
    for (double b = m.options.motion.clearance;; b *= 2) {
      if (backedOff(k, b)) {
        if (b > m.options.motion.clearance) shortenBackoff([&](double x) { return backedOff(k, x); }, b / 2, b, w, s.q_pre);
        return true;
      }
      if (b >= m.motion->max_backoff) return false;
    }
  };
  for (size_t k = 0; k < candidates.side_begin; ++k)
    if (alongCandidate(k)) return true;
  // last, a side tilt closing along itself (the palm slides in while the fingers close): the
  // way in of a grasp whose close along the hand's axis sweeps a finger through the object
  for (size_t k = candidates.side_begin; k < dirs.size(); ++k)
    if (alongCandidate(k)) return true;
  return false;
}

}  // namespace

bool planGraspMotion(const PlannerModel& m, PlannerData& d, Grasp& g) {
  StageTimer timer(d.outcome.counts.t_motion);
  MotionScratch& s = d.motion;
  s.q_grasp = d.q;
  s.X_grasp = d.X_OP;
  markContactLinks(m, d, g);
  WayIn w;
  Reached reached = Reached::Nothing;
  PlannerStats& st = d.outcome.counts;
  if (!findWayIn(m, d, g, w, reached)) {
    ++(reached == Reached::Out        ? st.motion_retreat_blocked
       : reached == Reached::Nothing  ? st.motion_no_pregrasp
       : reached == Reached::Pregrasp ? st.motion_closing_blocked
                                      : st.motion_approach_blocked);
    return d.outcome.end(FrameStage::Motion, &PlannerStats::no_way_in);
  }
  const MotionOptions& o = m.options.motion;
  GraspMotion& mo = g.motion;
  mo.planned = true;
  mo.pregrasp = m.hand.namedJointValues(s.q_pre);
  mo.squeeze = m.hand.namedJointValues(squeezeOf(m, d, g));
  mo.approach_O = w.approach_O;
  mo.approach_distance = o.approach_distance;
  mo.pregrasp_backoff = w.backoff;
  mo.close_O = w.close_O;
  mo.retreat_O = w.retreat_O;
  mo.retreat_distance = o.retreat_distance;
  return true;
}

}  // namespace graspgen
