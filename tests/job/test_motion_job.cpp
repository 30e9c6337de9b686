// The motion stage in whole jobs: its squeeze defaults (DexGraspBench's joint gain, the shake's
// force), and the default job (config/default.yaml) plans the way in and out of every grasp it writes.
#include <gtest/gtest.h>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/motion/motion_options.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/physics/shake_options.hpp"

using namespace graspgen;

TEST(MotionJob, SqueezeIsPlannedForDexGraspBenchsGainAndTheShakesForce) {
  // the squeeze posture is for the softest position controller the lists are replayed on,
  // DexGraspBench's (the dexgraspbench shake preset's kp), so the shake's stiffer revolute drives
  // press harder, never softer; prismatic drives and the force are the shake's
  EXPECT_EQ(MotionOptions{}.stiffness, shakePreset("dexgraspbench").stiffness);
  EXPECT_LT(MotionOptions{}.stiffness, WorldOptions{}.stiffness);
  EXPECT_EQ(MotionOptions{}.stiffness_linear, WorldOptions{}.stiffness_linear);
  EXPECT_EQ(MotionOptions{}.squeeze_force, ShakeOptions{}.squeeze_force);
}

TEST(MotionJob, MotionKeysAreReadAndChecked) {
  const auto dir = test::scratchDir("motion_keys");
  const Job j = readJobText("hand: h.yaml\nobject: o.yaml\nmotion: {plan: false, clearance: 0.005, approach_distance: 0.05}\n",
                            (dir / "m.yaml").string());
  EXPECT_FALSE(j.planner.motion.plan);
  EXPECT_EQ(j.planner.motion.clearance, 0.005);
  EXPECT_EQ(j.planner.motion.approach_distance, 0.05);
  EXPECT_THROW(readJobText("hand: h.yaml\nobject: o.yaml\nmotion: {clearance: 0}\n", (dir / "z.yaml").string()), Error);
}

TEST(MotionJob, DefaultJobPlansAMotionForEveryWrittenGrasp) {
  Job job = readJob(std::string(GRASPGEN_SOURCE_DIR) + "/config/default.yaml");
  job.run.out_dir = test::scratchDir("motion_default").string();
  job.workspace.cache_dir = test::scratchDir("cache").string();
  ASSERT_TRUE(job.planner.motion.plan) << "motion planning is on by default";
  const JobReport r = runJob(job);
  ASSERT_GT(r.list.grasps.size(), 0u);
  for (const Grasp& g : r.list.grasps) {
    EXPECT_TRUE(g.motion.planned) << "rank " << g.rank;
    EXPECT_EQ(g.motion.pregrasp.size(), g.joints.size());
    EXPECT_EQ(g.motion.squeeze.size(), g.joints.size());
    EXPECT_NEAR(g.motion.approach_O.norm(), 1.0, 1e-12);
    EXPECT_EQ(g.motion.approach_distance, job.planner.motion.approach_distance);
  }
  const PlannerStats& s = r.result.stats;
  EXPECT_EQ(s.no_way_in, s.motion_no_pregrasp + s.motion_closing_blocked + s.motion_approach_blocked + s.motion_retreat_blocked);
  std::cout << "default job: " << s.force_closure << " grasps with a way in, " << s.no_way_in << " without, " << r.list.grasps.size()
            << " written\n";
}
