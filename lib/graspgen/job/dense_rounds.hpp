#pragma once
// Densifying a job (target_grasps): plan the job's frames, and while the list would write fewer
// than target_grasps grasps, plan as many frames again (more chords of the surface sampler until
// every chord is used, then more passes of rolls), up to max_frames. Each round plans only its
// new frames (PlannerOptions::frame_begin; every frame is the pose it would be in one run of the
// final size), measures their quality and shakes their candidates (shake.enabled), so the grasps,
// their order and the shake's verdicts are those of a single run planning the final frames; the
// list's stages then run once on the union (finishJob), reusing the verdicts.
#include <atomic>
#include <cstdint>
#include "graspgen/job/job_runner.hpp"

namespace graspgen {

// plans r.result in rounds (job.list.target_grasps > 0, surface frames) and sets r.rounds; fills
// r.shake_cache with the verdicts of the shaken candidates (by frame index)
void planDenseRounds(const Job& job, JobReport& r, const PlannerOptions& po, const std::atomic<bool>* cancel);

}  // namespace graspgen
