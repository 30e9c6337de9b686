// The shard part file (grasp/grasp_part.hpp) carries every finger status by its name and refuses
// an unknown one.
#include <gtest/gtest.h>

#include <filesystem>

#include "../test_temp.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/digest.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/grasp_part.hpp"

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
