#include "graspgen/select/yaml_fields.hpp"

#include <cmath>
#include <filesystem>

#include "graspgen/core/error.hpp"

namespace graspgen {

std::vector<double> readNumbers(YamlMap& m, const std::string& key, std::size_t n, double lo, double hi) {
  if (!m.has(key)) throw Error(m.file(), m.where(), "missing key '" + key + "'", "add '" + key + ": [" + std::to_string(n) + " numbers]'");
  if (!m.node()[key].IsSequence())
    throw Error(m.file(), m.where(key), "expected a list of " + std::to_string(n) + " numbers", "write [a, b, ...]");
  const std::vector<std::string> items = m.textList(key, {});
  if (items.size() != n)
    throw Error(m.file(), m.where(key), "expected " + std::to_string(n) + " numbers, got " + std::to_string(items.size()),
                "write a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const std::string& s : items) {
    double v = 0;
    std::size_t used = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() || !std::isfinite(v))
      throw Error(m.file(), m.where(key), "expected a number, got '" + s + "'", "write numbers only");
    if (v < lo || v > hi)
      throw Error(m.file(), m.where(key), "expected numbers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + s,
                  "choose values in that range");
    out.push_back(v);
  }
  return out;
}

Vec3 readVec3(YamlMap& m, const std::string& key, double lo, double hi) {
  const auto v = readNumbers(m, key, 3, lo, hi);
  return {v[0], v[1], v[2]};
}

Pose readPose(YamlMap& m) {
  Pose X = Pose::Identity();
  if (m.has("position")) X.translation() = readVec3(m, "position");
  const int n = int(m.has("rpy")) + int(m.has("rpy_deg")) + int(m.has("quaternion"));
  if (n > 1)
    throw Error(m.file(), m.where("quaternion"), "expected one of rpy, rpy_deg, quaternion, got several",
                "keep one orientation key");
  if (m.has("rpy") || m.has("rpy_deg")) {
    const bool deg = m.has("rpy_deg");
    Vec3 r = readVec3(m, deg ? "rpy_deg" : "rpy", deg ? -720 : -4 * M_PI, deg ? 720 : 4 * M_PI);
    if (deg) r *= M_PI / 180.0;
    // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)
    X.linear() = (Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(r.x(), Vec3::UnitX())).toRotationMatrix();
  } else if (m.has("quaternion")) {
    const auto q = readNumbers(m, "quaternion", 4, -1e3, 1e3);
    Quat Q(q[0], q[1], q[2], q[3]);
    if (std::abs(Q.norm() - 1.0) > 1e-3)
      throw Error(m.file(), m.where("quaternion"), "expected a unit quaternion [w, x, y, z], got norm " + std::to_string(Q.norm()),
                  "normalise the quaternion");
    X.linear() = Q.normalized().toRotationMatrix();
  }
  return X;
}

std::string readPath(YamlMap& m, const std::string& key) {
  const std::string p = m.requiredText(key);
  std::filesystem::path path(p);
  if (path.is_relative()) path = std::filesystem::path(m.file()).parent_path() / path;
  return path.lexically_normal().string();
}

}  // namespace graspgen
