#pragma once
// The way in: the straight approach of the open hand from its stand-off to the pre-grasp palm
// pose, then the closing from the pre-grasp posture to the grasp (GraspMotion's sequence,
// io/grasp_list.hpp). Both are swept checks (swept_clearance.hpp), not tests of their end poses.
#include <cstddef>
#include <vector>

#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

// deg: the steep tilts of the approach toward the side openings, short of 90 (a palm that touches
// at the grasp only comes off it with some of the backoff along its own axis)
inline constexpr double kSideTilts[] = {60, 80};

// the directions tried, object frame, unit: the hand's approach axis at the grasp (R_OP
// MotionModel::approach_P), the palm origin -> the contacts' centroid, then the axis tilted by
// 30 deg toward +-axis_P and +-(approach x axis), then (from side_begin on) kSideTilts toward
// +-(approach x axis); one within 10 deg of an earlier one is left out
struct ApproachCandidates {
  std::vector<Vec3> dirs;
  std::size_t side_begin = 0;  // dirs[side_begin..]: the side tilts, approached only (the close is along dirs[0])
};
ApproachCandidates approachCandidates(const PlannerModel& m, const Grasp& g);
// the palm pose `back` metres before the grasp's along the approach a (same rotation)
Pose palmBackedOff(const Pose& X_grasp, const Vec3& a_O, double back);
// the closing: the joints go linearly from d.motion.q_pre to q_grasp while the palm moves on by
// backoff along a to the grasp pose. Links that do not touch at the grasp stay free of the object
// all the way; contact links (d.motion.contact) until their last step, the stretch over which
// they move at most the clearance; no link pair collides that does not at the grasp
bool closingFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, double backoff);
// closingFree is these two: the closing's poses where a blocked close is most often blocked
// (part way, or as the palm of a long backoff comes near) free, the sweep not run, a cheap
// screen (on Barrett lists 97 % of the closes it passes are free when swept); then the sweep
// (self-collision, then the object), for a close whose probes passed
bool closingProbesFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, double backoff);
bool closingSweptFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, double backoff);
// the approach: the hand at d.motion.q_pre moves by approach_distance along a to the pre-grasp
// palm pose (backoff before the grasp's) with every link free of the object
bool approachFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, double backoff);
// the same approach along a_O ending at the pre-grasp palm pose X_pre, wherever the close then
// goes (a lifted pre-grasp: backed off along the hand's axis, approached from the side)
bool approachFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, const Pose& X_pre);

}  // namespace graspgen
