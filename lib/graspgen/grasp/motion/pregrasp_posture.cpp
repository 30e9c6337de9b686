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

bool clearPregrasp(const PlannerModel& m, PlannerData& d, const Pose& X_OP, double from_alpha) {
  for (double alpha : kOpenings) {
    if (alpha < from_alpha) continue;
    const VecX q = openPosture(m, d.motion.q_grasp, alpha);
    poseMotionHand(m, d, q, X_OP);
    if (handClearBy(m, d, m.options.motion.clearance)) {
      d.motion.q_pre = q;
      return true;
    }
  }
  return false;
}

}  // namespace graspgen
