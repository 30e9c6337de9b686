// The defaults docs/job-reference.md documents for the job file ('The job file' table, column 'default') are
// the values a job with no optional key reads: the docs cannot drift from the code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../test_temp.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/io/number_format.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
  size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return s.substr(i);
}

// a Markdown table row's cells; "\|" is a pipe inside a cell
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cur;
  for (size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
      cur += '|';
      ++i;
    } else if (row[i] == '|') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += row[i];
    }
  }
  return out;
}

// splits at ", " and " / " outside brackets and parentheses
std::vector<std::string> splitTop(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '[' || c == '(') ++depth;
    if (c == ']' || c == ')') --depth;
    if (depth == 0 && c == ',' && i + 1 < s.size() && s[i + 1] == ' ') {
      out.push_back(trim(cur));
      cur.clear();
      ++i;
    } else if (depth == 0 && s.compare(i, 3, " / ") == 0) {
      out.push_back(trim(cur));
      cur.clear();
      i += 2;
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

// "70 (the authors' code)" -> "70", "80 deg" -> "80"
std::string bare(std::string v) {
  const size_t p = v.find(" (");
  if (p != std::string::npos) v = v.substr(0, p);
  v = trim(v);
  if (v.size() > 4 && v.compare(v.size() - 4, 4, " deg") == 0) v = v.substr(0, v.size() - 4);
  return v;
}

bool isNumber(const std::string& s, double& x) {
  if (s.empty()) return false;
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// the README's way of writing a value, in the form `expected` has (formatDouble for numbers)
std::string canonical(const std::string& v) {
  double x = 0;
  if (isNumber(v, x)) return formatDouble(x);
  if (v.size() >= 2 && v.front() == '[' && v.back() == ']') {
    std::string out;
    for (const auto& e : splitTop(v.substr(1, v.size() - 2))) out += (out.empty() ? "[" : ", ") + canonical(e);
    return out + "]";
  }
  return v;
}

struct ReadmeRow {
  std::vector<std::string> keys, values;
  int line = 0;
};

std::vector<ReadmeRow> readmeJobTable() {
  std::ifstream in(std::string(GRASPGEN_SOURCE_DIR) + "/docs/job-reference.md");
  std::string l;
  int n = 0;
  bool section = false, table = false;
  std::vector<ReadmeRow> rows;
  while (std::getline(in, l)) {
    ++n;
    if (l.rfind("## ", 0) == 0) {
      if (section) break;
      section = l == "## The job file";
      continue;
    }
    if (!section) continue;
    if (l.rfind("|", 0) != 0) {
      if (table) break;
      continue;
    }
    const auto c = cells(l);
    if (c.size() != 3) continue;
    if (c[0] == "key" || c[0].rfind("---", 0) == 0) {
      table = true;
      continue;
    }
    ReadmeRow r;
    r.line = n;
    std::string prefix;  // "shake.enabled, .mass": the keys after the first share its prefix
    for (const auto& k : splitTop(c[0])) {
      if (!k.empty() && k[0] == '.') r.keys.push_back(prefix + k.substr(1));
      else {
        r.keys.push_back(k);
        const size_t dot = k.find('.');
        prefix = dot == std::string::npos ? "" : k.substr(0, dot + 1);
      }
    }
    r.values = splitTop(c[2]);
    rows.push_back(r);
  }
  return rows;
}

std::string degreesParameter(const Job& j, const std::string& key) {
  for (const auto& [k, v] : j.parameters)
    if (k == key) return v;
  return "?";
}

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "[" : ", ") + formatDouble(x);
  return s + "]";
}

}  // namespace

TEST(JobDefaults, ReadmeTableMatchesAnEmptyJob) {
  const fs::path dir = graspgen::test::scratchDir("job_defaults");
  const Job j = readJobText("hand: h.yaml\nobject: o.yaml\n", (dir / "empty.yaml").string());
  const auto b = [](bool x) { return std::string(x ? "true" : "false"); };
  const auto i = [](long long x) { return std::to_string(x); };
  // every key with a plain default, as the empty job holds it
  const std::map<std::string, std::string> expected = {
      {"frames", frameKindName(j.planner.frames)}, {"contacts", contactKindName(j.planner.contacts)}, {"ranking", rankingName(j.list.ranking)},
      {"surface_points", i(j.planner.surface.points)}, {"rolls", i(j.planner.surface.rolls)}, {"standoffs", numbers(j.planner.surface.standoffs)},
      {"thumb_candidates", i(j.planner.thumb_candidates)}, {"finger_candidates", i(j.planner.finger_candidates)},
      {"positions", i(j.planner.positions)}, {"orientations", i(j.planner.orientations)},
      {"k_max", i(j.workspace.k_max)}, {"r_min", formatDouble(j.workspace.r_min)},
      {"force_ellipsoid_angle_deg", degreesParameter(j, "force_ellipsoid_angle_deg")},
      {"sharp_edge_angle_deg", degreesParameter(j, "sharp_edge_angle_deg")},
      {"friction", formatDouble(j.planner.friction)}, {"cone_edges", i(j.planner.cone_edges)}, {"min_contacts", i(j.planner.min_contacts)},
      {"use_hierarchy", b(j.planner.use_hierarchy)},
      {"max_grasps", i(j.list.max_grasps)}, {"remove_duplicates", b(j.list.remove_duplicates)},
      {"duplicate_tolerance", formatDouble(j.list.duplicate_tolerance)},
      {"duplicate_angle_deg", degreesParameter(j, "duplicate_angle_deg")},
      {"thin_to", i(j.list.thin_to)}, {"thin_length", formatDouble(j.list.thin_length)},
      {"seed", std::to_string(j.run.seed)}, {"threads", i(j.run.threads)},
      {"output.dir", fs::path(j.run.out_dir).filename().string()},
      {"output.formats", std::string(j.run.formats.csv && j.run.formats.yaml ? "[csv, yaml]" : "?")},
      {"output.scenes", i(j.run.scene_exports)},
      {"min_epsilon", formatDouble(j.list.min_epsilon)}, {"target_grasps", i(j.list.target_grasps)},
      {"min_load_capacity", formatDouble(j.list.min_load_capacity)},
      {"shake.enabled", b(j.list.shake)}, {"shake.preset", j.shake.preset}, {"shake.from_grasp", b(j.shake.from_grasp)},
      {"shake.fast", b(j.shake.fast)},
      {"shake.mass", formatDouble(j.shake.mass)},
      {"shake.max_torque", formatDouble(j.shake.max_torque)}, {"shake.max_force", formatDouble(j.shake.max_force)},
      {"shake.squeeze_force", formatDouble(j.shake.squeeze_force)},
      {"shake.keep", b(j.list.shake_keep)}, {"shake.candidates", i(j.list.shake_candidates)},
      {"shake.max_drift_mm", formatDouble(j.shake.max_drift_mm)}, {"shake.max_drift_deg", formatDouble(j.shake.max_drift_deg)},
      {"motion.plan", b(j.planner.motion.plan)}, {"motion.clearance", formatDouble(j.planner.motion.clearance)},
      {"motion.approach_distance", formatDouble(j.planner.motion.approach_distance)},
      {"motion.retreat_distance", formatDouble(j.planner.motion.retreat_distance)},
      {"motion.squeeze_force", formatDouble(j.planner.motion.squeeze_force)},
      {"motion.stiffness", formatDouble(j.planner.motion.stiffness)},
      {"motion.stiffness_linear", formatDouble(j.planner.motion.stiffness_linear)},
  };
  // keys whose default the README says in words: required, or derived when the run starts (the
  // job holds the marker checked here)
  EXPECT_EQ(j.run.object_scale, 0.0);
  EXPECT_EQ(j.run.object_target_size, 0.0);
  EXPECT_EQ(j.object.sample_step, 0.0);          // half the fingertip radius (jobSampleStep)
  EXPECT_LT(j.planner.sharp_edge_distance, 0.0);  // the contact patch radius (jobSharpEdgeDistance)
  EXPECT_LT(j.planner.torsional_friction, 0.0);   // 0, or the pads' patch (jobTorsionalFriction)
  EXPECT_EQ(j.run.name, "empty");             // the job name
  EXPECT_EQ(j.list.max_frames, 0);            // 16 x the job's frames (planDenseRounds)
  const std::set<std::string> in_words = {"hand", "object", "object_scale", "object_target_size", "sample_step",
                                          "sharp_edge_distance", "torsional_friction", "output.name", "cache_dir",
                                          "max_frames"};
  const auto rows = readmeJobTable();
  ASSERT_GE(rows.size(), 20u) << "docs/job-reference.md: the job file table was not found";
  std::set<std::string> documented;
  for (const ReadmeRow& r : rows) {
    const std::string at = "docs/job-reference.md:" + std::to_string(r.line);
    ASSERT_TRUE(r.values.size() == r.keys.size() || r.values.size() == 1) << at << ": " << r.keys.size() << " keys, "
                                                                           << r.values.size() << " defaults";
    for (size_t k = 0; k < r.keys.size(); ++k) {
      const std::string& key = r.keys[k];
      documented.insert(key);
      if (in_words.count(key)) continue;
      ASSERT_TRUE(expected.count(key)) << at << ": key '" << key << "' is not checked here: add it to the test";
      const std::string v = bare(r.values[r.values.size() == 1 ? 0 : k]);
      const std::string& want = expected.at(key);
      if (v == "none" || v == "off")  // no cap, not removed, not thinned
        EXPECT_TRUE(want == "0" || want == "false") << at << ": " << key << " is " << want << ", README says " << v;
      else
        EXPECT_EQ(canonical(v), want) << at << ": the default of " << key;
    }
  }
  for (const auto& [key, value] : expected) EXPECT_TRUE(documented.count(key)) << "docs/job-reference.md documents no default for " << key;
  for (const auto& key : in_words) EXPECT_TRUE(documented.count(key)) << "docs/job-reference.md documents no default for " << key;
}
