#include "graspgen/select/select_job.hpp"

#include <cmath>
#include <filesystem>

#include "graspgen/core/error.hpp"
#include "graspgen/io/output_name.hpp"
#include "graspgen/io/yaml_reader.hpp"
#include "graspgen/select/yaml_fields.hpp"

namespace graspgen {

SelectJob readSelectJob(const std::string& path) {
  YamlMap top = YamlMap::load(path);
  SelectJob job;
  job.path = path;
  job.grasps = readPath(top, "grasps");
  job.robot = readPath(top, "robot");
  job.scene = readPath(top, "scene");
  {
    if (!top.has("object")) throw Error(path, top.where(), "missing key 'object'", "give the object pose: object: {position: [x, y, z]}");
    YamlMap o = top.map("object");
    job.X_WO = readPose(o);
    o.rejectUnknown();
  }
  {
    YamlMap r = top.map("ring");
    if (!top.has("ring")) throw Error(path, top.where(), "missing key 'ring'", "add ring: {inner_radius, outer_radius}");
    job.ring.inner_radius = r.requiredNumber("inner_radius", 0, 100);
    job.ring.outer_radius = r.requiredNumber("outer_radius", 0, 100);
    if (!(job.ring.outer_radius > job.ring.inner_radius))
      throw Error(path, r.where("outer_radius"), "expected outer_radius > inner_radius", "widen the ring");
    job.ring.base_height = r.number("base_height", job.ring.base_height, -100, 100);
    const std::string yaw = r.text("yaw", job.ring.yaw == YawPolicy::Random ? "random" : "face_object");
    if (yaw == "face_object")
      job.ring.yaw = YawPolicy::FaceObject;
    else if (yaw == "random")
      job.ring.yaw = YawPolicy::Random;
    else
      throw Error(path, r.where("yaw"), "expected yaw: face_object or random, got '" + yaw + "'", "write face_object or random");
    if (r.has("yaw_jitter") && r.has("yaw_jitter_deg"))
      throw Error(path, r.where("yaw_jitter"), "expected one of yaw_jitter, yaw_jitter_deg, got both", "keep one");
    job.ring.yaw_jitter = r.has("yaw_jitter_deg") ? r.number("yaw_jitter_deg", job.ring.yaw_jitter * 180 / M_PI, 0, 180) * M_PI / 180
                                                  : r.number("yaw_jitter", job.ring.yaw_jitter, 0, M_PI);
    if (job.ring.yaw == YawPolicy::Random && job.ring.yaw_jitter > 0)
      throw Error(path, r.where(r.has("yaw_jitter") ? "yaw_jitter" : "yaw_jitter_deg"),
                  "expected no yaw jitter with yaw: random (the yaw is uniform already)", "remove it");
    r.rejectUnknown();
  }
  job.base_samples = int(top.integer("base_samples", job.base_samples, 1, 10000000));
  job.max_grasps = int(top.integer("max_grasps", job.max_grasps, 0, 100000000));
  job.seed = std::uint64_t(top.integer("seed", static_cast<long long>(job.seed), 0, (1LL << 62)));
  job.solutions = int(top.integer("solutions", job.solutions, 1, 1000000));
  job.solutions_per_base = int(top.integer("solutions_per_base", job.solutions_per_base, 1, 1000000));
  job.threads = int(top.integer("threads", job.threads, 0, 1024));
  job.clearance = top.number("clearance", job.clearance, 0.0, 1.0);
  {
    YamlMap o = top.map("output");
    job.out_dir = o.has("dir") ? readPath(o, "dir") : std::filesystem::path(path).parent_path().string();
    job.out_name = o.text("name", job.out_name);
    checkOutputName(job.out_name, path, o.where("name"));
    o.rejectUnknown();
  }
  top.rejectUnknown();
  return job;
}

}  // namespace graspgen
