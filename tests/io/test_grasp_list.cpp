#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>
#include <tuple>

#include "../test_temp.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/digest.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/io/stability_keys.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/io/text_quote.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

GraspList sampleList() {
  GraspList l;
  l.header.program_version = "0.1.0";
  l.header.job = "job.yaml";
  l.header.hand_name = "sah";
  l.header.hand_yaml = "/h/hand.yaml";
  l.header.hand_digest = "abc";
  l.header.object_mesh = "/o/mug.obj";
  l.header.object_scale = 0.001;
  l.header.seed = 3;
  l.header.parameters = {{"friction", "0.5"}};
  for (int i = 0; i < 2; ++i) {
    Grasp g;
    g.rank = i + 1;
    g.frame_index = 10 + i;
    g.X_OP = Pose::Identity();
    g.X_OP.linear() = Eigen::AngleAxisd(0.3 + i, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    g.X_OP.translation() = Vec3(0.1, -0.2, 1.0 / 3.0);
    g.contact_count = 3;
    g.curvature_quality = 0.1 + 0.2;
    g.epsilon = 1e-17;
    g.joints = {{"j1", 0.5}, {"j2", -1.0 / 7.0}};
    for (const char* f : {"thumb", "fore", "middle", "ring"}) {
      FingerContact c;
      c.finger = f;
      c.status = std::string(f) == "ring" ? ContactStatus::Rest : ContactStatus::Contact;
      c.in_contact = c.status == ContactStatus::Contact;
      if (c.in_contact) {
        c.p_O = Vec3(0.01, 0.02, 0.03);
        c.n_O = Vec3(0, 0, 1);
        c.triangle = 42;
        c.curvature_score = 0.75;
      }
      g.fingers.push_back(c);
    }
    l.grasps.push_back(g);
  }
  return l;
}

}  // namespace

TEST(NumberFormat, ShortestRoundTrip) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 123456789.125, 1e-17}) EXPECT_EQ(std::stod(formatDouble(v)), v);
  EXPECT_EQ(formatDouble(0.1), "0.1");
  EXPECT_EQ(formatDouble(-0.0), "0");
}

TEST(GraspList, YamlRoundTripIsExact) {
  const GraspList a = sampleList();
  const fs::path p = graspgen::test::scratchDir("list") / "list.yaml";
  writeFileAtomic(p, graspListYaml(a));
  const GraspList b = readGraspList(p.string());
  ASSERT_EQ(b.grasps.size(), 2u);
  EXPECT_EQ(b.header.hand_digest, "abc");
  EXPECT_EQ(b.header.object_scale, 0.001);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(b.grasps[i].frame_index, a.grasps[i].frame_index);
    EXPECT_LT((b.grasps[i].X_OP.matrix() - a.grasps[i].X_OP.matrix()).norm(), 1e-15);
    EXPECT_EQ(b.grasps[i].joints, a.grasps[i].joints);
    EXPECT_EQ(b.grasps[i].epsilon, a.grasps[i].epsilon);
    EXPECT_EQ(b.grasps[i].fingers[3].status, ContactStatus::Rest);
    EXPECT_TRUE(b.grasps[i].fingers[0].in_contact);
    EXPECT_EQ(b.grasps[i].fingers[0].triangle, 42);
  }
}

TEST(GraspList, AnEmptyListReadsBackEmpty) {
  // a run that finds nothing still writes a list that graspselect and verify can read
  GraspList a = sampleList();
  a.grasps.clear();
  const std::string yaml = graspListYaml(a);
  EXPECT_NE(yaml.find("\ngrasps: []\n"), std::string::npos);
  const fs::path p = graspgen::test::scratchDir("list") / "empty.yaml";
  writeFileAtomic(p, yaml);
  const GraspList b = readGraspList(p.string());
  EXPECT_TRUE(b.grasps.empty());
  EXPECT_EQ(b.header.hand_name, "sah");
}

TEST(GraspList, CsvHasOneRowPerGraspAndNamedColumns) {
  const std::string csv = graspListCsv(sampleList());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_EQ(csv.rfind("rank,frame,x,y,z,qw,qx,qy,qz,contacts,curvature_quality,epsilon,j1,j2,thumb_contact", 0), 0u);
}

namespace {
// RFC 4180 records of a CSV text (quoted fields, doubled quotes, commas and newlines inside quotes)
std::vector<std::vector<std::string>> csvRecords(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') rows.back().back() += '"', ++i;
      else if (c == '"') quoted = false;
      else rows.back().back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();  // the last newline
  return rows;
}
}  // namespace

TEST(GraspList, AnyNameRoundTripsThroughYamlAndCsv) {
  // names that break a YAML flow map, a YAML key or a CSV header when written as they are
  const std::vector<std::string> names = {"fore, status: rest", "a: b #c", "yes", "null", "0", "~", "\"q\"", "back\\slash",
                                          "tab\tname", "new\nline", "- dash", "[x]", "{y}", "&a", "*b", "!c", "%d", "@e",
                                          "'g'", " lead", "trail ", "#h", "?i", "|j", ">k", "\xc3\xbcn\xc3\xaf",
                                          "x\xe2\x80\xa8y", "x\xc2\x85y", "bell\x07"};
  GraspList a = sampleList();
  a.header.hand_name = "hand: {x}";
  for (Grasp& g : a.grasps) {
    g.joints.clear();
    g.fingers.clear();
    for (std::size_t i = 0; i < names.size(); ++i) {
      g.joints.emplace_back(names[i], 0.01 * double(i));
      FingerContact c;
      c.finger = names[i];
      c.status = i % 2 ? ContactStatus::Rest : ContactStatus::Contact;
      c.in_contact = c.status == ContactStatus::Contact;
      c.link = names[names.size() - 1 - i];
      if (c.in_contact) c.n_O = Vec3(0, 0, 1), c.triangle = 1;
      g.fingers.push_back(c);
    }
    g.link_contacts = {g.fingers.front()};
  }
  const fs::path p = graspgen::test::scratchDir("names") / "list.yaml";
  writeFileAtomic(p, graspListYaml(a));
  const GraspList b = readGraspList(p.string());
  EXPECT_EQ(b.header.hand_name, "hand: {x}");
  ASSERT_EQ(b.grasps.size(), a.grasps.size());
  for (std::size_t k = 0; k < a.grasps.size(); ++k) {
    EXPECT_EQ(b.grasps[k].joints, a.grasps[k].joints);
    ASSERT_EQ(b.grasps[k].fingers.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      EXPECT_EQ(b.grasps[k].fingers[i].finger, names[i]);
      EXPECT_EQ(b.grasps[k].fingers[i].status, a.grasps[k].fingers[i].status) << names[i];
      EXPECT_EQ(b.grasps[k].fingers[i].link, a.grasps[k].fingers[i].link);
    }
    ASSERT_EQ(b.grasps[k].link_contacts.size(), 1u);
    EXPECT_EQ(b.grasps[k].link_contacts[0].finger, names[0]);
  }
  // the CSV: every record has the header's column count, and the names come back as columns
  const auto rows = csvRecords(graspListCsv(a));
  ASSERT_EQ(rows.size(), 1 + a.grasps.size());
  for (const auto& r : rows) EXPECT_EQ(r.size(), rows[0].size());
  EXPECT_EQ(rows[0].size(), 12 + 10 * names.size());
  EXPECT_EQ(rows[0][12], names[0]);
  EXPECT_EQ(rows[0][12 + names.size()], "fore, status: rest_contact");
  EXPECT_EQ(rows[0][12 + names.size() + 9], "a: b #c_contact");
}

TEST(TextQuote, PlainNamesStayAsTheyAre) {
  // the shipped hands' names and the job's keys: the same bytes as before quoting existed
  for (const char* s : {"thumb", "joint_0", "rh_FFJ3", "fore_distal", "shake.mass", "force_ellipsoid_angle_deg", "a/b-c.d"}) {
    EXPECT_EQ(yamlScalar(s), s);
    EXPECT_EQ(csvField(s), s);
  }
  EXPECT_EQ(yamlScalar("Off"), "\"Off\"");
  EXPECT_EQ(yamlQuoted("a\"b\\c\x01"), "\"a\\\"b\\\\c\\x01\"");
  EXPECT_EQ(csvField("a,\"b\""), "\"a,\"\"b\"\"\"");
}

TEST(GraspList, BadFilesAreRefused) {
  EXPECT_THROW(readGraspList("/nonexistent.yaml"), Error);
  const fs::path p = graspgen::test::scratchDir("list") / "bad.yaml";
  writeFileAtomic(p, "format: something-else\n");
  EXPECT_THROW(readGraspList(p.string()), Error);
  writeFileAtomic(p, "format: \"graspgen-grasp-list/1\"\nheader: {hand: {name: x}}\n");
  EXPECT_THROW(readGraspList(p.string()), Error);
}

TEST(GraspList, RanksMustCountUpFromOne) {
  // grasp_list_format.md: the grasps are ranked 1..N in list order; a list whose second grasp says
  // rank 3 (a grasp missing, or the order edited) is refused naming the rank (read unsealed: the
  // edit breaks the digest)
  const fs::path p = graspgen::test::scratchDir("list_rank") / "list.yaml";
  std::string text = graspListYaml(sampleList());
  const std::size_t at = text.find("rank: 2");
  ASSERT_NE(at, std::string::npos) << "precondition: the second grasp's rank as written";
  writeFileAtomic(p, text);
  EXPECT_EQ(readGraspList(p.string(), true).grasps[1].rank, 2);
  for (const char* other : {"rank: 3", "rank: 1", "rank: 0"}) {
    text.replace(at, 7, other);
    writeFileAtomic(p, text);
    try {
      readGraspList(p.string(), true);
      ADD_FAILURE() << "a second grasp of " << other << " was read";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("expected rank 2"), std::string::npos) << e.what();
    }
  }
}

TEST(GraspList, APalmQuaternionOffUnitLengthIsRefused) {
  // grasp_list_format.md: quaternions are unit, written to 17 digits (norm 1 within ~1e-16). One
  // scaled by 1.001 is damage, refused naming the line; one scaled by 1 + 1e-9 still reads (read
  // unsealed: the edit breaks the digest)
  const fs::path p = graspgen::test::scratchDir("list_quaternion") / "list.yaml";
  const std::string text = graspListYaml(sampleList());
  const Quat q(sampleList().grasps[1].X_OP.rotation());
  const std::string line = "palm_quaternion_wxyz: [" + formatDouble(q.w()) + ", " + formatDouble(q.x()) + ", " +
                           formatDouble(q.y()) + ", " + formatDouble(q.z()) + "]";
  const std::size_t at = text.find(line);
  ASSERT_NE(at, std::string::npos) << "precondition: the quaternion as written";
  auto scaled = [&](double f) {
    std::string t = text;
    t.replace(at, line.size(), "palm_quaternion_wxyz: [" + formatDouble(f * q.w()) + ", " + formatDouble(f * q.x()) + ", " +
                                   formatDouble(f * q.y()) + ", " + formatDouble(f * q.z()) + "]");
    writeFileAtomic(p, t);
    return readGraspList(p.string(), true);
  };
  EXPECT_NO_THROW(scaled(1 + 1e-9));
  try {
    scaled(1.001);
    ADD_FAILURE() << "a quaternion of norm 1.001 was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not unit"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line "), std::string::npos) << e.what();
  }
}

TEST(GraspList, HoldingFieldsRoundTripAndOldListsStayOld) {
  // the holding fields: written only when set, read back exactly; a list without them has none
  GraspList a = sampleList();
  const std::string plain_csv = graspListCsv(a);
  EXPECT_EQ(graspListYaml(a).find("shake:"), std::string::npos);
  EXPECT_EQ(plain_csv.find("shake_pass"), std::string::npos);
  a.grasps[0].holding = {true, 0.125, 0.75, true, true, 3.5, 1.0 / 3.0};
  a.grasps[1].holding = {true, 0.0625, 0.25, true, false, 80.0, 45.5};
  const std::string tmpl = (fs::temp_directory_path() / "graspgen_list_holding_XXXXXX").string();
  std::string dir = tmpl;
  ASSERT_NE(mkdtemp(dir.data()), nullptr);
  const fs::path p = fs::path(dir) / "list.yaml";
  writeFileAtomic(p, graspListYaml(a));
  const GraspList b = readGraspList(p.string());
  for (size_t i = 0; i < 2; ++i) {
    const GraspHolding &x = a.grasps[i].holding, &y = b.grasps[i].holding;
    EXPECT_TRUE(y.has_quality && y.shaken);
    EXPECT_EQ(y.epsilon_fine, x.epsilon_fine);
    EXPECT_EQ(y.robustness, x.robustness);
    EXPECT_EQ(y.shake_pass, x.shake_pass);
    EXPECT_EQ(y.shake_drift_mm, x.shake_drift_mm);
    EXPECT_EQ(y.shake_drift_deg, x.shake_drift_deg);
  }
  const std::string csv = graspListCsv(a);
  EXPECT_NE(csv.find(",epsilon,epsilon_fine,robustness,shake_pass,shake_drift_mm,shake_drift_deg,"), std::string::npos);
  writeFileAtomic(p, graspListYaml(sampleList()));
  const GraspList c = readGraspList(p.string());
  EXPECT_FALSE(c.grasps[0].holding.has_quality);
  EXPECT_FALSE(c.grasps[0].holding.shaken);
  fs::remove_all(dir);
}

TEST(GraspList, ReadsMajorVersionsTwoToFourWithAnyMinorAndRefusesOtherMajors) {
  // lib/graspgen/io/format/grasp_list_format.md: a minor version only adds keys; another major is refused by name
  const fs::path dir = graspgen::test::scratchDir("list_versions");
  auto message = [&](const std::string& format) -> std::string {
    GraspList a = sampleList();
    a.header.format = format;  // written sealed, as a writer of that version would
    const fs::path p = dir / "v.yaml";
    writeFileAtomic(p, graspListYaml(a));
    try {
      const GraspList b = readGraspList(p.string());
      EXPECT_EQ(b.grasps.size(), a.grasps.size());
      EXPECT_EQ(b.header.format, "graspgen-grasp-list/4");  // written again in this graspgen's format
      return "";
    } catch (const Error& e) {
      return e.what();
    }
  };
  EXPECT_EQ(message("graspgen-grasp-list/2"), "");
  EXPECT_EQ(message("graspgen-grasp-list/2.7"), "");
  EXPECT_EQ(message("graspgen-grasp-list/3"), "");
  EXPECT_EQ(message("graspgen-grasp-list/3.1"), "");
  EXPECT_EQ(message("graspgen-grasp-list/4"), "");
  EXPECT_EQ(message("graspgen-grasp-list/4.1"), "");
  EXPECT_NE(message("graspgen-grasp-list/5").find("format major version 5"), std::string::npos);
  EXPECT_NE(message("graspgen-grasp-list/5.0").find("reads major versions 2 to 4 only"), std::string::npos);
  EXPECT_NE(message("graspgen-grasp-list/1").find("older list"), std::string::npos);
  EXPECT_NE(message("graspgen-grasp-list/two").find("expected a graspgen grasp list"), std::string::npos);
  // an unknown major is named even when its body is nothing this reader knows
  writeFileAtomic(dir / "v5.yaml", "format: \"graspgen-grasp-list/5\"\nitems: 3\n");
  try {
    readGraspList((dir / "v5.yaml").string());
    ADD_FAILURE() << "a list of major version 5 was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("format major version 5"), std::string::npos) << e.what();
  }
}

namespace {

// a list whose one grasp has a finger of every status
GraspList everyStatusList() {
  GraspList l = sampleList();
  l.grasps.resize(1);
  std::vector<FingerContact>& fingers = l.grasps[0].fingers;
  fingers.clear();
  for (ContactStatus s : kContactStatuses) {
    FingerContact c;
    c.finger = "f" + std::to_string(fingers.size());
    c.status = s;
    c.in_contact = s == ContactStatus::Contact;
    if (s != ContactStatus::Rest) {
      c.p_O = Vec3(0.01, 0.02, 0.03);
      c.n_O = Vec3(0, 0, 1);
      c.triangle = 7;
      c.curvature_score = 0.5;
    }
    fingers.push_back(c);
  }
  return l;
}

// replaces the closing line of a list's text by a valid one (the list was edited on purpose)
std::string reseal(std::string text) {
  text.resize(text.rfind("\ncheck: {grasps: ") + 1);
  std::size_t n = 0;
  for (std::size_t k = text.find("\n  - rank:"); k != std::string::npos; k = text.find("\n  - rank:", k + 1)) ++n;
  return text + "check: {grasps: " + std::to_string(n) + ", digest: \"" + hex16(fnv1a64(text)) + "\"}\n";
}

}  // namespace

TEST(ContactStatus, EveryNameParsesBackAndOthersDoNot) {
  const std::vector<std::string> written{"contact", "rest", "filtered:force_ellipsoid", "filtered:sharp_edge"};
  ASSERT_EQ(std::size(kContactStatuses), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(contactStatusName(kContactStatuses[i]), written[i]);  // the bytes of the lists never change
    EXPECT_EQ(parseContactStatus(written[i]), kContactStatuses[i]);
  }
  for (const char* bad : {"", "Contact", "filtered", "filtered:", "rest ", "resting"}) EXPECT_FALSE(parseContactStatus(bad)) << bad;
}

TEST(GraspList, EveryContactStatusRoundTrips) {
  const fs::path dir = graspgen::test::scratchDir("list_status");
  const GraspList a = everyStatusList();
  const std::string text = graspListYaml(a);
  for (ContactStatus s : kContactStatuses)
    EXPECT_NE(text.find(std::string("status: ") + contactStatusName(s)), std::string::npos) << contactStatusName(s);
  writeFileAtomic(dir / "s.yaml", text);
  const GraspList b = readGraspList((dir / "s.yaml").string());
  ASSERT_EQ(b.grasps.size(), 1u);
  ASSERT_EQ(b.grasps[0].fingers.size(), std::size(kContactStatuses));
  for (std::size_t i = 0; i < b.grasps[0].fingers.size(); ++i) {
    const FingerContact& f = b.grasps[0].fingers[i];
    EXPECT_EQ(f.status, kContactStatuses[i]) << f.finger;
    EXPECT_EQ(f.in_contact, kContactStatuses[i] == ContactStatus::Contact) << f.finger;
    EXPECT_EQ(f.triangle, kContactStatuses[i] == ContactStatus::Rest ? -1 : 7) << f.finger;
  }
  for (ContactStatus s : kContactStatuses)  // and written again by the same name
    EXPECT_NE(graspListYaml(b).find(std::string("status: ") + contactStatusName(s)), std::string::npos) << contactStatusName(s);
  fs::remove_all(dir);
}

TEST(GraspList, AnUnknownStatusIsRefusedByFileGraspAndName) {
  const fs::path dir = graspgen::test::scratchDir("list_bad_status");
  const std::string text = graspListYaml(everyStatusList());
  const std::string from = "status: filtered:sharp_edge";
  ASSERT_NE(text.find(from), std::string::npos);
  std::string bad = text;
  bad.replace(bad.find(from), from.size(), "status: filtered:too_sharp");
  const fs::path p = dir / "bad_status.yaml";
  writeFileAtomic(p, reseal(bad));
  try {
    readGraspList(p.string());
    ADD_FAILURE() << "a list with an unknown finger status was read";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    for (const std::string& part : {p.string(), std::string("grasp 1"), std::string("finger f3"), std::string("'filtered:too_sharp'")})
      EXPECT_NE(m.find(part), std::string::npos) << "'" << part << "' not in: " << m;
  }
  // the same list resealed without the edit reads: the refusal is the status, not the reseal
  writeFileAtomic(p, reseal(text));
  EXPECT_NO_THROW(readGraspList(p.string()));
  fs::remove_all(dir);
}

TEST(GraspList, HeaderStabilityKeysAreHeldToTheJobsRanges) {
  // a sealed list (a re-sealed edit) whose header verify would trust
  const fs::path p = graspgen::test::scratchDir("header") / "list.yaml";
  for (const auto& [key, value, want] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"cone_edges", "x", "expected a whole number, got 'x'"},
           {"cone_edges", "1000000", "expected a whole number in [3, 64], got 1000000"},
           {"min_contacts", "-1", "expected a whole number in [2, 20], got -1"},
           {"friction", ".inf", "expected a number in [0, 10], got .inf"}}) {
    GraspList a = sampleList();
    a.header.parameters = {{"friction", "0.5"}, {"cone_edges", "8"}, {"min_contacts", "3"}};
    for (auto& [k, v] : a.header.parameters)
      if (k == key) v = value;
    writeFileAtomic(p, graspListYaml(a));
    for (bool unsealed : {false, true}) {
      try {
        readGraspList(p.string(), unsealed);
        ADD_FAILURE() << key << ": " << value << " was accepted";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::BadInput);
        EXPECT_NE(e.where().find("key 'header.parameters." + key + "'"), std::string::npos) << e.what();
        EXPECT_NE(e.where().find("line "), std::string::npos) << e.what();
        EXPECT_NE(e.problem().find(want), std::string::npos) << e.what();
      }
    }
  }
  // the values in range read back, and listStability gives them typed (the fallback's when absent)
  GraspList a = sampleList();
  a.header.parameters = {{"friction", "0.75"}, {"cone_edges", "16"}};
  writeFileAtomic(p, graspListYaml(a));
  const StabilityKeys fallback{0.5, 8, 3, 0.0};
  const StabilityKeys k = listStability(readGraspList(p.string()).header, p.string(), fallback);
  EXPECT_EQ(k.friction, 0.75);
  EXPECT_EQ(k.cone_edges, 16);
  EXPECT_EQ(k.min_contacts, fallback.min_contacts);
}
