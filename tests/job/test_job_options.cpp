// A job that leaves every optional key out gives each stage its own defaults, field by field: a
// default written a second time (in the job, or as another stage's copy) cannot drift apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>

#include "../test_temp.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/grasp/robust_quality.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/mesh/object_model.hpp"

using namespace graspgen;

namespace {

Job emptyJob() {
  const auto dir = graspgen::test::scratchDir("job_options");
  return readJobText("hand: h.yaml\nobject: o.yaml\n", (dir / "empty.yaml").string());
}

}  // namespace

TEST(JobOptions, EmptyJobGivesThePlannerItsDefaults) {
  const Job j = emptyJob();
  JobModels models;
  models.sharp_edge_distance = PlannerOptions{}.sharp_edge_distance;  // the hand's, checked below
  const PlannerOptions o = plannerOptions(j, models), d;
  EXPECT_EQ(o.frames, d.frames);
  EXPECT_EQ(o.positions, d.positions);
  EXPECT_EQ(o.orientations, d.orientations);
  EXPECT_EQ(o.surface.points, d.surface.points);
  EXPECT_EQ(o.surface.rolls, d.surface.rolls);
  EXPECT_EQ(o.surface.standoffs, d.surface.standoffs);
  EXPECT_EQ(o.surface.seed, d.surface.seed);
  EXPECT_EQ(o.surface.thumb_at_surface, d.surface.thumb_at_surface);
  EXPECT_EQ(o.contacts, d.contacts);
  EXPECT_EQ(o.force_ellipsoid_angle, d.force_ellipsoid_angle);
  EXPECT_EQ(o.friction, d.friction);
  EXPECT_EQ(o.cone_edges, d.cone_edges);
  EXPECT_EQ(o.torsional_friction, d.torsional_friction);
  EXPECT_EQ(o.min_contacts, d.min_contacts);
  EXPECT_EQ(o.require_opposition, d.require_opposition);
  EXPECT_EQ(o.require_thumb, d.require_thumb);
  EXPECT_EQ(o.thumb_candidates, d.thumb_candidates);
  EXPECT_EQ(o.finger_candidates, d.finger_candidates);
  EXPECT_EQ(o.use_hierarchy, d.use_hierarchy);
  EXPECT_EQ(o.contact_tolerance, d.contact_tolerance);
  EXPECT_EQ(o.threads, d.threads);
  EXPECT_EQ(o.shard, d.shard);
  EXPECT_EQ(o.shards, d.shards);
  // the job holds the planner's modes themselves; the header records their names
  EXPECT_EQ(j.planner.frames, d.frames);
  EXPECT_EQ(j.planner.contacts, d.contacts);
}

TEST(JobOptions, EmptyJobGivesTheWorkspaceSpheresTheirDefaults) {
  const WorkspaceOptions o = workspaceOptions(emptyJob()), d;
  EXPECT_EQ(o.k_max, d.k_max);
  EXPECT_EQ(o.r_min, d.r_min);
  EXPECT_EQ(o.samples_per_joint, d.samples_per_joint);
  EXPECT_EQ(o.soundness_samples, d.soundness_samples);
  EXPECT_EQ(o.seed, d.seed);
  // cache_dir is the job's own ($GRASPGEN_CACHE, ...): no workspace default
}

TEST(JobOptions, EmptyJobGivesTheRobustQualityItsDefaults) {
  const Job j = emptyJob();
  const RobustOptions o = robustOptions(j, JobModels{}), d;
  EXPECT_EQ(o.friction, d.friction);
  EXPECT_EQ(o.cone_edges, d.cone_edges);
  EXPECT_EQ(o.torsional_friction, d.torsional_friction);
  EXPECT_EQ(o.fine_cone_edges, d.fine_cone_edges);
  EXPECT_EQ(o.perturbations, d.perturbations);
  EXPECT_EQ(o.slide, d.slide);
  EXPECT_EQ(o.seed, d.seed);
  EXPECT_EQ(o.threads, d.threads);
  // the list's floor (the job's min_epsilon) lets the measure skip grasps certainly below it;
  // the stage alone has no floor
  EXPECT_EQ(o.min_epsilon, j.list.min_epsilon);
  EXPECT_EQ(d.min_epsilon, 0.0);
}

TEST(JobOptions, EmptyJobGivesTheShakeItsDefaults) {
  const ShakeOptions o = shakeOptions(emptyJob()), d;
  EXPECT_EQ(o.mass, d.mass);
  EXPECT_EQ(o.friction, d.friction);  // the planner's friction: the two defaults agree
  EXPECT_EQ(o.torsional_friction, d.torsional_friction);  // a job with pads sets it from its hand (finishJob)
  EXPECT_EQ(o.acceleration, d.acceleration);
  EXPECT_EQ(o.squeeze_force, d.squeeze_force);
  EXPECT_EQ(o.stiffness, d.stiffness);
  EXPECT_EQ(o.stiffness_linear, d.stiffness_linear);
  EXPECT_EQ(o.max_torque, d.max_torque);
  EXPECT_EQ(o.squeeze_time, d.squeeze_time);
  EXPECT_EQ(o.ramp_time, d.ramp_time);
  EXPECT_EQ(o.load_time, d.load_time);
  EXPECT_EQ(o.time_step, d.time_step);
  EXPECT_EQ(o.solver_iterations, d.solver_iterations);
  EXPECT_EQ(o.max_drift_mm, d.max_drift_mm);
  EXPECT_EQ(o.max_drift_deg, d.max_drift_deg);
  EXPECT_EQ(o.link_mass, d.link_mass);
  EXPECT_EQ(o.settle_speed_mm_s, d.settle_speed_mm_s);
  EXPECT_EQ(o.settle_spin_deg_s, d.settle_spin_deg_s);
  EXPECT_EQ(o.settle_checks, d.settle_checks);
  EXPECT_EQ(o.all_directions, d.all_directions);
  EXPECT_EQ(o.threads, d.threads);
}

// the object model's defaults but two, which a job derives from its hand; for the SAH (13 mm
// fingertips) they are the object model's and the planner's own defaults
TEST(JobOptions, EmptyJobGivesTheObjectModelItsDefaultsAndDerivesTwoFromTheHand) {
  const auto sah = loadHand(std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml");
  const ObjectModelOptions o = objectModelOptions(emptyJob(), *sah), d;
  EXPECT_EQ(o.sharp_edge_angle, d.sharp_edge_angle);
  EXPECT_EQ(o.seed, d.seed);
  EXPECT_EQ(o.leaf_size, d.leaf_size);
  EXPECT_EQ(o.drop_buried_samples, d.drop_buried_samples);
  EXPECT_EQ(o.buried_probe, d.buried_probe);
  EXPECT_EQ(o.collision_geometry, d.collision_geometry);
  double tip = std::numeric_limits<double>::infinity();
  for (const Finger& f : sah->fingers) tip = std::min(tip, f.tip_radius);
  EXPECT_EQ(o.sample_step, 0.5 * tip);
  EXPECT_EQ(o.sample_step, d.sample_step);
  EXPECT_EQ(o.sharp_edge_reach, contactPatchRadius(tip, PlannerOptions{}.contact_tolerance));
  // PlannerOptions::sharp_edge_distance is that radius rounded to 0.1 mm
  EXPECT_NEAR(o.sharp_edge_reach, PlannerOptions{}.sharp_edge_distance, 5e-5);
}

// the job's seed and threads go to every stage: the same defaults
TEST(JobOptions, EmptyJobSeedAndThreadsAreEveryStagesDefaults) {
  const Job j = emptyJob();
  EXPECT_EQ(j.run.seed, PlannerOptions{}.surface.seed);
  EXPECT_EQ(j.run.seed, ObjectModelOptions{}.seed);
  EXPECT_EQ(j.run.seed, RobustOptions{}.seed);
  EXPECT_EQ(j.run.threads, PlannerOptions{}.threads);
  EXPECT_EQ(j.run.threads, RobustOptions{}.threads);
  EXPECT_EQ(j.run.threads, ShakeOptions{}.threads);
}
