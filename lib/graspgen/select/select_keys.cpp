#include "graspgen/select/select_keys.hpp"

#include <cmath>
#include <type_traits>

#include "graspgen/io/number_format.hpp"

namespace graspgen {

const char* yawPolicyName(YawPolicy y) { return y == YawPolicy::Random ? "random" : "face_object"; }

namespace {

// `[](SelectJob& j) -> SelectKeyMember { return &j.M; }`: the row's member, once
#define GRASPGEN_SELECT_MEMBER(M) [](SelectJob& j) -> SelectKeyMember { return &j.M; }

using U = SelectKeyUnit;

// the inputs: the three files and where the object stands
std::vector<SelectKey> inputRows() {
  return {
    {"grasps", GRASPGEN_SELECT_MEMBER(grasps), 0, 0, "graspgen's YAML grasp list (its header names the hand, which must match the robot's)",
     "required", U::RequiredPath},
    {"robot", GRASPGEN_SELECT_MEMBER(robot), 0, 0,
     "the robot file (config/robots/ur5_sah.yaml: arm URDF, base and flange links, hand, mount transform, mobile base)", "required",
     U::RequiredPath},
    {"scene", GRASPGEN_SELECT_MEMBER(scene), 0, 0,
     "the scene file (config/scenes/mug_table.yaml: boxes, cylinders, spheres and meshes with poses)", "required", U::RequiredPath},
    {"object", GRASPGEN_SELECT_MEMBER(X_WO), 0, 0,
     "pose of the object frame (the grasp list's frame) in the world: `position` [x, y, z] (m, default 0) and at most one of `rpy` "
     "(rad), `rpy_deg`, `quaternion` [w, x, y, z]",
     "required"},
  };
}

// the base ring (RingSpec): mobile base poses sampled in an annulus around the object
std::vector<SelectKey> ringRows() {
  return {
    {"ring.inner_radius", GRASPGEN_SELECT_MEMBER(ring.inner_radius), 0, 100, "inner radius of the annulus around the object (m)", "required",
     U::Required},
    {"ring.outer_radius", GRASPGEN_SELECT_MEMBER(ring.outer_radius), 0, 100, "outer radius (m), more than inner_radius", "required",
     U::Required},
    {"ring.base_height", GRASPGEN_SELECT_MEMBER(ring.base_height), -100, 100, "z of the mobile base frame (m; 0: the floor)"},
    {"ring.yaw", GRASPGEN_SELECT_MEMBER(ring.yaw), 0, 0,
     "`face_object`: the base x axis towards the object (plus the jitter); `random`: a uniform yaw"},
    {"ring.yaw_jitter", GRASPGEN_SELECT_MEMBER(ring.yaw_jitter), 0, M_PI,
     "yaw: face_object: plus a uniform yaw in [-j, j] (rad); at most one of yaw_jitter and yaw_jitter_deg, neither with yaw: random"},
    {"ring.yaw_jitter_deg", GRASPGEN_SELECT_MEMBER(ring.yaw_jitter), 0, 180, "the same in degrees", nullptr, U::Degrees},
  };
}

// the search (SelectOptions) and the outputs
std::vector<SelectKey> searchRows() {
  return {
    {"base_samples", GRASPGEN_SELECT_MEMBER(base_samples), 1, 10000000, "base poses tried"},
    {"max_grasps", GRASPGEN_SELECT_MEMBER(max_grasps), 0, 100000000, "grasps tried per base, best first (0 = all)"},
    {"seed", GRASPGEN_SELECT_MEMBER(seed), 0, double(1LL << 62), "seed of the base sampling"},
    {"solutions", GRASPGEN_SELECT_MEMBER(solutions), 1, 1000000, "solutions returned"},
    {"solutions_per_base", GRASPGEN_SELECT_MEMBER(solutions_per_base), 1, 1000000, "at most this many solutions from one base pose"},
    {"threads", GRASPGEN_SELECT_MEMBER(threads), 0, 1024, "worker threads (0 = every core); the result does not depend on it"},
    {"clearance", GRASPGEN_SELECT_MEMBER(clearance), 0.0, 1.0,
     "a collision-free configuration is kept only when its exact clearance is at least this (m; see below)"},
    {"approach_step", GRASPGEN_SELECT_MEMBER(approach_step), 0.0, 1.0,
     "grasps with a motion (list /3): the hand and the arm are checked along the stand-off, the approach and the close every "
     "this many metres (0: the way in is not checked)"},
    {"approach_joint_step", GRASPGEN_SELECT_MEMBER(approach_joint_step), 1e-4, 3.2,
     "on the way in, no arm joint may move more than this (rad or m) from one step to the next"},
    {"output.dir", GRASPGEN_SELECT_MEMBER(out_dir), 0, 0, "where to write", "the selection file's folder", U::Path},
    {"output.name", GRASPGEN_SELECT_MEMBER(out_name), 0, 0, "file stem: NAME.yaml, NAME.csv, NAME.summary.json, NAME.scene.ply"},
  };
}

#undef GRASPGEN_SELECT_MEMBER

std::string poseText(const Pose& X) {
  const Vec3 p = X.translation();
  return "position [" + formatDouble(p.x()) + ", " + formatDouble(p.y()) + ", " + formatDouble(p.z()) + "]";
}

}  // namespace

const std::vector<SelectKey>& selectKeys() {
  static const std::vector<SelectKey> keys = [] {
    std::vector<SelectKey> all = inputRows(), ring = ringRows(), search = searchRows();
    all.insert(all.end(), ring.begin(), ring.end());
    all.insert(all.end(), search.begin(), search.end());
    return all;
  }();
  return keys;
}

std::string selectKeyText(const SelectKey& k, const SelectJob& job) {
  return std::visit(
      [&](auto* v) -> std::string {
        using T = std::remove_pointer_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>)
          // degrees back from radians, without the last-bit noise
          return formatDouble(k.unit == SelectKeyUnit::Degrees ? std::round(*v * 180 / M_PI * 1e9) / 1e9 : *v);
        else if constexpr (std::is_same_v<T, std::string>)
          return *v;
        else if constexpr (std::is_same_v<T, YawPolicy>)
          return yawPolicyName(*v);
        else if constexpr (std::is_same_v<T, Pose>)
          return poseText(*v);
        else
          return std::to_string(*v);
      },
      k.member(const_cast<SelectJob&>(job)));  // the rows give write access; this only reads
}

std::string selectKeyTable() {
  const SelectJob defaults;
  std::string t = "| key | meaning | default |\n| --- | --- | --- |\n";
  for (const SelectKey& k : selectKeys())
    t += "| " + std::string(k.key) + " | " + k.doc + " | " + (k.default_doc ? k.default_doc : selectKeyText(k, defaults)) + " |\n";
  return t;
}

}  // namespace graspgen
