// The selection file's keys are declared once, as the rows of selectKeys(): the reader, the
// defaults and docs/selection-reference.md's table come from them. These tests hold the
// generated table, the selector's defaults and the rows' ranges to the reader.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/select/select_keys.hpp"

using namespace graspgen;

namespace {

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scratchPath(const std::string& name) { return (graspgen::test::scratchDir("select_keys") / name).string(); }

// the smallest selection, with key: value pairs put in (a key "ring.yaw" into the ring map)
std::string selectionText(const std::map<std::string, std::string>& set) {
  std::map<std::string, std::string> keys{{"grasps", "g.yaml"},          {"robot", "r.yaml"},
                                          {"scene", "s.yaml"},           {"object", "{}"},
                                          {"ring.inner_radius", "0.5"},  {"ring.outer_radius", "1.1"}};
  for (const auto& [key, value] : set) keys[key] = value;
  std::map<std::string, std::string> sections{{"ring", ""}, {"output", ""}};
  std::string text;
  for (const auto& [key, value] : keys) {
    const std::size_t dot = key.find('.');
    if (dot == std::string::npos) {
      text += key + ": " + value + "\n";
      continue;
    }
    std::string& body = sections[key.substr(0, dot)];
    body += (body.empty() ? "" : ", ") + key.substr(dot + 1) + ": " + value;
  }
  for (const auto& [name, body] : sections) text += name + ": {" + body + "}\n";
  return text;
}

SelectJob read(const std::map<std::string, std::string>& set = {}) { return readSelectJobText(selectionText(set), scratchPath("sel.yaml")); }

std::string errorOf(const std::string& text) {
  try {
    readSelectJobText(text, scratchPath("bad.yaml"));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string errorOf(const std::map<std::string, std::string>& set) { return errorOf(selectionText(set)); }

}  // namespace

TEST(SelectKeys, DocsTableIsTheGeneratedOne) {
  const std::string doc = fileText(std::string(GRASPGEN_SOURCE_DIR) + "/docs/selection-reference.md");
  ASSERT_NE(doc, "") << "docs/selection-reference.md not found";
  EXPECT_TRUE(doc.find(selectKeyTable()) != std::string::npos)
      << "docs/selection-reference.md's key table differs from the keys' rows: replace it with the output of `graspselect --keys`";
}

// one row per key, each with its meaning (no pipe: it would split the Markdown cell)
TEST(SelectKeys, KeysAreUniqueAndDocumented) {
  std::set<std::string> names;
  for (const SelectKey& k : selectKeys()) {
    const std::string doc = k.doc;
    EXPECT_TRUE(doc.size() > 5 && doc.find('|') == std::string::npos) << k.key << ": '" << doc << "'";
    names.insert(k.key);
  }
  EXPECT_EQ(names.size(), selectKeys().size()) << "a key is declared twice";
  EXPECT_EQ(names.size(), 21u);
}

// every key without a default in words defaults to the selector's own (SelectOptions{}): the
// smallest file, SelectJob{} and the selector agree; threads is the file's own (0 = every core)
TEST(SelectKeys, SmallestFileHoldsTheSelectorsDefaults) {
  const SelectJob read_job = read();
  SelectJob selector;
  static_cast<SelectOptions&>(selector) = SelectOptions{};
  selector.ring.inner_radius = 0.5;  // the smallest file's (required)
  selector.ring.outer_radius = 1.1;
  int compared = 0;
  for (const SelectKey& k : selectKeys()) {
    if (k.default_doc) continue;
    const std::string key = k.key;
    if (key == "threads") {
      EXPECT_EQ(read_job.threads, 0);
      EXPECT_EQ(SelectJob{}.threads, 0);
      continue;
    }
    EXPECT_EQ(selectKeyText(k, read_job), selectKeyText(k, selector)) << "the default of " << key;
    EXPECT_EQ(selectKeyText(k, read_job), selectKeyText(k, SelectJob{})) << "the default of " << key;
    ++compared;
  }
  EXPECT_GE(compared, 10);
}

// each row's range is the reader's: a value just outside it is refused, naming the key and its
// line; the values at its ends are read (in the file's units)
TEST(SelectKeys, ValuesOutsideARowsRangeAreRefused) {
  int checked = 0;
  for (const SelectKey& k : selectKeys()) {
    if (!(k.hi > k.lo)) continue;
    const std::string key = k.key;
    SelectJob probe;
    const bool whole = !std::holds_alternative<double*>(k.member(probe));
    const auto text = [&](double v, long long step) {
      return whole ? std::to_string((long long)v + step) : formatDouble(v + double(step) * (0.001 + std::abs(v) * 0.001));
    };
    for (const std::string& bad : {text(k.hi, 1), text(k.lo, -1)}) {
      const std::string e = errorOf({{key, bad}});
      EXPECT_NE(e.find("'" + key + "'"), std::string::npos) << key << " = " << bad << ": " << e;
      EXPECT_NE(e.find("line "), std::string::npos) << key << ": " << e;
    }
    // the radii bound each other (inner < outer): their ends are read together
    if (key == "ring.inner_radius" || key == "ring.outer_radius") continue;
    for (const std::string& good : {text(k.lo, 0), text(k.hi, 0)}) EXPECT_EQ(errorOf({{key, good}}), "") << key << " = " << good;
    ++checked;
  }
  EXPECT_GE(checked, 10);
  EXPECT_EQ(errorOf({{"ring.inner_radius", "0"}, {"ring.outer_radius", "100"}}), "");
}

TEST(SelectKeys, DegreesAreReadAsRadians) {
  EXPECT_NEAR(read({{"ring.yaw_jitter_deg", "90"}}).ring.yaw_jitter, M_PI / 2, 1e-15);
  EXPECT_EQ(read({{"ring.yaw_jitter", "0.25"}}).ring.yaw_jitter, 0.25);
  EXPECT_NE(errorOf({{"ring.yaw_jitter", "0.1"}, {"ring.yaw_jitter_deg", "5"}}).find("got both"), std::string::npos);
}

TEST(SelectKeys, YawIsReadByName) {
  EXPECT_EQ(read({{"ring.yaw", "random"}}).ring.yaw, YawPolicy::Random);
  EXPECT_EQ(read({{"ring.yaw", "face_object"}}).ring.yaw, YawPolicy::FaceObject);
  const std::string e = errorOf({{"ring.yaw", "towards"}});
  EXPECT_NE(e.find("'ring.yaw'"), std::string::npos) << e;
  EXPECT_NE(e.find("face_object or random, got 'towards'"), std::string::npos) << e;
}

// the inputs are resolved against the file's folder; output.dir defaults to that folder
TEST(SelectKeys, PathsAreTheFilesAndOutputsGoBesideIt) {
  const std::string path = scratchPath("paths.yaml");
  const SelectJob j = readSelectJobText(selectionText({{"output.name", "run7"}}), path);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  EXPECT_EQ(j.grasps, folder + "/g.yaml");
  EXPECT_EQ(j.robot, folder + "/r.yaml");
  EXPECT_EQ(j.scene, folder + "/s.yaml");
  EXPECT_EQ(j.out_dir, folder);
  EXPECT_EQ(j.out_name, "run7");
  EXPECT_EQ(readSelectJobText(selectionText({{"output.dir", "sub/../out"}}), path).out_dir, folder + "/out");
  EXPECT_NE(errorOf({{"output.name", "a/b"}}).find("name"), std::string::npos);
  // `graspselect sel.yaml` in the file's folder writes there (not into "", which no folder is)
  EXPECT_EQ(readSelectJobText(selectionText({}), "sel.yaml").out_dir, ".");
}

TEST(SelectKeys, RequiredKeysAndSectionsAreNamed) {
  std::string e = errorOf("grasps: g\nrobot: r\nscene: s\nobject: {}\n");
  EXPECT_NE(e.find("missing key 'ring'"), std::string::npos) << e;
  EXPECT_NE(e.find("add ring: {inner_radius, outer_radius}"), std::string::npos) << e;
  e = errorOf("grasps: g\nrobot: r\nscene: s\nring: {inner_radius: 0.5, outer_radius: 1}\n");
  EXPECT_NE(e.find("missing key 'object'"), std::string::npos) << e;
  e = errorOf("grasps: g\nrobot: r\nscene: s\nobject: {}\nring: {inner_radius: 0.5}\n");
  EXPECT_NE(e.find("missing key 'outer_radius'"), std::string::npos) << e;
  e = errorOf("robot: r\nscene: s\nobject: {}\nring: {inner_radius: 0.5, outer_radius: 1}\n");
  EXPECT_NE(e.find("missing key 'grasps'"), std::string::npos) << e;
  e = errorOf({{"ring.radius", "1"}});
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(errorOf({{"object", "{position: [0, 0, 1], colour: red}"}}).find("colour"), std::string::npos);
}
