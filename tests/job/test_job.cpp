#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/job/job_file.hpp"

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
                                 "hand: ../hands/sah/hand.yaml\nobject: mug.yaml\nframes: grid\npositions: 10\norientations: 72\n"
                                 "friction: 0.3\nforce_ellipsoid_angle_deg: 70\nseed: 7\nthreads: 2\n"
                                 "output: {dir: out, name: run1, formats: [csv]}\n");
  const Job j = readJob(p);
  const fs::path dir = fs::path(p).parent_path();
  EXPECT_EQ(j.run.hand_yaml, (dir.parent_path() / "hands/sah/hand.yaml").string());
  EXPECT_EQ(j.run.object, (dir / "mug.yaml").string());
  EXPECT_EQ(j.planner.positions, 10);
  EXPECT_DOUBLE_EQ(j.planner.friction, 0.3);
  EXPECT_NEAR(j.planner.force_ellipsoid_angle, 70 * M_PI / 180, 1e-12);
  // the header records degrees as written, not with the radian round trip's last-bit noise
  bool recorded = false;
  for (const auto& [k, v] : j.parameters)
    if (k == "force_ellipsoid_angle_deg") recorded = v == "70";
  EXPECT_TRUE(recorded);
  EXPECT_EQ(j.run.seed, 7u);
  EXPECT_EQ(j.run.out_dir, (dir / "out").string());
  EXPECT_EQ(j.run.name, "run1");
  EXPECT_TRUE(j.run.formats.csv);
  EXPECT_FALSE(j.run.formats.yaml);
}

TEST(Job, UnknownKeyNamesKeyAndLine) {
  const std::string e = errorOf("hand: h.yaml\nobject: o.yaml\nfrictoin: 0.5\n");
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("frictoin"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(Job, WrongTypeAndRangeAreRefused) {
  EXPECT_NE(errorOf("hand: h\nobject: o\nframes: grid\npositions: many\n").find("expected a whole number"), std::string::npos);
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

TEST(Job, DuplicateAngleAndThinningKeys) {
  const Job d = readJob(writeJob("list_defaults.yaml", "hand: h.yaml\nobject: o.yaml\n"));
  EXPECT_NEAR(d.list.duplicate_angle, 10 * M_PI / 180, 1e-12);
  EXPECT_EQ(d.list.thin_to, 0);
  EXPECT_EQ(d.list.thin_length, 0.0);
  const Job j = readJob(writeJob("list_keys.yaml", "hand: h.yaml\nobject: o.yaml\nremove_duplicates: true\n"
                                                   "duplicate_tolerance: 0.01\nduplicate_angle_deg: 15\n"
                                                   "thin_to: 40\nthin_length: 0.12\n"));
  EXPECT_DOUBLE_EQ(j.list.duplicate_tolerance, 0.01);
  EXPECT_NEAR(j.list.duplicate_angle, 15 * M_PI / 180, 1e-12);
  EXPECT_EQ(j.list.thin_to, 40);
  EXPECT_DOUBLE_EQ(j.list.thin_length, 0.12);
  std::map<std::string, std::string> header(j.parameters.begin(), j.parameters.end());
  EXPECT_EQ(header["duplicate_angle_deg"], "15");
  EXPECT_EQ(header["thin_to"], "40");
  EXPECT_EQ(header["thin_length"], "0.12");
  const std::string e = errorOf("hand: h.yaml\nobject: o.yaml\nthin_to: -3\n");
  EXPECT_NE(e.find("thin_to"), std::string::npos) << e;
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
}

TEST(Job, PadsDefaultToTwoContactsAndRecordTheirTorsionalFriction) {
  auto parameter = [](const Job& j, const std::string& key) {
    for (const auto& [k, v] : j.parameters)
      if (k == key) return v;
    return std::string("(absent)");
  };
  // a gripper's grasp is its two pads; the torsional friction is derived (< 0) unless given
  const Job pads = readJob(writeJob("pads.yaml", "hand: h.yaml\nobject: o.yaml\ncontacts: pads\n"));
  EXPECT_EQ(pads.planner.contacts, ContactKind::Pads);
  EXPECT_EQ(pads.planner.min_contacts, kPadMinContacts);
  EXPECT_LT(pads.planner.torsional_friction, 0.0);
  EXPECT_EQ(parameter(pads, "min_contacts"), "2");
  EXPECT_NE(parameter(pads, "torsional_friction"), "(absent)");
  const Job given = readJob(writeJob("pads3.yaml", "hand: h.yaml\nobject: o.yaml\ncontacts: pads\nmin_contacts: 3\ntorsional_friction: 0.004\n"));
  EXPECT_EQ(given.planner.min_contacts, 3);
  EXPECT_EQ(given.planner.torsional_friction, 0.004);
  EXPECT_EQ(parameter(given, "torsional_friction"), "0.004");
  // point contacts keep their header as it was (no torsional_friction line) unless the key is given
  const Job tips = readJob(writeJob("tips.yaml", "hand: h.yaml\nobject: o.yaml\n"));
  EXPECT_EQ(tips.planner.min_contacts, 3);
  EXPECT_EQ(parameter(tips, "torsional_friction"), "(absent)");
  const Job soft = readJob(writeJob("soft.yaml", "hand: h.yaml\nobject: o.yaml\ntorsional_friction: 0.002\n"));
  EXPECT_EQ(parameter(soft, "torsional_friction"), "0.002");
  // out of range, named with its line
  const std::string e = errorOf("hand: h.yaml\nobject: o.yaml\ncontacts: pads\ntorsional_friction: -0.001\n");
  EXPECT_NE(e.find("torsional_friction"), std::string::npos) << e;
  EXPECT_NE(e.find("line 4"), std::string::npos) << e;
  EXPECT_NE(errorOf("hand: h.yaml\nobject: o.yaml\ncontacts: claws\n").find("pads"), std::string::npos) << "the choices are listed";
}
