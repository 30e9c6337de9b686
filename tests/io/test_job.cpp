#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/io/job.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

std::string writeJob(const std::string& name, const std::string& text) {
  const fs::path dir = graspgen::test::scratchDir("job");
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string errorOf(const std::string& text) {
  try {
    readJob(writeJob("bad.yaml", text));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Job, ReadsValuesAndResolvesPathsAgainstTheJobFile) {
  const std::string p = writeJob("ok.yaml",
                                 "hand: ../hands/sah/hand.yaml\nobject: mug.yaml\npositions: 10\norientations: 72\n"
                                 "friction: 0.3\nforce_ellipsoid_angle_deg: 70\nseed: 7\nthreads: 2\n"
                                 "output: {dir: out, name: run1, formats: [csv]}\n");
  const Job j = readJob(p);
  const fs::path dir = fs::path(p).parent_path();
  EXPECT_EQ(j.hand_yaml, (dir.parent_path() / "hands/sah/hand.yaml").string());
  EXPECT_EQ(j.object, (dir / "mug.yaml").string());
  EXPECT_EQ(j.positions, 10);
  EXPECT_DOUBLE_EQ(j.friction, 0.3);
  EXPECT_NEAR(j.force_ellipsoid_angle, 70 * M_PI / 180, 1e-12);
  // the header records degrees as written, not with the radian round trip's last-bit noise
  bool recorded = false;
  for (const auto& [k, v] : j.parameters)
    if (k == "force_ellipsoid_angle_deg") recorded = v == "70";
  EXPECT_TRUE(recorded);
  EXPECT_EQ(j.seed, 7u);
  EXPECT_EQ(j.out_dir, (dir / "out").string());
  EXPECT_EQ(j.name, "run1");
  EXPECT_TRUE(j.write_csv);
  EXPECT_FALSE(j.write_yaml);
}

TEST(Job, UnknownKeyNamesKeyAndLine) {
  const std::string e = errorOf("hand: h.yaml\nobject: o.yaml\nfrictoin: 0.5\n");
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("frictoin"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(Job, WrongTypeAndRangeAreRefused) {
  EXPECT_NE(errorOf("hand: h\nobject: o\npositions: many\n").find("expected a whole number"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\nfriction: -1\n").find("line 3"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\nthreads: [1]\n").find("expected"), std::string::npos);
  EXPECT_NE(errorOf("object: o\n").find("missing key 'hand'"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\noutput: {formats: [pdf]}\n").find("unknown format"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\noutput: {colour: red}\n").find("output.colour"), std::string::npos);
  EXPECT_NE(errorOf("hand: [h\n").find("malformed YAML"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\nseed: 1\nseed: 2\n").find("line 4, key 'seed': key given twice"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\noutput:\n  dir: a\n  dir: b\n").find("output.dir"), std::string::npos);
  EXPECT_NE(errorOf("hand: h\nobject: o\nobject_scale: 2\nobject_target_size: 0.1\n").find("both"), std::string::npos);
}

TEST(Job, MissingFileIsBadInput) {
  try {
    readJob("/nonexistent/job.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.file(), "/nonexistent/job.yaml");
  }
}
