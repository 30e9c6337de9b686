// shake.preset in a job file: the preset's protocol, the other shake keys given over it, and the
// planner's friction kept out when the preset has its own (physics/shake_options.hpp)
#include <gtest/gtest.h>

#include <string>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/job/job_runner.hpp"

using namespace graspgen;

namespace {
Job job(const std::string& shake) {
  return readJobText("hand: h.yaml\nobject: o.yaml\nfriction: 0.4\nshake: " + shake + "\n",
                     (test::scratchDir("job_shake_preset") / "job.yaml").string());
}
}  // namespace

TEST(JobShakePreset, PresetThenTheKeysGiven) {
  const Job j = job("{enabled: true, preset: dexgraspbench, mass: 0.3}");
  EXPECT_EQ(j.shake.preset, "dexgraspbench");
  EXPECT_EQ(j.shake.mass, 0.3);           // given: over the preset's 0.1
  EXPECT_EQ(j.shake.load_time, 2.0);      // the preset's
  EXPECT_EQ(j.shake.max_drift_mm, 50.0);
  const ShakeOptions so = shakeOptions(j);
  EXPECT_EQ(so.friction, 0.6) << "the benchmark's friction, not the planner's 0.4";
  const Job plain = job("{enabled: true, from_grasp: true}");
  EXPECT_EQ(plain.shake.preset, "graspgen");
  EXPECT_TRUE(plain.shake.from_grasp);
  EXPECT_EQ(shakeOptions(plain).friction, 0.4);
  EXPECT_EQ(plain.shake.load_time, ShakeOptions{}.load_time);
}

TEST(JobShakePreset, UnknownPresetNamesTheLine) {
  try {
    job("{enabled: true, preset: mujoco}");
    FAIL() << "an unknown preset was read";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("mujoco"), std::string::npos) << m;
    EXPECT_NE(m.find("dexgraspbench"), std::string::npos) << m;
    EXPECT_NE(m.find("job.yaml"), std::string::npos) << m;
  }
}
