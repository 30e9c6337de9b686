#pragma once
// The motion stage (issue 22), after stability for every force-closure grasp, in the planner's
// threads: the way in and out of the grasp (GraspMotion, io/grasp_list.hpp): the way in and its
// way out (way_in.hpp), then the squeeze posture (squeeze_posture.hpp). A grasp with no free way
// in is dropped.
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

// d at the grasp (its q and X_OP, as makePlannedGrasp read them); sets g.motion, or ends the frame
// at FrameStage::Motion (no_way_in, and the farthest part that failed: motion_no_pregrasp,
// motion_closing_blocked, motion_approach_blocked or motion_retreat_blocked)
bool planGraspMotion(const PlannerModel& m, PlannerData& d, Grasp& g);

}  // namespace graspgen
