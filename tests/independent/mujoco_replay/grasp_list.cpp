#include "grasp_list.hpp"

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace replay {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file; give an existing grasp list (.yaml)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// FNV-1a 64 of the bytes before the closing "check:" line, compared with the line's digest
void checkSeal(const std::string& path, const std::string& text, std::size_t grasp_count) {
  std::size_t end = text.size();
  while (end > 0 && text[end - 1] == '\n') --end;
  const std::size_t start = text.rfind('\n', end == 0 ? 0 : end - 1);
  const std::size_t line_at = start == std::string::npos ? 0 : start + 1;
  const std::string last = text.substr(line_at, end - line_at);
  unsigned long long count = 0;
  char digest[17] = {0};
  if (std::sscanf(last.c_str(), "check: {grasps: %llu, digest: \"%16[0-9a-f]\"}", &count, digest) != 2)
    throw InputError(path + ": the last line is not the seal `check: {grasps: N, digest: \"...\"}`: the list "
                     "is cut short; regenerate it (or pass --unsealed for a list edited on purpose)");
  std::uint64_t h = 14695981039346656037ULL;
  for (std::size_t i = 0; i < line_at; ++i) {
    h ^= static_cast<unsigned char>(text[i]);
    h *= 1099511628211ULL;
  }
  char mine[17];
  std::snprintf(mine, sizeof mine, "%016" PRIx64, h);
  if (count != grasp_count || std::string(mine) != digest)
    throw InputError(path + ": the seal does not match the content (edited or cut short); regenerate the "
                     "list or pass --unsealed");
}

Vec3 vec3(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsSequence() || n.size() != 3) throw InputError(where + ": expected [x, y, z]");
  return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
}

JointValues jointMap(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsMap()) throw InputError(where + ": expected a map {JOINT: value, ...}");
  JointValues out;
  for (const auto& kv : n) out.emplace_back(kv.first.as<std::string>(), kv.second.as<double>());
  return out;
}

void readContacts(const YAML::Node& list, std::vector<ListContact>& out, const std::string& where) {
  if (!list) return;
  for (const auto& f : list) {
    const std::string status = f["status"].as<std::string>("");
    if (status == "rest" || !f["position"]) continue;  // filtered contacts touch too
    ListContact c;
    c.finger = f["finger"].as<std::string>("");
    c.link = f["link"].as<std::string>("");
    c.p = vec3(f["position"], where + " finger " + c.finger + " position");
    c.n = vec3(f["normal"], where + " finger " + c.finger + " normal");
    out.push_back(c);
  }
}

ListMotion readMotion(const YAML::Node& m, const std::string& where) {
  ListMotion out;
  if (!m) return out;
  out.present = true;
  out.pregrasp = jointMap(m["pregrasp"], where + " motion.pregrasp");
  out.squeeze = jointMap(m["squeeze"], where + " motion.squeeze");
  const YAML::Node a = m["approach"];
  if (!a || !a.IsMap()) throw InputError(where + " motion.approach: expected {direction, distance, backoff}");
  out.approach = vec3(a["direction"], where + " motion.approach.direction");
  if (out.approach.norm() < 1e-9) throw InputError(where + " motion.approach.direction: a zero vector");
  out.approach.normalize();
  out.distance = a["distance"].as<double>(0.0);
  out.backoff = a["backoff"].as<double>(0.0);
  out.close = out.approach;
  if (a["close_direction"]) {
    out.close = vec3(a["close_direction"], where + " motion.approach.close_direction");
    if (out.close.norm() < 1e-9) throw InputError(where + " motion.approach.close_direction: a zero vector");
    out.close.normalize();
  }
  return out;
}

ListGrasp readGrasp(const YAML::Node& g, const std::string& where) {
  ListGrasp out;
  out.rank = g["rank"].as<int>(0);
  out.palm_position = vec3(g["palm_position"], where + " palm_position");
  const YAML::Node q = g["palm_quaternion_wxyz"];
  if (!q || !q.IsSequence() || q.size() != 4) throw InputError(where + " palm_quaternion_wxyz: expected [w, x, y, z]");
  out.palm_rotation = Quat(q[0].as<double>(), q[1].as<double>(), q[2].as<double>(), q[3].as<double>());
  if (std::abs(out.palm_rotation.norm() - 1.0) > 1e-6) throw InputError(where + " palm_quaternion_wxyz: not a unit quaternion");
  out.palm_rotation.normalize();
  out.joints = jointMap(g["joints"], where + " joints");
  readContacts(g["fingers"], out.contacts, where);
  readContacts(g["link_contacts"], out.contacts, where);
  out.motion = readMotion(g["motion"], where);
  return out;
}

}  // namespace

GraspListFile readGraspList(const std::string& path, bool unsealed) {
  const std::string text = readFile(path);
  GraspListFile out;
  out.path = path;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": not YAML (" + e.what() + ")");
  }
  const std::string format = root["format"].as<std::string>("");
  const std::string prefix = "graspgen-grasp-list/";
  const int major = format.rfind(prefix, 0) == 0 ? std::atoi(format.c_str() + prefix.size()) : 0;
  if (major < 2 || major > 4)
    throw InputError(path + ": format \"" + format + "\" is not a graspgen grasp list of major 2 to 4");
  try {
    const YAML::Node h = root["header"];
    out.hand_yaml = h["hand"]["yaml"].as<std::string>("");
    out.hand_urdf = h["hand"]["urdf"].as<std::string>("");
    out.object_mesh = h["object"]["mesh"].as<std::string>("");
    out.object_scale = h["object"]["scale"].as<double>(1.0);
    const YAML::Node grasps = root["grasps"];
    if (!grasps || !grasps.IsSequence()) throw InputError(path + ": no `grasps:` sequence");
    for (std::size_t i = 0; i < grasps.size(); ++i)
      out.grasps.push_back(readGrasp(grasps[i], path + ": grasp " + std::to_string(i + 1)));
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": a value of the wrong type (" + e.what() + ")");
  }
  if (!unsealed) checkSeal(path, text, out.grasps.size());
  return out;
}

HandYaml readHandYaml(const std::string& path) {
  HandYaml out;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": cannot read the hand.yaml (" + e.what() + "); pass --hand-yaml");
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  out.palm_link = root["palm_link"].as<std::string>("");
  for (const auto& f : root["fingers"])
    out.finger_tips.emplace_back(f["name"].as<std::string>(""), f["tip_link"].as<std::string>(""));
  for (const auto& p : root["package_paths"]) out.package_paths.push_back((dir / p.as<std::string>()).string());
  return out;
}

}  // namespace replay
