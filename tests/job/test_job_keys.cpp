// The job file's keys are declared once, as the rows of jobKeys(): the reader, the list header,
// the defaults and docs/job-reference.md's table all come from them. These tests hold the
// generated table and the stage structs' defaults to the rows.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/job/job_file.hpp"

using namespace graspgen;

namespace {

Job emptyJob() {
  const auto dir = graspgen::test::scratchDir("job_keys");
  return readJobText("hand: h.yaml\nobject: o.yaml\n", (dir / "empty.yaml").string());
}

std::string errorOf(const std::string& text) {
  try {
    readJobText(text, (graspgen::test::scratchDir("job_keys") / "bad.yaml").string());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// a job whose stage structs hold their own defaults (no marker of a derived key)
Job structDefaults() {
  Job j;
  j.object = ObjectModelOptions{};
  j.planner = PlannerOptions{};
  j.workspace = WorkspaceOptions{};
  j.shake = ShakeOptions{};
  j.list = ListOptions{};
  j.run = RunOptions{};
  return j;
}

}  // namespace

TEST(JobKeys, DocsTableIsTheGeneratedOne) {
  std::ifstream in(std::string(GRASPGEN_SOURCE_DIR) + "/docs/job-reference.md");
  std::stringstream doc;
  doc << in.rdbuf();
  ASSERT_FALSE(doc.str().empty()) << "docs/job-reference.md not found";
  EXPECT_NE(doc.str().find(jobKeyTable()), std::string::npos)
      << "docs/job-reference.md's job table differs from the keys' rows: replace it with the output of `graspgen job-keys`";
}

TEST(JobKeys, KeysAreUniqueAndDocumented) {
  std::set<std::string> seen;
  for (const JobKey& k : jobKeys()) {
    EXPECT_TRUE(seen.insert(k.key).second) << k.key << " is declared twice";
    EXPECT_GT(std::string(k.doc).size(), 5u) << k.key << " has no line of documentation";
  }
}

// every key without a default in words defaults to its stage struct's value: the empty job, the
// job's structs and the stage's own structs agree
TEST(JobKeys, EmptyJobHoldsEachStructsDefault) {
  const Job empty = emptyJob(), pure = structDefaults();
  for (const JobKey& k : jobKeys()) {
    if (k.default_doc) continue;
    if (std::string(k.key) == "output.dir") continue;  // resolved against the job's folder
    EXPECT_EQ(jobKeyText(k, empty), jobKeyText(k, pure)) << "the default of " << k.key;
  }
  // the three derived keys hold their markers until the hand is loaded
  EXPECT_EQ(empty.object.sample_step, kDerivedSampleStep);
  EXPECT_EQ(empty.planner.sharp_edge_distance, kDerivedSharpEdgeDistance);
  EXPECT_EQ(empty.planner.torsional_friction, kDerivedTorsionalFriction);
}

// each row's range is the reader's: a value above it is refused, naming the key
TEST(JobKeys, ValuesAboveARowsRangeAreRefused) {
  int checked = 0;
  for (const JobKey& k : jobKeys()) {
    if (!(k.hi > k.lo) || k.unit != KeyUnit::Plain) continue;
    const std::string key = k.key;
    const std::string value = std::to_string((long long)(k.hi) + 1);
    const std::size_t dot = key.find('.');
    const std::string line = dot == std::string::npos ? key + ": " + value + "\n"
                                                      : key.substr(0, dot) + ": {" + key.substr(dot + 1) + ": " + value + "}\n";
    const std::string frames = k.scope == KeyScope::GridFrames ? "frames: grid\n" : "";
    const std::string e = errorOf("hand: h.yaml\nobject: o.yaml\n" + frames + line);
    EXPECT_NE(e.find(key.substr(dot == std::string::npos ? 0 : dot + 1)), std::string::npos) << key << ": " << e;
    ++checked;
  }
  EXPECT_GE(checked, 25);
}

TEST(JobKeys, ModesAreReadByName) {
  const auto dir = graspgen::test::scratchDir("job_keys");
  const Job j = readJobText("hand: h.yaml\nobject: o.yaml\nframes: grid\ncontacts: links\nranking: paper\n", (dir / "modes.yaml").string());
  EXPECT_EQ(j.planner.frames, FrameKind::Grid);
  EXPECT_EQ(j.planner.contacts, ContactKind::Links);
  EXPECT_EQ(j.list.ranking, Ranking::Paper);
  EXPECT_NE(errorOf("hand: h\nobject: o\nranking: best\n").find("ranking"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\ncontacts: palms\n").find("contacts"), std::string::npos);
}

// a key of one kind of frames given with the other is refused (KeyScope), naming it
TEST(JobKeys, KeysOfTheOtherFramesAreRefused) {
  EXPECT_NE(errorOf("hand: h\nobject: o\npositions: 10\n").find("'positions' sets the grid"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\nframes: grid\nrolls: 4\n").find("'rolls' sets surface frames"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\nframes: grid\nthumb_candidates: 4\n").find("sets surface frames"), std::string::npos);
  EXPECT_EQ(errorOf("hand: h\nobject: o\nframes: grid\npositions: 10\n"), "");
  EXPECT_EQ(errorOf("hand: h\nobject: o\ncontacts: links\nthumb_candidates: 4\n"), "");
}
