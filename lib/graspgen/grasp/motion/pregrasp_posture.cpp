#include "graspgen/grasp/motion/pregrasp_posture.hpp"

#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/swept_clearance.hpp"
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

VecX openPosture(const PlannerModel& m, const VecX& q_grasp, double alpha) {
  VecX q = q_grasp;
  for (int a = 0; a < m.hand.nq(); ++a)
    if (m.motion->opens[a]) q[a] += alpha * (m.hand.q_rest[a] - q_grasp[a]);
  return q;
}

namespace {

// link l is where it is whatever the opening: no joint that moves it opens (the palm, a link
// above the opened joints, a finger already at its rest)
bool openingKeeps(const PlannerModel& m, const VecX& q_grasp, int l) {
  for (int a = 0; a < m.hand.nq(); ++a)
    if (m.motion->opens[a] && m.motion->reach[a][l] > 0 && q_grasp[a] != m.hand.q_rest[a]) return false;
  return true;
}

}  // namespace

bool clearPregrasp(const PlannerModel& m, PlannerData& d, const Pose& X_OP, double from_alpha) {
  for (double alpha : kOpenings) {
    if (alpha < from_alpha) continue;
    const VecX q = openPosture(m, d.motion.q_grasp, alpha);
    poseMotionHand(m, d, q, X_OP);
    if (handClearBy(m, d, m.options.motion.clearance)) {
      d.motion.q_pre = q;
      return true;
    }
    // blocked by a link no opening moves: every wider opening is blocked by it too
    const int b = d.motion.last_blocker;
    if (b >= 0 && openingKeeps(m, d.motion.q_grasp, b)) return false;
  }
  return false;
}

}  // namespace graspgen
