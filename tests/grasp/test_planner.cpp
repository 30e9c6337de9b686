#include <gtest/gtest.h>

#include <filesystem>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_stages.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/grasp/grasp_planner.hpp"
#include "graspgen/grasp/grasp_verify.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/mesh/mesh_validation.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

// one frame through the planner's stages: true when it gives a grasp (st: the frame's counts)
bool planOne(const PlannerModel& pm, const Pose& X_OP, Grasp& g, PlannerStats& st) {
  PlannerData d = makePlannerData(pm);
  const FrameOutcome& o = planFrame(pm, d, 0, X_OP, g);
  st = o.counts;
  return o.grasp;
}

struct Models {
  std::shared_ptr<const HandModel> hand;
  std::shared_ptr<const ObjectModel> object;
  std::shared_ptr<const HandWorkspace> workspace;
};

Models models(const TriangleMesh& mesh, const std::string& hand = "sah") {
  Models m;
  m.hand = loadHand(std::string(GRASPGEN_SOURCE_DIR) + "/hands/" + hand + "/hand.yaml");
  TriangleMesh copy = mesh;
  MeshReport report = validateAndRepair(copy, "test mesh");
  ObjectModelOptions oo;
  oo.sample_step = 0.0065;
  m.object = buildObjectModel(std::move(copy), std::move(report), oo);
  WorkspaceOptions wo;
  wo.cache_dir = graspgen::test::scratchDir("cache").string();
  m.workspace = buildHandWorkspace(*m.hand, wo);
  return m;
}

PlannerOptions options(int threads) {
  PlannerOptions o;
  o.frames = FrameKind::Grid;  // the paper's frames: these tests count grid frames
  o.positions = 8;
  o.orientations = 72;
  o.threads = threads;
  return o;
}

}  // namespace

TEST(Planner, CylinderGraspsAreValidAndIdenticalForOneAndTwoThreads) {
  const Models m = models(makeCylinder(0.03, 0.12, 48));
  const PlannerResult r1 = planGrasps(*m.object, *m.hand, *m.workspace, options(1));
  const PlannerResult r2 = planGrasps(*m.object, *m.hand, *m.workspace, options(2));
  EXPECT_EQ(r1.stats.frames, r1.frames->size());
  ASSERT_GT(r1.grasps.size(), 0u) << "a 6 cm cylinder must be graspable by the SAH hand";
  ASSERT_EQ(r1.grasps.size(), r2.grasps.size());
  GraspList a, b;
  a.grasps = r1.grasps;
  b.grasps = r2.grasps;
  EXPECT_EQ(graspListYaml(a), graspListYaml(b));
  EXPECT_EQ(statCounts(r1.stats), statCounts(r2.stats));
  // the funnel adds up
  const PlannerStats& s = r1.stats;
  EXPECT_EQ(s.frames, s.rejected_early + s.palm_collisions + s.rest_finger_collisions + s.too_few_contacts +
                          s.not_force_closure + s.no_way_in + s.force_closure);
  EXPECT_EQ(s.force_closure, r1.grasps.size());
  // per finger: every frame that reached a finger ends in exactly one outcome; the thumb sees
  // every palm-free frame; later fingers see no more frames than earlier ones
  ASSERT_EQ(s.fingers.size(), m.hand->fingers.size());
  EXPECT_EQ(s.fingers[0].searched, s.frames - s.rejected_early - s.palm_collisions);
  std::uint64_t placed = 0;
  for (size_t f = 0; f < s.fingers.size(); ++f) {
    const FingerStats& fs = s.fingers[f];
    EXPECT_EQ(fs.searched, fs.contact + fs.filtered + fs.at_rest) << m.hand->fingers[f].name;
    if (f > 0) {
      EXPECT_LE(fs.searched, s.fingers[f - 1].searched);
    }
    EXPECT_EQ(fs.searched, r2.stats.fingers[f].searched);
    EXPECT_EQ(fs.contact, r2.stats.fingers[f].contact);
    placed += fs.contact + fs.filtered;
  }
  EXPECT_EQ(placed, s.fingers_placed);
  VerifyOptions vo;
  for (const Grasp& g : r1.grasps) {
    const GraspCheck c = verifyGrasp(*m.object, *m.hand, g, vo);
    EXPECT_TRUE(c.ok) << "grasp " << g.rank << ": " << (c.problems.empty() ? "" : c.problems.front());
    EXPECT_GE(g.contact_count, 3);
    EXPECT_GT(g.epsilon, 0.0);
    EXPECT_EQ(g.fingers.size(), m.hand->fingers.size());
  }
  for (size_t i = 0; i < r1.grasps.size(); ++i) EXPECT_EQ(r1.grasps[i].rank, int(i + 1));
}

// the flag is set from the first progress report (after a chunk of 16 frames): each thread stops
// at its next frame, long before the 864 frames are planned
TEST(Planner, CancelFlagStopsThePlanWithinAFrame) {
  const Models m = models(makeCylinder(0.03, 0.12, 48));
  for (int threads : {1, 2}) {
    PlannerOptions o = options(threads);
    std::atomic<bool> cancel{false};
    std::uint64_t done = 0, all = 0;
    o.cancel = &cancel;
    o.progress = [&](std::uint64_t d, std::uint64_t n, std::uint64_t) {
      done = d;
      all = n;
      cancel = true;
    };
    EXPECT_THROW(planGrasps(*m.object, *m.hand, *m.workspace, o), Cancelled);
    EXPECT_EQ(all, 864u);  // the grid's frames in the cylinder
    EXPECT_LE(done, 16u * std::uint64_t(threads)) << threads << " threads";
  }
}

TEST(Planner, FramesDeepInsideABigBoxAreRejectedEarly) {
  // grid points of a 40 cm box lie deep inside it: the thumb's workspace spheres (a few cm from
  // the palm) hold no surface point for most frames, which must then be dropped before any IK
  const Models m = models(makeBox(Vec3(0.4, 0.4, 0.4)));
  const PlannerResult r = planGrasps(*m.object, *m.hand, *m.workspace, options(1));
  EXPECT_GT(r.stats.rejected_early, r.stats.frames / 2);
  EXPECT_EQ(r.stats.frames, r.frames->size());
}

TEST(Planner, HierarchyOffFindsGraspsToo) {
  const Models m = models(makeCylinder(0.03, 0.12, 48));
  PlannerOptions o = options(1);
  o.positions = 2;
  o.orientations = 4;
  o.use_hierarchy = false;
  const PlannerResult r = planGrasps(*m.object, *m.hand, *m.workspace, o);
  EXPECT_EQ(r.stats.rejected_early, 0u);
  EXPECT_GT(r.stats.candidates, 0u);
  // 8 frames, 4 of them grasps in the release build (kept small: IK on every point is slow under ASan)
  EXPECT_GT(r.grasps.size(), 0u);
  for (const Grasp& g : r.grasps) EXPECT_TRUE(verifyGrasp(*m.object, *m.hand, g, {}).ok);
}

TEST(Planner, BarrettFingersCloseAroundARodAcrossTheirClosingPlane) {
  // Barrett fingers have one free joint (two for finger 1 with the spread): they close until
  // the fingertip touches. A 16 mm rod along the palm's x axis, 19 cm above the wrist (between
  // the fingertips, which come round it from the sides), lies across every finger's closing
  // plane: finger 3 on one side, fingers 1 and 2 on the other.
  const Models m = models(makeCylinder(0.008, 0.2, 48), "barrett");
  PlannerOptions o = options(1);
  const PlannerModel pm = makePlannerModel(*m.object, *m.hand, *m.workspace, o);
  Mat3 R_OP;
  R_OP.col(0) = Vec3::UnitZ();  // palm x along the rod
  R_OP.col(1) = Vec3::UnitX();
  R_OP.col(2) = Vec3::UnitY();
  Pose X_OP = Pose::Identity();
  X_OP.linear() = R_OP;
  X_OP.translation() = -(R_OP * Vec3(0, 0, 0.19));
  Grasp g;
  PlannerStats st;
  ASSERT_TRUE(planOne(pm, X_OP, g, st)) << "placed " << st.fingers_placed << ", at rest " << st.fingers_at_rest << ", sweeps " << st.closing_sweeps << ", collisions " << st.finger_object_collisions << "/" << st.finger_finger_collisions << ", palm " << st.palm_collisions << ", rest " << st.rest_finger_collisions << ", filtered " << st.filtered_force_ellipsoid << "/" << st.filtered_sharp_edge << ", not fc " << st.not_force_closure << ", few " << st.too_few_contacts;
  EXPECT_EQ(g.contact_count, 3);
  EXPECT_EQ(st.closing_sweeps, 3u) << "each finger closes once (the rest spread already touches)";
  EXPECT_EQ(st.ik_failures, 0u);
  const GraspCheck c = verifyGrasp(*m.object, *m.hand, g, {});
  EXPECT_TRUE(c.ok) << (c.problems.empty() ? "" : c.problems.front());
  for (const FingerContact& fc : g.fingers) {
    ASSERT_TRUE(fc.in_contact) << fc.finger << ": " << contactStatusName(fc.status);
    // on the rod's surface, normal radial
    const Eigen::Vector2d radial(fc.p_O.x(), fc.p_O.y());
    EXPECT_NEAR(radial.norm(), 0.008, 5e-4) << fc.finger;
    EXPECT_GT(Eigen::Vector2d(fc.n_O.x(), fc.n_O.y()).dot(radial.normalized()), 0.95) << fc.finger;
  }
  // finger 3 alone on the -x side of the rod (palm -y), fingers 1 and 2 on the other
  EXPECT_LT(g.fingers[0].p_O.x() * g.fingers[1].p_O.x(), 0.0);
  EXPECT_GT(g.fingers[1].p_O.x() * g.fingers[2].p_O.x(), 0.0);
}

TEST(Planner, LinkContactsOnAnOpenMeshLeaveNoLinkBuried) {
  // glmark2's cat is open (330 boundary edges): there a point's inside vote can change without it
  // crossing the surface, so the link sweeps' clearance certificates do not hold. With them, frame
  // 2452 of the default SAH links job gave a grasp whose fore fingertip was buried (verify failed).
  // The job's own models and frame sampler, that one frame only (a shard of one frame).
  const std::string cat = "/usr/share/glmark2/models/cat.3ds";
  ASSERT_TRUE(std::filesystem::exists(cat)) << "glmark2-data not installed (scripts/setup.sh installs it)";
  const std::string tmp = test::scratchDir("planner_open_mesh").string();
  const std::string job_text = "hand: " + std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml\nobject: " + cat +
                               "\nobject_target_size: 0.15\ncontacts: links\nmin_epsilon: 0\nseed: 1\nthreads: 1\ncache_dir: " +
                               tmp + "\n";
  const Job job = readJobText(job_text, tmp + "/job.yaml");
  const JobModels models = loadJobModels(job);
  ASSERT_FALSE(models.object->report.closed);
  PlannerOptions o = plannerOptions(job, models);
  o.shard = 2452;
  o.shards = 5120;
  const PlannerResult r = planGrasps(*models.object, *models.hand, *models.workspace, o);
  ASSERT_EQ(r.stats.frames, 1u);
  ASSERT_EQ(r.grasps.size(), 1u) << "the frame no longer gives a grasp: pick another one";
  const GraspCheck c = verifyGrasp(*models.object, *models.hand, r.grasps[0], {});
  EXPECT_TRUE(c.ok);
  for (const std::string& p : c.problems) ADD_FAILURE() << p;
}

TEST(Planner, LinkSweepsStopAtTheHandBeforeTheObject) {
  // the closing sweep's bisection toward an object contact tested the object only: on frame 2631
  // of the default Allegro links mug job the thumb tip, closing onto the mug, passed through the
  // palm between two steps and the grasp was written (verify: palm and thumb_link_15 collide).
  // The frame alone (a shard of one frame), the job's own models: whatever it gives must verify.
  const std::string tmp = test::scratchDir("planner_hand_first").string();
  const std::string src = GRASPGEN_SOURCE_DIR;
  const std::string job_text = "hand: " + src + "/hands/allegro/hand.yaml\nobject: " + src +
                               "/objects/mug.yaml\ncontacts: links\nmin_epsilon: 0\nseed: 1\nthreads: 1\ncache_dir: " + tmp + "\n";
  const Job job = readJobText(job_text, tmp + "/job.yaml");
  const JobModels models = loadJobModels(job);
  PlannerOptions o = plannerOptions(job, models);
  o.shard = 2631;
  o.shards = 5120;
  const PlannerResult r = planGrasps(*models.object, *models.hand, *models.workspace, o);
  ASSERT_EQ(r.stats.frames, 1u);
  for (const Grasp& g : r.grasps) {
    const GraspCheck c = verifyGrasp(*models.object, *models.hand, g, {});
    EXPECT_TRUE(c.ok);
    for (const std::string& p : c.problems) ADD_FAILURE() << p;
  }
  EXPECT_GT(r.stats.closing_sweeps, 0u) << "the frame never closed a finger: pick another one";
}
