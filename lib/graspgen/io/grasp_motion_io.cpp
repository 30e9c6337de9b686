#include "graspgen/io/grasp_motion_io.hpp"

#include <cmath>

#include "graspgen/core/error.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/io/text_quote.hpp"

namespace graspgen {
namespace {

using Joints = std::vector<std::pair<std::string, double>>;

std::string lineOf(const YAML::Node& n) { return "line " + std::to_string(n.Mark().line + 1); }
constexpr const char* kFix = "regenerate the list with graspgen (the planner writes the motion)";

std::string jointsFlow(const Joints& j) {
  std::string s = "{";
  for (std::size_t i = 0; i < j.size(); ++i) s += (i ? ", " : "") + yamlScalar(j[i].first) + ": " + formatDouble(j[i].second);
  return s + "}";
}
std::string vecFlow(const Vec3& v) {
  return "[" + formatDouble(v.x()) + ", " + formatDouble(v.y()) + ", " + formatDouble(v.z()) + "]";
}

// the node at key of map n, or an Error naming the key and where the map is
YAML::Node need(const YAML::Node& n, const char* key, const std::string& path, const std::string& where) {
  if (!n.IsMap()) throw Error(path, lineOf(n), "expected '" + where + "' as a map", kFix);
  const YAML::Node v = n[key];
  if (!v) throw Error(path, lineOf(n), std::string("expected '") + where + "." + key + "', got none", kFix);
  return v;
}
double number(const YAML::Node& v, const std::string& path, const std::string& key) {
  if (!v.IsScalar()) throw Error(path, lineOf(v), "expected '" + key + "' as a number", kFix);
  double x = 0;
  if (!YAML::convert<double>::decode(v, x)) throw Error(path, lineOf(v), "expected '" + key + "' as a number, got " + v.Scalar(), kFix);
  return x;  // finiteness and ranges: graspMotionProblem, once for YAML and part files
}
Vec3 vec3(const YAML::Node& v, const std::string& path, const std::string& key) {
  if (!v.IsSequence() || v.size() != 3) throw Error(path, lineOf(v), "expected '" + key + "' as a list of 3 numbers", kFix);
  return {number(v[0], path, key), number(v[1], path, key), number(v[2], path, key)};
}
Joints joints(const YAML::Node& v, const std::string& path, const std::string& key) {
  if (!v.IsMap()) throw Error(path, lineOf(v), "expected '" + key + "' as a map of joint name: value", kFix);
  Joints j;
  for (const auto& kv : v) j.emplace_back(kv.first.as<std::string>(), number(kv.second, path, key + "." + kv.first.as<std::string>()));
  return j;
}

// the posture's names against the grasp's joints, "" when the same in the same order
std::string postureProblem(const char* name, const Joints& posture, const Joints& grasp) {
  if (posture.size() != grasp.size())
    return std::string("motion.") + name + " has " + std::to_string(posture.size()) + " joints, the grasp's joints " +
           std::to_string(grasp.size()) + " (every movable joint, in the order of joints)";
  for (std::size_t i = 0; i < posture.size(); ++i) {
    if (posture[i].first != grasp[i].first)
      return std::string("motion.") + name + " names joint '" + posture[i].first + "' where joints has '" + grasp[i].first +
             "' (the same joints in the same order)";
    if (!std::isfinite(posture[i].second))
      return std::string("expected a finite motion.") + name + " value of joint '" + posture[i].first + "', got " + formatDouble(posture[i].second);
  }
  return {};
}

std::string directionProblem(const char* name, const Vec3& d) {
  if (!d.allFinite()) return std::string("expected a finite motion.") + name;
  // 17 significant digits read back the very doubles: 1e-6 leaves room for a planner's rounding only
  if (!(std::abs(d.norm() - 1.0) <= 1e-6))
    return std::string("expected a unit motion.") + name + ", got length " + formatDouble(d.norm());
  return {};
}

std::string distanceProblem(const char* name, double d) {
  if (!std::isfinite(d) || !(d >= 0)) return std::string("expected motion.") + name + " >= 0 (m), got " + formatDouble(d);
  return {};
}

}  // namespace

std::string graspMotionProblem(const Grasp& g) {
  const GraspMotion& m = g.motion;
  if (!m.planned) return {};
  for (const std::string& p : {postureProblem("pregrasp", m.pregrasp, g.joints), postureProblem("squeeze", m.squeeze, g.joints),
                               directionProblem("approach.direction", m.approach_O), distanceProblem("approach.distance", m.approach_distance),
                               distanceProblem("approach.backoff", m.pregrasp_backoff), directionProblem("approach.close_direction", m.close_O),
                               directionProblem("retreat.direction", m.retreat_O),
                               distanceProblem("retreat.distance", m.retreat_distance)})
    if (!p.empty()) return p;
  return {};
}

void writeGraspMotionYaml(std::ostream& s, const GraspMotion& m) {
  if (!m.planned) return;
  s << "    motion:\n";
  s << "      pregrasp: " << jointsFlow(m.pregrasp) << "\n";
  s << "      squeeze: " << jointsFlow(m.squeeze) << "\n";
  s << "      approach: {direction: " << vecFlow(m.approach_O) << ", distance: " << formatDouble(m.approach_distance)
    << ", backoff: " << formatDouble(m.pregrasp_backoff) << ", close_direction: " << vecFlow(m.close_O) << "}\n";
  s << "      retreat: {direction: " << vecFlow(m.retreat_O) << ", distance: " << formatDouble(m.retreat_distance) << "}\n";
}

void readGraspMotionYaml(const YAML::Node& gn, const std::string& path, int major, GraspMotion& m) {
  const YAML::Node mn = gn["motion"];
  if (!mn) return;
  m.planned = true;
  m.pregrasp = joints(need(mn, "pregrasp", path, "motion"), path, "motion.pregrasp");
  m.squeeze = joints(need(mn, "squeeze", path, "motion"), path, "motion.squeeze");
  const YAML::Node an = need(mn, "approach", path, "motion");
  m.approach_O = vec3(need(an, "direction", path, "motion.approach"), path, "motion.approach.direction");
  m.approach_distance = number(need(an, "distance", path, "motion.approach"), path, "motion.approach.distance");
  m.pregrasp_backoff = number(need(an, "backoff", path, "motion.approach"), path, "motion.approach.backoff");
  // /3 closes along the approach
  m.close_O = major < 4 ? m.approach_O
                        : vec3(need(an, "close_direction", path, "motion.approach"), path, "motion.approach.close_direction");
  const YAML::Node rn = need(mn, "retreat", path, "motion");
  m.retreat_O = vec3(need(rn, "direction", path, "motion.retreat"), path, "motion.retreat.direction");
  m.retreat_distance = number(need(rn, "distance", path, "motion.retreat"), path, "motion.retreat.distance");
}

std::string graspMotionCsvHeader(const Joints& joints) {
  std::string s;
  for (const char* c : kMotionColumns) s += std::string(",") + c;
  for (const char* prefix : {"pregrasp_", "squeeze_"})
    for (const auto& j : joints) s += "," + csvField(prefix + j.first);
  return s;
}

std::string graspMotionCsvCells(const Grasp& g, std::size_t joint_count) {
  const GraspMotion& m = g.motion;
  if (!m.planned) return std::string(kMotionColumns.size() + 2 * joint_count, ',');  // a grasp without motion: empty cells
  std::string s;
  for (const double* v : motionNumbers(m)) s += "," + formatDouble(*v);
  for (const Joints* j : {&m.pregrasp, &m.squeeze})
    for (const auto& [name, v] : *j) s += "," + formatDouble(v);
  return s;
}

}  // namespace graspgen
