// emptyListReason names the stage of the funnel that really left nothing: a run with force-closure
// grasps that the shake or min_epsilon emptied is not blamed on the planner's stages.
#include <gtest/gtest.h>

#include "graspgen/job/job_runner.hpp"

using namespace graspgen;

namespace {
JobReport report(std::uint64_t frames, std::uint64_t early, std::uint64_t palm, std::uint64_t min_contacts, std::uint64_t fc) {
  JobReport r;
  auto& s = r.result.stats;
  s.frames = frames;
  s.rejected_early = early;
  s.palm_collisions = palm;
  s.with_min_contacts = min_contacts;
  s.force_closure = fc;
  r.result.grasps.resize(fc);
  return r;
}
bool says(const std::string& reason, const std::string& what) { return reason.find(what) != std::string::npos; }
}  // namespace

TEST(EmptyListReason, NamesTheStageThatLeftNothing) {
  EXPECT_EQ(emptyListReason(report(0, 0, 0, 0, 0)), "no grasp frame was sampled");
  EXPECT_TRUE(says(emptyListReason(report(100, 100, 0, 0, 0)), "early rejection removed all 100"));
  EXPECT_TRUE(says(emptyListReason(report(100, 40, 60, 0, 0)), "palm collision removed all 60"));
  EXPECT_TRUE(says(emptyListReason(report(100, 40, 20, 0, 0)), "no frame kept enough contacts"));
  EXPECT_TRUE(says(emptyListReason(report(100, 40, 20, 30, 0)), "force-closure test rejected all 30"));
  // force closure, but the motion stage found no way in for any: it is named, not stability
  JobReport no_way = report(100, 40, 20, 30, 0);
  no_way.result.stats.no_way_in = 12;
  no_way.result.stats.motion_approach_blocked = 12;
  EXPECT_TRUE(says(emptyListReason(no_way), "motion stage found no free way in and out for any of the 12")) << emptyListReason(no_way);
  EXPECT_TRUE(says(emptyListReason(no_way), "approach blocked 12")) << emptyListReason(no_way);
  // the Shadow hand on the mug: 1355 force-closure grasps, none of the 100 shaken held; palm
  // collision had removed the most frames, and was named
  JobReport shaken = report(5000, 1000, 3000, 1400, 1355);
  shaken.shaken = true;
  shaken.shake.shaken = 100;
  const std::string s = emptyListReason(shaken);
  EXPECT_TRUE(says(s, "shake")) << s;
  EXPECT_TRUE(says(s, "100 shaken")) << s;
  EXPECT_FALSE(says(s, "palm")) << s;
  JobReport floor = report(100, 0, 0, 20, 7);
  floor.below_min_epsilon = 7;
  EXPECT_TRUE(says(emptyListReason(floor), "min_epsilon removed all 7")) << emptyListReason(floor);
  // a written list has no reason
  JobReport full = report(100, 0, 0, 20, 7);
  full.list.grasps.resize(3);
  EXPECT_EQ(emptyListReason(full), "");
}

TEST(ShortListReason, NamesTheStageThatRemovedTheMost) {
  // not short: no reason; empty: the empty list's reason
  JobReport full = report(1000, 0, 0, 300, 200);
  full.list.grasps.resize(100);
  EXPECT_EQ(shortListReason(full, 100), "");
  EXPECT_EQ(shortListReason(report(100, 100, 0, 0, 0), 100), emptyListReason(report(100, 100, 0, 0, 0)));
  // few force-closure grasps: the planner stage that removed the most frames is named
  JobReport few = report(1000, 100, 700, 60, 30);
  few.result.stats.not_force_closure = 30;
  few.list.grasps.resize(12);
  std::string s = shortListReason(few, 100);
  EXPECT_TRUE(says(s, "12 written, fewer than 100")) << s;
  EXPECT_TRUE(says(s, "only 30 force-closure grasps in 1000 frames; most frames were lost to palm collision (700)")) << s;
  EXPECT_TRUE(says(s, "too few contacts")) << s;
  // contacts lost: 1000 - 100 - 100 = 800 palm-free frames, 60 kept enough contacts
  few.result.stats.palm_collisions = 100;
  s = shortListReason(few, 100);
  EXPECT_TRUE(says(s, "most frames were lost to too few contacts (740)")) << s;
  // plenty of force closure, every grasp shaken, most failed: the shake is named, with its pushes
  JobReport shaken = report(5000, 1000, 3000, 800, 500);
  shaken.shaken = true;
  shaken.shake.shaken = 500;
  shaken.shake.failed = 490;
  shaken.shake.pushed = 300;
  shaken.list.grasps.resize(10);
  s = shortListReason(shaken, 100);
  EXPECT_TRUE(says(s, "500 force-closure grasps; most were lost to the shake (490)")) << s;
  EXPECT_TRUE(says(s, "300 pushed on the way in")) << s;
  // only the best 100 shaken: the 400 never shaken are the largest loss
  shaken.shake.shaken = 100;
  shaken.shake.failed = 90;
  s = shortListReason(shaken, 100);
  EXPECT_TRUE(says(s, "most were lost to not shaken (400), and the shake failed 90 of 100 shaken")) << s;
  // min_epsilon removed the most
  JobReport floor = report(1000, 0, 0, 300, 200);
  floor.below_min_epsilon = 150;
  floor.list.grasps.resize(50);
  s = shortListReason(floor, 100);
  EXPECT_TRUE(says(s, "most were lost to below min_epsilon (150)")) << s;
}
