#pragma once
// The way out: the palm moves straight from the grasp pose by retreat_distance, the joints at the
// grasp. The object leaves with the contact links; every other link must stay free of the object
// where it was grasped (so the way out is free even when the object stays behind).
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"

namespace graspgen {

// the retreat along r_O (object frame, unit) is free for the links that do not touch at the grasp
bool retreatFree(const PlannerModel& m, PlannerData& d, const Vec3& r_O);
// the direction of the way out: the reverse of the approach a_O (the way the hand came in), else
// +z of the object frame (up, off a table in the object's frame); false when neither is free
bool chooseRetreat(const PlannerModel& m, PlannerData& d, const Vec3& a_O, Vec3& r_O);

}  // namespace graspgen
