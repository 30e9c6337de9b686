#pragma once
// The pre-grasp posture: the grasp's fingers opened toward the hand's open rest (hand.yaml rest,
// the posture every strategy closes from) until every link is clear of the object by the
// clearance; where opening in place is not enough, the palm also backs off along the approach.
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"

namespace graspgen {

// the opening fractions tried in place, least first: the fingers close over the shortest way
inline constexpr double kOpenings[] = {0.5, 0.75, 1.0};

// q_grasp opened by the fraction alpha toward the rest: every joint MotionModel::opens moves
// alpha of its way to q_rest, abduction joints keep the grasp's value (so the fingers close in
// the planes they grasp in); mimic joints follow their masters through FK
VecX openPosture(const PlannerModel& m, const VecX& q_grasp, double alpha);
// the least opening of kOpenings at palm pose X_OP whose hand is clear of the object by
// options.motion.clearance (handClearBy); sets d.motion.q_pre and returns true, or false when
// even the open rest is not clear there. From_alpha: the smallest opening to try.
bool clearPregrasp(const PlannerModel& m, PlannerData& d, const Pose& X_OP, double from_alpha = 0.0);

}  // namespace graspgen
