// Densifying jobs (target_grasps, job/dense_rounds.hpp): later rounds plan only new frames, every
// frame the pose it has in one run of the final size, so the rounds' list is that run's list.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/grasp_planner.hpp"
#include "graspgen/grasp/surface_frames.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/job/job_part.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;

namespace {

const std::string kSource = GRASPGEN_SOURCE_DIR;

// a small SAH job on the shipped sphere: few chords, no motion (seconds, not minutes)
Job smallJob(const std::string& dir, const std::string& extra, int points = 12) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/job.yaml";
  std::ofstream(path) << "hand: " << kSource << "/hands/sah/hand.yaml\nobject: " << kSource
                      << "/objects/sphere.yaml\nsurface_points: " << points << "\nmotion: {plan: false}\nthreads: 1\n"
                      << (extra.find("rolls:") == std::string::npos ? "rolls: 4\n" : "") << "output: {dir: " << dir
                      << "/out, scenes: 0}\ncache_dir: " << test::scratchDir("cache").string() << "\n"
                      << extra;
  return readJob(path);
}

std::vector<std::uint64_t> frameIndices(const std::vector<Grasp>& grasps) {
  std::vector<std::uint64_t> f;
  for (const Grasp& g : grasps) f.push_back(g.frame_index);
  return f;
}

}  // namespace

TEST(DenseRounds, APassTurnsTheRollsBetweenTheEarlierOnesAndKeepsThemAsTheyWere) {
  const auto hand = loadHand(kSource + "/hands/sah/hand.yaml");
  const auto object = buildObjectModel(makeBox(Vec3(0.05, 0.06, 0.09)), "box", ObjectModelOptions{});
  WorkspaceOptions wo;
  wo.cache_dir = test::scratchDir("cache").string();
  const auto ws = buildHandWorkspace(*hand, wo);
  SurfaceFrameOptions o;
  o.points = 10;
  o.rolls = 4;
  const SurfaceFrameSampler one(*object, *hand, *ws, o);
  o.passes = 3;
  const SurfaceFrameSampler three(*object, *hand, *ws, o);
  ASSERT_EQ(three.size(), 3 * one.size());
  for (std::uint64_t f = 0; f < one.size(); ++f) EXPECT_TRUE(three.palmPose(f).isApprox(one.palmPose(f), 1e-15)) << f;
  // pass 1 of a frame: its chord, the roll turned by half a roll step (90 / 2 deg); pass 2: a quarter
  const HandGraspAxis axis = handGraspAxis(*hand, *ws);
  for (std::uint64_t f = 0; f < one.size(); ++f)
    for (const auto& [pass, fraction] : {std::pair<std::uint64_t, double>{1, 0.5}, {2, 0.25}}) {
      const Pose a = one.palmPose(f), b = three.palmPose(f + pass * one.size());
      EXPECT_NEAR((a.linear() * axis.axis_P - b.linear() * axis.axis_P).norm(), 0.0, 1e-12) << "the same chord";
      const double turned = Eigen::AngleAxisd(b.linear() * a.linear().transpose()).angle();
      EXPECT_NEAR(turned, fraction * 2 * M_PI / 4, 1e-9) << f << " pass " << pass;
    }
}

TEST(DenseRounds, FrameBeginPlansOnlyTheLaterFramesAsTheWholeRunDoes) {
  const auto dir = test::scratchDir("dense_begin").string();
  const Job job = smallJob(dir, "");
  const JobModels m = loadJobModels(job);
  PlannerOptions po = plannerOptions(job, m);
  const PlannerResult all = planGrasps(*m.object, *m.hand, *m.workspace, po);
  ASSERT_GT(all.grasps.size(), 4u) << "the small job must find grasps for the comparison to mean something";
  po.frame_begin = all.frames->size() / 2;
  const PlannerResult later = planGrasps(*m.object, *m.hand, *m.workspace, po);
  std::vector<std::uint64_t> expect;
  for (std::uint64_t f : frameIndices(all.grasps))
    if (f >= po.frame_begin) expect.push_back(f);
  std::sort(expect.begin(), expect.end());
  std::vector<std::uint64_t> got = frameIndices(later.grasps);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expect);
  EXPECT_EQ(later.stats.frames, all.frames->size() - po.frame_begin);
}

TEST(DenseRounds, RoundsWriteTheListOfOneRunOfTheFinalSize) {
  // 12 chords x 4 rolls, rounds to 4 x the frames (max_frames): the list of 48 chords in one run
  const auto dir = test::scratchDir("dense_rounds").string();
  Job rounds = smallJob(dir + "/r", "target_grasps: 1000000\nmax_frames: 192\n");
  const JobReport a = runJob(rounds);
  EXPECT_EQ(a.rounds.rounds, 3);
  EXPECT_EQ(a.rounds.frames, 192u);
  EXPECT_FALSE(a.rounds.reached);
  EXPECT_EQ(a.rounds.stop, "max_frames");
  const JobReport b = runJob(smallJob(dir + "/o", "", 48));
  ASSERT_GT(b.list.grasps.size(), 4u);
  EXPECT_EQ(frameIndices(a.list.grasps), frameIndices(b.list.grasps));
  EXPECT_EQ(a.result.stats.frames, b.result.stats.frames);
  EXPECT_EQ(a.result.stats.force_closure, b.result.stats.force_closure);
  EXPECT_EQ(a.rounds.kept, b.list.grasps.size());
}

TEST(DenseRounds, RoundsStopAtTheTarget) {
  const auto dir = test::scratchDir("dense_target").string();
  const JobReport r = runJob(smallJob(dir, "target_grasps: 1\n"));
  EXPECT_EQ(r.rounds.rounds, 1);
  EXPECT_TRUE(r.rounds.reached);
  EXPECT_EQ(r.rounds.stop, "target");
  EXPECT_GE(r.list.grasps.size(), 1u);
}

TEST(DenseRounds, HeldGraspsAreCountedAndTheirVerdictsReused) {
  // with the shake, a round counts the grasps that held; the list's shake reuses those verdicts
  const auto dir = test::scratchDir("dense_shake").string();
  const JobReport r = runJob(smallJob(dir, "target_grasps: 1000000\nmax_frames: 32\nshake: {enabled: true, keep: true}\n", 4));
  EXPECT_EQ(r.rounds.rounds, 2);
  EXPECT_EQ(r.rounds.kept, r.shake.passed);
  EXPECT_EQ(r.rounds.kept, r.list.grasps.size());
  EXPECT_EQ(r.shake_cache.size(), r.shake.shaken) << "every shaken grasp was shaken once, in its round";
  for (const Grasp& g : r.list.grasps) EXPECT_TRUE(g.holding.shaken && g.holding.shake_pass);
}

TEST(DenseRounds, JobsThatCannotDensifyAreRefused) {
  const auto dir = test::scratchDir("dense_refused").string();
  EXPECT_THROW(smallJob(dir, "target_grasps: 10\nshake: {enabled: true, candidates: 5}\n"), Error);
  EXPECT_THROW(readJobText("hand: h.yaml\nobject: o.yaml\nframes: grid\ntarget_grasps: 10\n", dir + "/g.yaml"), Error);
  const Job j = smallJob(dir, "target_grasps: 10\n");
  EXPECT_THROW(runJobShard(j, 1, 2), Error);
}

TEST(DenseRounds, OnceEveryChordIsUsedRoundsAddPassesOfRolls) {
  // a coarse sphere has 93 chords: the second and third rounds add passes (2, then 4)
  const auto dir = test::scratchDir("dense_passes").string();
  const Job job = smallJob(dir, "sample_step: 0.012\nrolls: 2\ntarget_grasps: 1000000\nmax_frames: 1000\n", 1000);
  const JobReport r = runJob(job);
  const std::uint64_t chords = r.result.frames->size() / (2 * 4);
  ASSERT_GT(chords, 10u);
  EXPECT_EQ(r.rounds.rounds, 3);
  EXPECT_EQ(r.rounds.frames, chords * 2 * 4);
  PlannerOptions po = plannerOptions(job, r.models);
  po.surface.passes = 4;
  const PlannerResult one = planGrasps(*r.models.object, *r.models.hand, *r.models.workspace, po);
  EXPECT_EQ(frameIndices(r.result.grasps), frameIndices(one.grasps));
}
