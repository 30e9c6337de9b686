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
