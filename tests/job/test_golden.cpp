// Whole runs against golden grasp lists: every job in tests/golden/jobs must reproduce
// tests/golden/<job>.csv (same rows and columns, numbers within 1e-7). A failure means the
// planner's output changed: if that was meant, run scripts/update-goldens.sh and review the diff.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "../test_temp.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/job/job_runner.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

bool sameCell(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* ea = nullptr;
  char* eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea), y = std::strtod(b.c_str(), &eb);
  if (*ea || *eb) return false;
  return std::abs(x - y) <= 1e-7 * std::max(1.0, std::abs(x));
}

}  // namespace

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, ReproducesTheGoldenList) {
  const std::string name = GetParam();
  const fs::path src(GRASPGEN_SOURCE_DIR);
  Job job = readJob((src / "tests/golden/jobs" / (name + ".yaml")).string());
  job.run.out_dir = graspgen::test::scratchDir("golden_" + name).string();
  job.workspace.cache_dir = graspgen::test::scratchDir("cache").string();
  const JobReport r = runJob(job);
  const auto got = parseCsv(readFile(fs::path(job.run.out_dir) / (name + ".csv")));
  const auto want = parseCsv(readFile(src / "tests/golden" / (name + ".csv")));
  ASSERT_EQ(got.size(), want.size()) << "grasp count changed: " << got.size() - 1 << " vs golden " << want.size() - 1;
  ASSERT_GT(want.size(), 1u) << "a golden list should hold grasps";
  for (size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(got[i].size(), want[i].size()) << "row " << i;
    for (size_t k = 0; k < want[i].size(); ++k)
      EXPECT_TRUE(sameCell(got[i][k], want[i][k])) << "row " << i << " column " << want[0][k] << ": " << got[i][k]
                                                   << " vs golden " << want[i][k];
  }
}

INSTANTIATE_TEST_SUITE_P(Jobs, Golden, ::testing::Values("mug_sah", "cylinder_sah", "box_sah", "mug_allegro", "mug_sah_links",
                                                          "cylinder_barrett_links", "cylinder_franka_pads"));
