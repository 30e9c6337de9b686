// `ranking: holding` in a whole job: every written grasp carries its load capacity
// (grasp/load_capacity.hpp), the list is ordered by it, the YAML and CSV write it and read it back;
// its load and torque limit are the shake's.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/load_capacity.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/physics/shake_options.hpp"

using namespace graspgen;

TEST(HoldingRanking, LoadDefaultsAreTheShakes) {
  // grasp/ may not include physics/: the two sets of numbers are held equal here
  const LoadCapacityOptions lo;
  const ShakeOptions so;
  EXPECT_EQ(lo.mass, so.mass);
  EXPECT_EQ(lo.acceleration, so.acceleration);
  EXPECT_EQ(lo.max_torque, so.max_torque);
}

TEST(HoldingRanking, JobWritesTheLoadCapacityAndOrdersByIt) {
  const auto dir = test::scratchDir("holding_ranking");
  Job job = readJobText("hand: " + std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml\nobject: " + GRASPGEN_SOURCE_DIR +
                            "/objects/mug.yaml\nsurface_points: 160\nranking: holding\nthreads: 0\n"
                            "output: {name: mug, scenes: 0}\n",
                        (dir / "job.yaml").string());
  job.run.out_dir = (dir / "out").string();
  job.workspace.cache_dir = test::scratchDir("cache").string();
  ASSERT_EQ(job.list.ranking, Ranking::Holding);
  const JobReport r = runJob(job);
  ASSERT_GT(r.list.grasps.size(), 2u);
  bool some_differ = false;
  for (size_t i = 0; i < r.list.grasps.size(); ++i) {
    const Grasp& g = r.list.grasps[i];
    EXPECT_TRUE(g.holding.has_load_capacity) << "rank " << g.rank;
    EXPECT_TRUE(g.holding.has_quality) << "the ties are broken by the robust score";
    EXPECT_GE(g.holding.load_capacity, 0.0);
    if (i > 0) {
      EXPECT_GE(r.list.grasps[i - 1].holding.load_capacity, g.holding.load_capacity) << "rank " << g.rank;
      some_differ |= r.list.grasps[i - 1].holding.load_capacity != g.holding.load_capacity;
    }
  }
  EXPECT_TRUE(some_differ) << "the capacities tell the grasps apart";
  const GraspList back = readGraspList(job.run.out_dir + "/mug.yaml");
  ASSERT_EQ(back.grasps.size(), r.list.grasps.size());
  for (size_t i = 0; i < back.grasps.size(); ++i) {
    EXPECT_TRUE(back.grasps[i].holding.has_load_capacity);
    EXPECT_EQ(back.grasps[i].holding.load_capacity, r.list.grasps[i].holding.load_capacity);
  }
  std::ifstream csv(job.run.out_dir + "/mug.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",robustness,load_capacity,"), std::string::npos) << header;
}

TEST(HoldingRanking, RobustListsHaveNoLoadCapacity) {
  // the field is written only where it was measured: other rankings keep their bytes
  GraspList list;
  Grasp g;
  g.joints = {{"j", 0.1}};
  list.grasps = {g};
  EXPECT_EQ(graspListYaml(list).find("load_capacity"), std::string::npos);
  EXPECT_EQ(graspListCsv(list).find("load_capacity"), std::string::npos);
  list.grasps[0].holding.has_load_capacity = true;
  list.grasps[0].holding.load_capacity = 1.5;
  EXPECT_NE(graspListYaml(list).find("    load_capacity: 1.5\n"), std::string::npos);
}

TEST(HoldingRanking, TheLoadFloorDropsTheWeakGraspsBeforeTheShake) {
  // the median capacity of the unfloored list as the floor: about half the grasps are dropped,
  // and in a densifying job's rounds they are not shaken
  const auto dir = test::scratchDir("holding_floor");
  const std::string base = "hand: " + std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml\nobject: " + GRASPGEN_SOURCE_DIR +
                           "/objects/sphere.yaml\nsurface_points: 12\nrolls: 4\nmotion: {plan: false}\nranking: holding\nthreads: 1\n"
                           "output: {name: s, scenes: 0}\n";
  auto run = [&](const std::string& extra, const std::string& name) {
    Job job = readJobText(base + extra, (dir / (name + ".yaml")).string());
    job.run.out_dir = (dir / name).string();
    job.workspace.cache_dir = test::scratchDir("cache").string();
    return runJob(job);
  };
  const JobReport all = run("", "all");
  ASSERT_GT(all.list.grasps.size(), 10u);
  const double floor = all.list.grasps[all.list.grasps.size() / 2].holding.load_capacity;
  ASSERT_GT(floor, 0.0);
  std::size_t above = 0;
  for (const Grasp& g : all.list.grasps) above += g.holding.load_capacity >= floor ? 1 : 0;
  const JobReport kept = run("min_load_capacity: " + formatDouble(floor) + "\n", "kept");
  EXPECT_EQ(kept.list.grasps.size(), above);
  EXPECT_EQ(kept.below_min_load, all.list.grasps.size() - above);
  for (const Grasp& g : kept.list.grasps) EXPECT_GE(g.holding.load_capacity, floor);
  const JobReport dense = run("min_load_capacity: " + formatDouble(floor) + "\ntarget_grasps: 1000000\nmax_frames: 48\n"
                              "shake: {enabled: true, keep: true}\n", "dense");
  EXPECT_EQ(dense.shake_cache.size(), above) << "only the grasps above the floor are shaken";
  EXPECT_THROW(readJobText("hand: h.yaml\nobject: o.yaml\nmin_load_capacity: 1\n", (dir / "bad.yaml").string()), Error);
}
