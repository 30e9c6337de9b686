#pragma once
// The way in of a grasp (issue 22): along one of its approach candidates (approach.hpp), the
// pre-grasp posture (pregrasp_posture.hpp) in place, else the open hand backed off along the
// candidate by clearance x 1, 2, 4, ... up to the hand's length, shortened toward the last backoff
// blocked; its closing and its approach swept free; only along candidates with a free way out
// (retreat.hpp).
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

// a way in: the approach along approach_O to the pre-grasp palm pose, backoff before the grasp's
// along close_O, then the close along close_O (GraspMotion); the pre-grasp posture is left in
// d.motion.q_pre
struct WayIn {
  Vec3 approach_O = Vec3::Zero(), close_O = Vec3::Zero();
  double backoff = 0;
  Vec3 retreat_O = Vec3::Zero();  // the way out after it (WayOut)
};

// how far a grasp's tries got: what is counted when none found a way in (Out: no way out at all,
// so none was looked for)
enum class Reached { Nothing, Pregrasp, Closing, Out };

// d.motion at the grasp (q_grasp, X_grasp, contact set): a free way in w (d.motion.q_pre its
// pre-grasp), else false with `reached` how far the tries got
bool findWayIn(const PlannerModel& m, PlannerData& d, const Grasp& g, WayIn& w, Reached& reached);

}  // namespace graspgen
