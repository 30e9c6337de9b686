#include "graspgen/grasp/motion/plan_motion.hpp"

#include <utility>
#include <vector>

#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/squeeze_posture.hpp"
#include "graspgen/grasp/motion/way_in.hpp"
#include "graspgen/statics/squeeze_forces.hpp"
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

// the squeeze posture of the grasp's counted contacts (its force-closure set), pressed with
// balanced forces (about the contacts' centroid: the balance does not depend on the point)
VecX squeezeOf(const PlannerModel& m, PlannerData& d, const Grasp& g) {
  std::vector<int> links;
  std::vector<Vec3> p, n_in;
  const Pose X_PO = d.motion.X_grasp.inverse();
  for (const auto* list : {&g.fingers, &g.link_contacts})
    for (size_t i = 0; i < list->size(); ++i) {
      const FingerContact& c = (*list)[i];
      const int l = contactLink(m.hand, c, list == &g.fingers ? int(i) : -1);
      if (!c.in_contact || l < 0) continue;
      links.push_back(l);
      p.push_back(X_PO * c.p_O);
      n_in.push_back(-(X_PO.linear() * c.n_O));
    }
  const MotionOptions& o = m.options.motion;
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& x : p) centroid += x / double(p.size());
  const VecX f = balancedSqueezeForces(p, n_in, centroid, o.squeeze_force, m.options.friction).f;
  std::vector<SqueezeContact> contacts;
  for (size_t i = 0; i < links.size(); ++i) contacts.push_back({links[i], p[i], f.segment<3>(3 * Eigen::Index(i))});
  forwardKinematics(m.hand, d.hand, d.motion.q_grasp);
  return squeezePosture(m.hand, d.hand, d.motion.q_grasp, contacts, o.stiffness, o.stiffness_linear);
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
