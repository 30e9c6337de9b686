#pragma once
// Place palm: the hand at its rest pose must stand free of the object before any finger moves.
// Fingertips (and every contact strategy that keeps the frame's palm pose) test it in place;
// closing strategies move the palm back along its approach until the pre-shape is free (GraspIt!'s
// approach, from the other side), which leaves the palm close to the object.
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"

namespace graspgen {

// the palm or a link no finger moves (e.g. the SAH thumb's opposition link) collides with the
// object or is buried in it, at the hand's current pose
bool palmCollides(const PlannerModel& m, PlannerData& d);

// where the retreat ended. ThumbMisses: free, but the thumb's first closing sweep cannot touch the
// object from wherever the bisection would end (with require_thumb the frame is lost: the
// bisection is skipped)
enum class Retreat { Stuck, Free, ThumbMisses };
// moves the palm back along the hand's approach (model.axis) from d.X_OP until the hand at d.q is
// free of the object; d.touches gets the palm's contacts just before it came free
Retreat retreatUntilFree(const PlannerModel& m, PlannerData& d);
// the thumb's first closing sweep from d.q touches nothing with the palm anywhere within slack
// (m) of its current pose (a conservative test on the links' balls; d.q and FK restored)
bool thumbSurelyMisses(const PlannerModel& m, PlannerData& d, double slack);

}  // namespace graspgen
