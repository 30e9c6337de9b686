#include "graspgen/job/job_file.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/io/yaml_reader.hpp"

namespace graspgen {
namespace {

namespace fs = std::filesystem;

std::string resolve(const std::string& job_path, const std::string& p) {
  if (p.empty()) return p;
  fs::path q(p);
  if (q.is_relative()) q = fs::absolute(job_path).parent_path() / q;
  return q.lexically_normal().string();
}

std::string defaultCacheDir() {
  if (const char* x = std::getenv("GRASPGEN_CACHE")) return x;
  if (const char* x = std::getenv("XDG_CACHE_HOME")) return std::string(x) + "/graspgen";
  if (const char* h = std::getenv("HOME")) return std::string(h) + "/.cache/graspgen";
  return {};
}

double degrees(YamlMap& m, const std::string& key, double fallback_rad, double lo, double hi) {
  return m.number(key, fallback_rad * 180.0 / M_PI, lo, hi) * M_PI / 180.0;
}

}  // namespace

static Job readJobMap(YamlMap m, const std::string& path);

Job readJob(const std::string& path) { return readJobMap(YamlMap::load(path), path); }

Job readJobText(const std::string& text, const std::string& path) { return readJobMap(YamlMap::parse(text, path), path); }

static Job readJobMap(YamlMap m, const std::string& path) {
  Job j;
  j.path = path;
  j.hand_yaml = resolve(path, m.requiredText("hand"));
  j.object = resolve(path, m.requiredText("object"));
  j.object_scale = m.number("object_scale", j.object_scale, 0.0, 1e6);
  if (m.has("object_scale") && !(j.object_scale > 0))  // 0 is not "the descriptor's scale"
    throw Error(path, m.where("object_scale"), "expected a scale > 0, got " + formatDouble(j.object_scale), "write e.g. object_scale: 0.001, or leave the key out");
  j.object_target_size = m.number("object_target_size", j.object_target_size, 0.0, 100.0);
  if (j.object_scale > 0 && j.object_target_size > 0)
    throw Error(path, m.where("object_target_size"), "both object_scale and object_target_size are given", "keep one of them");
  j.frames = m.choice("frames", j.frames, {"surface", "grid"});
  j.positions = m.integer("positions", j.positions, 1, kMaxPositions);
  j.orientations = m.integer("orientations", j.orientations, 1, kMaxOrientations);
  if (double(j.positions) * double(j.orientations) > double(kMaxFrames))
    throw Error(path, m.where("orientations"), "expected positions x orientations of at most " + std::to_string(kMaxFrames) + " frames, got " +
                                                   std::to_string(j.positions) + " x " + std::to_string(j.orientations) + " = " +
                                                   formatDouble(double(j.positions) * double(j.orientations)),
                "ask for fewer positions or orientations (docs/robustness.md, 'Input limits')");
  j.surface_points = m.integer("surface_points", j.surface_points, 1, kMaxPositions);
  j.rolls = int(m.integer("rolls", j.rolls, 1, 3600));
  j.standoffs = m.numberList("standoffs", j.standoffs, -0.5, 0.5);
  if (double(j.surface_points) * j.rolls * double(j.standoffs.size()) > double(kMaxFrames))
    throw Error(path, m.where("surface_points"), "expected surface_points x rolls x standoffs of at most " + std::to_string(kMaxFrames) + " frames",
                "ask for fewer surface points or rolls (docs/robustness.md, 'Input limits')");
  for (const char* k : {"positions", "orientations"})
    if (j.frames == "surface" && m.has(k))
      throw Error(path, m.where(k), std::string("'") + k + "' sets the grid, but frames is 'surface'",
                  "add 'frames: grid', or set surface_points and rolls instead");
  j.thumb_candidates = int(m.integer("thumb_candidates", j.thumb_candidates, 0, 1000000));
  j.finger_candidates = int(m.integer("finger_candidates", j.finger_candidates, 0, 1000000));
  for (const char* k : {"surface_points", "rolls", "standoffs", "thumb_candidates", "finger_candidates"})
    if (j.frames == "grid" && m.has(k))
      throw Error(path, m.where(k), std::string("'") + k + "' sets surface frames, but frames is 'grid'",
                  "remove it, or write 'frames: surface'");
  j.contacts = m.choice("contacts", j.contacts, {"fingertips", "links", "pads"});
  j.k_max = int(m.integer("k_max", j.k_max, 1, 10000));
  j.r_min = m.number("r_min", j.r_min, 1e-5, 1.0);
  j.sample_step = m.number("sample_step", j.sample_step, 0.0, 1.0);
  if (m.has("sample_step") && j.sample_step < 1e-4)
    throw Error(path, m.where("sample_step"), "expected a sample step of at least 0.1 mm", "use e.g. 0.0065 (half the fingertip radius)");
  j.force_ellipsoid_angle = degrees(m, "force_ellipsoid_angle_deg", j.force_ellipsoid_angle, 0.0, 180.0);
  j.sharp_edge_angle = degrees(m, "sharp_edge_angle_deg", j.sharp_edge_angle, 0.0, 180.0);
  j.sharp_edge_distance = m.number("sharp_edge_distance", j.sharp_edge_distance, -1.0, 1.0);
  j.use_hierarchy = m.boolean("use_hierarchy", j.use_hierarchy);
  // contacts: pads: a gripper's grasp is its two pads; the torsional friction stays derived (< 0)
  // unless given
  const StabilityKeys stability = readStabilityKeys(
      m, StabilityKeys{j.friction, j.cone_edges, j.contacts == "pads" ? kPadMinContacts : j.min_contacts, j.torsional_friction});
  j.friction = stability.friction;
  j.cone_edges = stability.cone_edges;
  j.min_contacts = stability.min_contacts;
  j.torsional_friction = stability.torsional_friction;
  j.max_grasps = m.integer("max_grasps", j.max_grasps, 0, 1000000000);
  j.remove_duplicates = m.boolean("remove_duplicates", j.remove_duplicates);
  j.duplicate_tolerance = m.number("duplicate_tolerance", j.duplicate_tolerance, 0.0, 1.0);
  j.duplicate_angle = degrees(m, "duplicate_angle_deg", j.duplicate_angle, 0.0, 180.0);
  j.thin_to = m.integer("thin_to", j.thin_to, 0, 1000000000);
  j.thin_length = m.number("thin_length", j.thin_length, 0.0, 10.0);
  j.ranking = m.text("ranking", j.ranking);
  if (j.ranking != "paper" && j.ranking != "robust")
    throw Error(path, m.where("ranking"), "unknown ranking '" + j.ranking + "'", "use paper or robust");
  j.min_epsilon = m.number("min_epsilon", j.min_epsilon, 0.0, 1.0);
  YamlMap shake = m.map("shake");
  j.shake = shake.boolean("enabled", j.shake);
  j.shake_mass = shake.number("mass", j.shake_mass, 1e-4, 1000.0);
  j.shake_max_torque = shake.number("max_torque", j.shake_max_torque, 1e-4, 100.0);
  j.shake_squeeze_force = shake.number("squeeze_force", j.shake_squeeze_force, 0.0, 1000.0);
  j.shake_keep = shake.boolean("keep", j.shake_keep);
  j.shake_candidates = int(shake.integer("candidates", j.shake_candidates, 0, 1000000));
  j.shake_max_drift_mm = shake.number("max_drift_mm", j.shake_max_drift_mm, 0.1, 1000.0);
  j.shake_max_drift_deg = shake.number("max_drift_deg", j.shake_max_drift_deg, 0.1, 180.0);
  shake.rejectUnknown();
  j.seed = std::uint64_t(m.integer("seed", static_cast<long long>(j.seed), 0, (1LL << 62)));
  j.threads = int(m.integer("threads", j.threads, 0, 1024));
  YamlMap out = m.map("output");
  j.out_dir = resolve(path, out.text("dir", "out"));
  j.name = out.text("name", fs::path(path).stem().string());
  checkOutputName(j.name, path, out.where("name"));
  std::vector<std::string> default_formats;
  if (j.write_csv) default_formats.push_back("csv");
  if (j.write_yaml) default_formats.push_back("yaml");
  const auto formats = out.textList("formats", default_formats);
  j.write_csv = j.write_yaml = false;
  for (const auto& f : formats) {
    if (f == "csv") j.write_csv = true;
    else if (f == "yaml") j.write_yaml = true;
    else throw Error(path, out.where("formats"), "unknown format '" + f + "'", "use csv and/or yaml");
  }
  j.scene_exports = int(out.integer("scenes", j.scene_exports, 0, 1000));
  out.rejectUnknown();
  j.cache_dir = m.has("cache_dir") ? resolve(path, m.text("cache_dir", "")) : defaultCacheDir();
  m.rejectUnknown();

  // the parameters that shape the list, as the header records them
  auto P = [&](const std::string& k, const std::string& v) { j.parameters.emplace_back(k, v); };
  // degrees back from radians, without the last-bit noise (60, not 59.99999999999999)
  auto degrees = [](double rad) { return formatDouble(std::round(rad * 180 / M_PI * 1e9) / 1e9); };
  P("frames", j.frames);
  if (j.frames == "grid") {
    P("positions", std::to_string(j.positions));
    P("orientations", std::to_string(j.orientations));
  } else {
    P("surface_points", std::to_string(j.surface_points));
    P("rolls", std::to_string(j.rolls));
    std::string so;
    for (double v : j.standoffs) so += (so.empty() ? "[" : ", ") + formatDouble(v);
    P("standoffs", so + "]");
  }
  P("contacts", j.contacts);
  if (j.frames == "surface" && j.contacts == "fingertips") {
    P("thumb_candidates", std::to_string(j.thumb_candidates));
    P("finger_candidates", std::to_string(j.finger_candidates));
  }
  P("k_max", std::to_string(j.k_max));
  P("r_min", formatDouble(j.r_min));
  P("sample_step", formatDouble(j.sample_step));
  P("force_ellipsoid_angle_deg", degrees(j.force_ellipsoid_angle));
  P("sharp_edge_angle_deg", degrees(j.sharp_edge_angle));
  P("sharp_edge_distance", formatDouble(j.sharp_edge_distance));
  P("use_hierarchy", j.use_hierarchy ? "true" : "false");
  P("friction", formatDouble(j.friction));
  P("cone_edges", std::to_string(j.cone_edges));
  P("min_contacts", std::to_string(j.min_contacts));
  // only where it can matter, so that the lists of point contacts keep their header
  if (j.contacts == "pads" || j.torsional_friction >= 0) P("torsional_friction", formatDouble(j.torsional_friction));
  P("max_grasps", std::to_string(j.max_grasps));
  P("remove_duplicates", j.remove_duplicates ? "true" : "false");
  P("duplicate_tolerance", formatDouble(j.duplicate_tolerance));
  P("duplicate_angle_deg", degrees(j.duplicate_angle));
  P("thin_to", std::to_string(j.thin_to));
  P("thin_length", formatDouble(j.thin_length));
  P("ranking", j.ranking);
  P("min_epsilon", formatDouble(j.min_epsilon));
  return j;
}

}  // namespace graspgen
