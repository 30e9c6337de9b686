#include "graspgen/grasp/motion/retreat.hpp"

#include "graspgen/grasp/motion/approach.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/swept_clearance.hpp"
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

bool retreatFree(const PlannerModel& m, PlannerData& d, const Vec3& r_O) {
  const double D = m.options.motion.retreat_distance;
  const int links = int(m.hand.links.size());
  forwardKinematics(m.hand, d.hand, d.motion.q_grasp);
  HandSweep sweep;
  sweep.pose = [&](double t) { movePalm(d, palmBackedOff(d.motion.X_grasp, r_O, -t * D)); };
  sweep.speed.assign(links, D);
  sweep.until.assign(links, 1.0);
  for (int l = 0; l < links; ++l)
    if (d.motion.contact[l]) sweep.until[l] = -1;
  return sweepFree(m, d, sweep, m.options.contact_tolerance);
}

bool chooseRetreat(const PlannerModel& m, PlannerData& d, const Vec3& a_O, Vec3& r_O) {
  for (const Vec3& r : {Vec3(-a_O), Vec3(Vec3::UnitZ())})
    if (retreatFree(m, d, r)) {
      r_O = r;
      return true;
    }
  return false;
}

}  // namespace graspgen
