#include "graspgen/select/select_job.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <type_traits>

#include "graspgen/core/error.hpp"
#include "graspgen/io/output_name.hpp"
#include "graspgen/io/yaml_reader.hpp"
#include "graspgen/select/select_keys.hpp"
#include "graspgen/select/yaml_fields.hpp"

namespace graspgen {
namespace {

using U = SelectKeyUnit;

double readNumber(YamlMap& m, const std::string& key, const SelectKey& k, double fallback) {
  if (k.unit == U::Required) return m.requiredNumber(key, k.lo, k.hi);
  if (k.unit == U::Degrees) return m.has(key) ? m.number(key, 0, k.lo, k.hi) * M_PI / 180 : fallback;
  return m.number(key, fallback, k.lo, k.hi);
}

std::string readText(YamlMap& m, const std::string& key, const SelectKey& k, const SelectJob& j, const std::string& fallback) {
  if (k.unit == U::RequiredPath) return readPath(m, key);
  if (k.unit == U::Path && m.has(key)) return readPath(m, key);
  if (k.unit == U::Path) {
    // a bare file name ("sel.yaml") has no parent: its folder is the working one
    const std::string folder = std::filesystem::path(j.path).parent_path().string();
    return folder.empty() ? "." : folder;
  }
  return m.text(key, fallback);
}

YawPolicy readYaw(YamlMap& m, const std::string& key, YawPolicy fallback) {
  const std::string yaw = m.text(key, yawPolicyName(fallback));
  for (YawPolicy y : {YawPolicy::FaceObject, YawPolicy::Random})
    if (yaw == yawPolicyName(y)) return y;
  throw Error(m.file(), m.where(key), "expected " + key + ": face_object or random, got '" + yaw + "'", "write face_object or random");
}

Pose readRequiredPose(YamlMap& m, const std::string& key) {
  if (!m.has(key))
    throw Error(m.file(), m.where(), "missing key '" + key + "'", "give the object pose: " + key + ": {position: [x, y, z]}");
  YamlMap o = m.map(key);
  const Pose X = readPose(o);
  o.rejectUnknown();
  return X;
}

// reads the key of row k from m (its value stays the default when absent)
void readKey(YamlMap& m, const std::string& key, const SelectKey& k, SelectJob& j) {
  std::visit(
      [&](auto* v) {
        using T = std::remove_pointer_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>)
          *v = readNumber(m, key, k, *v);
        else if constexpr (std::is_same_v<T, std::string>)
          *v = readText(m, key, k, j, *v);
        else if constexpr (std::is_same_v<T, YawPolicy>)
          *v = readYaw(m, key, *v);
        else if constexpr (std::is_same_v<T, Pose>)
          *v = readRequiredPose(m, key);
        else
          *v = T(m.integer(key, (long long)*v, (long long)k.lo, (long long)k.hi));
      },
      k.member(j));
}

// the map of a section ("ring", "output"); one that holds a required key must be given
YamlMap openSection(YamlMap& top, const std::string& section) {
  YamlMap s = top.map(section);
  if (top.has(section)) return s;
  std::string required;
  for (const SelectKey& k : selectKeys())
    if (k.unit == U::Required && std::string(k.key).rfind(section + ".", 0) == 0)
      required += (required.empty() ? "" : ", ") + std::string(k.key).substr(section.size() + 1);
  if (!required.empty()) throw Error(top.file(), top.where(), "missing key '" + section + "'", "add " + section + ": {" + required + "}");
  return s;
}

// the checks across keys: the ring's radii and yaw jitter, the output name
void checkSelectJob(YamlMap& r, YamlMap& o, const SelectJob& j) {
  if (!(j.ring.outer_radius > j.ring.inner_radius))
    throw Error(j.path, r.where("outer_radius"), "expected outer_radius > inner_radius", "widen the ring");
  if (r.has("yaw_jitter") && r.has("yaw_jitter_deg"))
    throw Error(j.path, r.where("yaw_jitter"), "expected one of yaw_jitter, yaw_jitter_deg, got both", "keep one");
  if (j.ring.yaw == YawPolicy::Random && j.ring.yaw_jitter > 0)
    throw Error(j.path, r.where(r.has("yaw_jitter") ? "yaw_jitter" : "yaw_jitter_deg"),
                "expected no yaw jitter with yaw: random (the yaw is uniform already)", "remove it");
  checkOutputName(j.out_name, j.path, o.where("name"));
}

SelectJob readSelectMap(YamlMap top, const std::string& path) {
  SelectJob job;
  job.path = path;
  std::map<std::string, YamlMap> sections;  // "ring", "output": opened at their first key
  for (const SelectKey& k : selectKeys()) {
    const std::string key = k.key;
    const std::size_t dot = key.find('.');  // npos: a top-level key (npos + 1 == 0: the whole key)
    const std::string section = dot == std::string::npos ? "" : key.substr(0, dot);
    if (!section.empty() && !sections.count(section)) sections.emplace(section, openSection(top, section));
    readKey(section.empty() ? top : sections.at(section), key.substr(dot + 1), k, job);
  }
  checkSelectJob(sections.at("ring"), sections.at("output"), job);
  for (const auto& [name, section] : sections) section.rejectUnknown();
  top.rejectUnknown();
  return job;
}

}  // namespace

SelectJob readSelectJob(const std::string& path) { return readSelectMap(YamlMap::load(path), path); }

SelectJob readSelectJobText(const std::string& text, const std::string& path) { return readSelectMap(YamlMap::parse(text, path), path); }

}  // namespace graspgen
