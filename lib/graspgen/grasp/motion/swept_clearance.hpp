#pragma once
// How far the hand is from the object, and whether it stays free along a motion: the tests of the
// motion stage (pre-grasp clearance, approach, closing, retreat). Free functions over the planner
// model and a thread's data, as hand_object_tests.hpp; the hand is the one posed in d (d.hand,
// d.collision, palm at d.X_OP).
#include <functional>
#include <utility>
#include <vector>

#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"

namespace graspgen {

// the hand at joints q (FK of every link) and palm pose X_OP. The links' collision objects are
// posed when a test needs them (poseLinkShapes): most links of a sweep are certified free
void poseMotionHand(const PlannerModel& m, PlannerData& d, const VecX& q, const Pose& X_OP);
// only the palm moved (a rigid sweep): FK kept
void movePalm(PlannerData& d, const Pose& X_OP);
// link l's collision objects at d.X_OP and d.hand
void poseLinkShapes(const PlannerModel& m, PlannerData& d, int l);
// a lower bound, up to ceiling, on the distance from link l's shapes to the object surface when it
// exceeds floor, else a value <= floor (the link may touch): bounding balls (exact for a sphere);
// for a shape whose ball is within `ceiling` of the surface, a cylinder's capsule distance, a
// box grown by the MotionModel::levels, and FCL's distance for any other shape (a mesh). Says
// nothing of a link buried in the object.
double linkClearance(const PlannerModel& m, PlannerData& d, int l, double floor, double ceiling);
// every shape of link l is at least c from the object surface: its bounding ball, a sphere's
// exact distance, a cylinder's capsules (outer clear, inner near), a box grown by c (the
// clearance) or a cylinder grown by it not touching it, FCL's distance for the others
bool linkClearBy(const PlannerModel& m, PlannerData& d, int l, double c);
// every link is at least c from the object and none is inside it (the pre-grasp test)
bool handClearBy(const PlannerModel& m, PlannerData& d, double c);

// a motion of the hand over t in [0, 1]: pose(t) poses it (poseMotionHand or movePalm); no point of
// link l moves more than speed[l] per unit of t; link l is checked for t <= until[l] (< 0: never)
struct HandSweep {
  std::function<void(double)> pose;
  std::vector<double> speed, until;
  // [links] the bounds sweepFree starts from (sweepStart), kept for sweeps that leave one pose
  // with the same links checked (a grasp's retreats); empty: found at t = 0
  std::vector<double> start;
};
// the bounds at t = 0 that sweepFree starts s from (HandSweep::start)
std::vector<double> sweepStart(const PlannerModel& m, PlannerData& d, const HandSweep& s, double resolution);
// no checked link touches the object over the motion, which must start outside it (a link
// cannot be buried without crossing the surface first). Conservative advancement: a link at
// distance D is free while its points move less than D; nearer than `resolution` it is tested
// (FCL) at steps of that length; a step is certified from both its ends (swept_clearance.cpp).
// The links march together in time (the one due first next), each with its own steps.
// A pose of a sweep must leave the collision objects to poseLinkShapes (poseMotionHand, movePalm).
// touched_at (optional): where a link was found touching, when it is not free
bool sweepFree(const PlannerModel& m, PlannerData& d, const HandSweep& s, double resolution, double* touched_at = nullptr);
// no link pair of MotionModel::self_pairs touches along the motion at samples where no link
// moves more than step between them relative to the palm (joint_speed[l], per unit t), unless the
// pair touches at its end as well (t = 1); pairs of links the joints do not move are left out
bool sweepSelfFree(const PlannerModel& m, PlannerData& d, const HandSweep& s, const std::vector<double>& joint_speed, double step);

}  // namespace graspgen
