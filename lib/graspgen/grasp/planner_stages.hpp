#pragma once
// The planner's stages for one frame (paper Fig. 1), free functions over the shared model and the
// thread's data: sample frame -> place palm -> place fingers (the contact strategy) -> contact
// filters -> stability -> motion (options.motion.plan: grasp/motion/plan_motion.hpp). Each returns false when it ends the frame (d.outcome says where and why)
// and can be called alone once the stages before it have run.
#include <cstdint>
#include <vector>

#include "graspgen/grasp/grasp_quality.hpp"
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

// sample frame: a new frame with palm pose X_OP (d.outcome begun, frames = 1). targets_O: null,
// or the frame's chord ends [p, q] (GraspFrameSampler::contactTargets, object frame): the thumb's
// candidates are then tried nearest p first, the other fingers' nearest q (with the hierarchy)
void sampleFrame(const PlannerModel& m, PlannerData& d, const Pose& X_OP, const Vec3* targets_O = nullptr);
// the hand at its rest pose at the frame's palm pose (FK and collision poses), no joint locked
void startAtRest(const PlannerModel& m, PlannerData& d);
// contact filters: how many fingers were placed and how many contacts passed (the histograms),
// then at least min_contacts of them and the strategy's last check
bool filterContacts(const PlannerModel& m, PlannerData& d);
// stability (3.6.2): force closure and epsilon of d.contact_points; false when not force closure
bool evaluateStability(const PlannerModel& m, PlannerData& d, GraspQuality& quality);
// the kept grasp of frame f: pose, quality, contacts, joints
Grasp makePlannedGrasp(const PlannerModel& m, const PlannerData& d, std::uint64_t f, const GraspQuality& quality);

// frame f through every stage; g is set when the outcome holds a grasp. The outcome lives in d
// until the next frame.
const FrameOutcome& planFrame(const PlannerModel& m, PlannerData& d, std::uint64_t f, const Pose& X_OP, Grasp& g,
                              const Vec3* targets_O = nullptr);

}  // namespace graspgen
