#include "graspgen/grasp/motion/plan_motion.hpp"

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

// how far a grasp's tries got: what is counted when none found a way in
enum class Reached { Nothing, Pregrasp, Closing };

// a free way in (pre-grasp, closing, approach) along one of the candidates: a_O, backoff and
// d.motion.q_pre set
bool findWayIn(const PlannerModel& m, PlannerData& d, const Grasp& g, Vec3& a_O, double& backoff, Reached& reached) {
  MotionScratch& s = d.motion;
  auto advance = [&](Reached r) { reached = std::max(reached, r); };
  // in place: the posture and its closing do not depend on the approach
  bool in_place = false;
  const bool clear_in_place = clearPregrasp(m, d, s.X_grasp);
  if (clear_in_place) {
    advance(Reached::Pregrasp);
    in_place = closingFree(m, d, Vec3::Zero(), 0.0);
    if (in_place) advance(Reached::Closing);
  }
  const VecX q_in_place = s.q_pre;
  // the open hand backed off by b along a: its posture clear, its closing and approach free
  auto backedOff = [&](const Vec3& a, double b) {
    if (!clearPregrasp(m, d, palmBackedOff(s.X_grasp, a, b))) return false;
    advance(Reached::Pregrasp);
    if (!closingFree(m, d, a, b)) return false;
    advance(Reached::Closing);
    return approachFree(m, d, a, b);
  };
  const std::vector<Vec3> candidates = approachCandidates(m, g);
  for (size_t k = 0; k < candidates.size(); ++k) {
    const Vec3& a = candidates[k];
    s.q_pre = q_in_place;
    if (in_place && approachFree(m, d, a, 0.0)) {
      a_O = a;
      backoff = 0;
      return true;
    }
    // backing off moves the closing along the approach: where a posture in place is clear, tried
    // along the first two candidates only (the hand's axis and toward the contacts; the tilted
    // ones are for a blocked approach), else along all: a palm touching at the grasp is never
    // clear in place, and when the open fingers cage less than the object (the Barrett's tips,
    // bent in at rest, leave 2.6 cm) only a steep tilt slides it in past them. Clearance x 1, 2,
    // 4, ... up to the first past the hand's length
    if (k >= 2 && clear_in_place) continue;
    for (double b = m.options.motion.clearance;; b *= 2) {
      if (backedOff(a, b)) {
        a_O = a;
        backoff = b;
        return true;
      }
      if (b >= m.motion->max_backoff) break;
    }
  }
  return false;
}

}  // namespace

bool planGraspMotion(const PlannerModel& m, PlannerData& d, Grasp& g) {
  StageTimer timer(d.outcome.counts.t_motion);
  MotionScratch& s = d.motion;
  s.q_grasp = d.q;
  s.X_grasp = d.X_OP;
  markContactLinks(m, d, g);
  Vec3 a_O, r_O;
  double backoff = 0;
  Reached reached = Reached::Nothing;
  PlannerStats& st = d.outcome.counts;
  const bool in = findWayIn(m, d, g, a_O, backoff, reached);
  if (!in || !chooseRetreat(m, d, a_O, r_O)) {
    ++(in ? st.motion_retreat_blocked
          : reached == Reached::Nothing ? st.motion_no_pregrasp
          : reached == Reached::Pregrasp ? st.motion_closing_blocked
                                         : st.motion_approach_blocked);
    return d.outcome.end(FrameStage::Motion, &PlannerStats::no_way_in);
  }
  const MotionOptions& o = m.options.motion;
  GraspMotion& mo = g.motion;
  mo.planned = true;
  mo.pregrasp = m.hand.namedJointValues(s.q_pre);
  mo.squeeze = m.hand.namedJointValues(squeezeOf(m, d, g));
  mo.approach_O = a_O;
  mo.approach_distance = o.approach_distance;
  mo.pregrasp_backoff = backoff;
  mo.retreat_O = r_O;
  mo.retreat_distance = o.retreat_distance;
  return true;
}

}  // namespace graspgen
