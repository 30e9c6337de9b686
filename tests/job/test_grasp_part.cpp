// The shard part file (job/job_part.hpp) carries every finger status by its name and refuses
// an unknown one; a merge of shards ranks the union as the unsharded run does.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_temp.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/digest.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/job/job_part.hpp"
#include "graspgen/job/job_file.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

GraspPart everyStatusPart() {
  GraspPart p;
  p.job_path = "job.yaml";
  p.job_file = "/j/job.yaml";
  p.job_digest = "0123456789abcdef";
  p.frames = 1;
  Grasp g;
  g.rank = 1;
  for (ContactStatus s : kContactStatuses) {
    FingerContact c;
    c.finger = std::string("f_") + contactStatusName(s);
    c.status = s;
    c.in_contact = s == ContactStatus::Contact;
    g.fingers.push_back(c);
  }
  g.link_contacts.push_back(g.fingers[3]);
  p.grasps.push_back(g);
  return p;
}

}  // namespace

TEST(GraspPart, EveryContactStatusRoundTripsAndAnUnknownOneIsRefused) {
  const fs::path dir = graspgen::test::scratchDir("part_status");
  const GraspPart a = everyStatusPart();
  const std::string text = graspPartText(a);
  for (ContactStatus s : kContactStatuses)
    EXPECT_NE(text.find(std::string(" \"") + contactStatusName(s) + "\" "), std::string::npos) << contactStatusName(s);
  writeFileAtomic(dir / "a.part", text);
  const GraspPart b = readGraspPart((dir / "a.part").string());
  ASSERT_EQ(b.grasps.size(), 1u);
  ASSERT_EQ(b.grasps[0].fingers.size(), std::size(kContactStatuses));
  for (std::size_t i = 0; i < std::size(kContactStatuses); ++i) EXPECT_EQ(b.grasps[0].fingers[i].status, kContactStatuses[i]);
  ASSERT_EQ(b.grasps[0].link_contacts.size(), 1u);
  EXPECT_EQ(b.grasps[0].link_contacts[0].status, ContactStatus::FilteredSharpEdge);
  EXPECT_EQ(graspPartText(b), text);

  // an unknown status behind a valid seal: refused, naming the file and the status
  std::string bad = text.substr(0, text.rfind("check grasps "));
  const std::string from = "\"rest\"";
  ASSERT_NE(bad.find(from), std::string::npos);
  bad.replace(bad.find(from), from.size(), "\"asleep\"");
  bad += "check grasps 1 digest " + hex16(fnv1a64(bad)) + "\n";
  writeFileAtomic(dir / "bad.part", bad);
  try {
    readGraspPart((dir / "bad.part").string());
    ADD_FAILURE() << "a part with an unknown finger status was read";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((dir / "bad.part").string()), std::string::npos) << m;
    EXPECT_NE(m.find("unknown finger status 'asleep'"), std::string::npos) << m;
  }
  fs::remove_all(dir);
}

TEST(GraspPart, MergedShardsUnderThePapersRankingAreInItsOrder) {
  // ranking: paper (no robust re-ranking after the merge to hide a missing one): the merge of 3
  // shards lists the grasps in the unsharded run's order, and independently of the ranking code,
  // of two neighbours with the same contact count the first has the larger smallest curvature
  // score (paper 3.6.3), or the same and an epsilon at least as large
  const fs::path dir = graspgen::test::scratchDir("part_merge");
  const std::string src = GRASPGEN_SOURCE_DIR;
  const fs::path job_file = dir / "job.yaml";
  std::ofstream(job_file) << "hand: " << src << "/hands/sah/hand.yaml\nobject: " << src << "/objects/sphere.yaml\ncache_dir: " << (dir / "cache").string()
                          << "\nsurface_points: 40\nrolls: 4\nseed: 3\nthreads: 1\nranking: paper\noutput: {dir: " << (dir / "full").string()
                          << ", name: sph, scenes: 0}\n";
  const Job job = readJob(job_file.string());
  const JobReport full = runJob(job);
  Job sharded = job;
  sharded.run.out_dir = (dir / "parts").string();
  std::vector<std::string> parts;
  for (std::uint64_t k = 1; k <= 3; ++k) parts.push_back(runJobShard(sharded, k, 3).part_path);
  const JobReport merged = mergeJobParts(parts, (dir / "merged").string(), 1);
  const std::vector<Grasp>& a = full.list.grasps;
  const std::vector<Grasp>& b = merged.list.grasps;
  ASSERT_GE(a.size(), 10u) << "precondition: a list to order";
  bool frame_order = true;
  for (size_t i = 1; i < a.size(); ++i) frame_order = frame_order && a[i - 1].frame_index < a[i].frame_index;
  ASSERT_FALSE(frame_order) << "precondition: the ranked order is not the frame order";
  ASSERT_EQ(b.size(), a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].frame_index, a[i].frame_index) << "rank " << i + 1;
    EXPECT_EQ(b[i].rank, int(i + 1));
  }
  auto worst = [](const Grasp& g) {
    double w = 2;
    for (const FingerContact& f : g.fingers)
      if (f.in_contact) w = std::min(w, f.curvature_score);
    return w;
  };
  int compared = 0;
  for (size_t i = 1; i < b.size(); ++i) {
    const Grasp &p = b[i - 1], &q = b[i];
    if (p.contact_count != q.contact_count) continue;
    ++compared;
    EXPECT_TRUE(worst(p) > worst(q) || (worst(p) == worst(q) && p.epsilon >= q.epsilon))
        << "ranks " << i << " and " << i + 1 << ": worst scores " << worst(p) << ", " << worst(q) << ", epsilon " << p.epsilon << ", " << q.epsilon;
  }
  EXPECT_GT(compared, 0) << "precondition: neighbours with the same contact count";
}

TEST(GraspPart, AMergeWithoutTheLastShardIsRefused) {
  // parts 1 and 2 of 3 (one job, no grasps): shard 3 is missing, whichever the highest is, and the
  // merge names it before reading anything else
  const fs::path dir = graspgen::test::scratchDir("part_missing");
  std::vector<std::string> paths;
  for (std::uint64_t k = 1; k <= 2; ++k) {
    GraspPart p = everyStatusPart();
    p.grasps.clear();
    p.shard = k;
    p.shards = 3;
    paths.push_back((dir / ("j.part-" + std::to_string(k) + "-of-3")).string());
    writeFileAtomic(paths.back(), graspPartText(p));
  }
  try {
    mergeJobParts(paths, (dir / "out").string(), 1);
    ADD_FAILURE() << "a merge without shard 3/3 ran";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("shard 3/3 of this job is missing"), std::string::npos) << e.what();
  }
}

TEST(GraspPart, MotionsRoundTripAndABadOneIsRefused) {
  // graspgen merge carries the planner's motions to the list, to the bit, and checks them as the list reader does
  const fs::path dir = graspgen::test::scratchDir("part_motion");
  GraspPart a = everyStatusPart();
  a.grasps.push_back(a.grasps[0]);  // the second without a motion
  a.grasps[1].rank = 2;
  a.grasps[0].joints = {{"j2", 0.5}, {"j1", -0.25}};
  a.grasps[1].joints = a.grasps[0].joints;
  GraspMotion& m = a.grasps[0].motion;
  m.planned = true;
  m.pregrasp = {{"j2", 0.1 / 3.0}, {"j1", 0.0}};
  m.squeeze = {{"j2", 0.6}, {"j1", -1.0 / 7.0}};
  m.approach_O = Vec3(1, 2, 3).normalized();
  m.approach_distance = 0.05;
  m.pregrasp_backoff = 0.01;
  m.close_O = Vec3(0, 0.6, 0.8);
  m.retreat_O = Vec3(0, 0, 1);
  m.retreat_distance = 0.1;
  const std::string text = graspPartText(a);
  writeFileAtomic(dir / "m.part", text);
  const GraspPart b = readGraspPart((dir / "m.part").string());
  ASSERT_EQ(b.grasps.size(), 2u);
  const GraspMotion& r = b.grasps[0].motion;
  EXPECT_TRUE(r.planned);
  EXPECT_EQ(r.pregrasp, m.pregrasp);
  EXPECT_EQ(r.squeeze, m.squeeze);
  EXPECT_EQ(r.approach_O, m.approach_O);
  EXPECT_EQ(r.pregrasp_backoff, m.pregrasp_backoff);
  EXPECT_EQ(r.close_O, m.close_O);
  EXPECT_EQ(r.retreat_distance, m.retreat_distance);
  EXPECT_FALSE(b.grasps[1].motion.planned);
  EXPECT_EQ(graspPartText(b), text);

  GraspPart bad = a;
  bad.grasps[0].motion.approach_distance = -0.5;
  writeFileAtomic(dir / "bad.part", graspPartText(bad));
  try {
    readGraspPart((dir / "bad.part").string());
    ADD_FAILURE() << "a part with a negative approach distance was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected motion.approach.distance >= 0"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
