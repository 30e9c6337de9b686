#include "graspgen/io/export_moveit.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "graspgen/core/error.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/io/text_quote.hpp"

namespace graspgen {
namespace {

using Joints = std::vector<std::pair<std::string, double>>;

std::string num(double v) { return formatDouble(v); }

// builtin_interfaces/Duration of t seconds
std::string duration(double t) {
  const double sec = std::floor(t);
  return "{sec: " + std::to_string(static_cast<long long>(sec)) + ", nanosec: " + std::to_string(static_cast<long long>(std::llround((t - sec) * 1e9))) + "}";
}

std::string header(const std::string& frame) { return "{stamp: {sec: 0, nanosec: 0}, frame_id: " + yamlQuoted(frame) + "}"; }

// trajectory_msgs/JointTrajectory of the postures, point k at (k + 1) x seconds
void trajectory(std::ostream& s, const char* key, const std::vector<const Joints*>& postures, double seconds) {
  s << "  " << key << ":\n";
  s << "    header: " << header("") << "\n";  // joint space: no frame
  s << "    joint_names: [";
  for (std::size_t i = 0; i < postures[0]->size(); ++i) s << (i ? ", " : "") << yamlQuoted((*postures[0])[i].first);
  s << "]\n    points:\n";
  for (std::size_t k = 0; k < postures.size(); ++k) {
    s << "      - positions: [";
    for (std::size_t i = 0; i < postures[k]->size(); ++i) s << (i ? ", " : "") << num((*postures[k])[i].second);
    s << "]\n        velocities: []\n        accelerations: []\n        effort: []\n";
    s << "        time_from_start: " << duration(seconds * double(k + 1)) << "\n";
  }
}

// moveit_msgs/GripperTranslation along d (object frame) for `distance` m
void translation(std::ostream& s, const char* key, const Vec3& d, double distance, const MoveitExportOptions& o) {
  s << "  " << key << ":\n";
  s << "    direction: {header: " << header(o.frame_id) << ", vector: {x: " << num(d.x()) << ", y: " << num(d.y()) << ", z: " << num(d.z())
    << "}}\n";
  s << "    desired_distance: " << num(distance) << "\n";
  s << "    min_distance: " << num(o.min_fraction * distance) << "\n";
}

// the header's squeeze_force (N) when the job gave one: MoveIt's max_contact_force (0: disabled)
double maxContactForce(const GraspListHeader& h) {
  for (const auto& [k, v] : h.parameters)
    if (k == "squeeze_force") {
      char* end = nullptr;
      const double f = std::strtod(v.c_str(), &end);
      if (end != v.c_str() && *end == '\0' && std::isfinite(f) && f > 0) return f;
    }
  return 0.0;
}

void grasp(std::ostream& s, const Grasp& g, double quality_force, const MoveitExportOptions& o) {
  const GraspMotion& m = g.motion;
  const Quat q(g.X_OP.rotation());
  const Vec3 t = g.X_OP.translation();
  s << "- id: " << yamlQuoted("grasp_" + std::to_string(g.rank)) << "\n";
  trajectory(s, "pre_grasp_posture", {&m.pregrasp}, o.posture_seconds);
  // close to the contact posture, then squeeze: two stages, as DexGraspBench replays them
  trajectory(s, "grasp_posture", {&g.joints, &m.squeeze}, o.posture_seconds);
  s << "  grasp_pose:\n    header: " << header(o.frame_id) << "\n";
  s << "    pose:\n      position: {x: " << num(t.x()) << ", y: " << num(t.y()) << ", z: " << num(t.z()) << "}\n";
  s << "      orientation: {x: " << num(q.x()) << ", y: " << num(q.y()) << ", z: " << num(q.z()) << ", w: " << num(q.w()) << "}\n";
  s << "  grasp_quality: " << num(g.epsilon) << "\n";
  // MoveIt's approach is one straight line that ends at the grasp pose in the pre-grasp posture:
  // ours and the close's backoff when the close goes on along it; for a lifted pre-grasp (the close
  // along the hand's axis, the approach from the side) the close's stretch only: MoveIt plans the
  // way to its start, the sideways approach (exports.md)
  const bool lifted = (m.close_O - m.approach_O).norm() > 1e-9;
  const Vec3 a = lifted ? m.close_O : m.approach_O;
  const double d = lifted ? m.pregrasp_backoff : m.approach_distance + m.pregrasp_backoff;
  translation(s, "pre_grasp_approach", a, d, o);
  translation(s, "post_grasp_retreat", m.retreat_O, m.retreat_distance, o);
  // releasing at the grasp pose: back out the way in (the swept, free path) with the hand open
  translation(s, "post_place_retreat", -a, d, o);
  s << "  max_contact_force: " << num(quality_force) << "\n";
  s << "  allowed_touch_objects: [" << yamlQuoted(o.frame_id) << "]\n";
}

}  // namespace

std::string moveitGraspsYaml(const GraspList& list, const std::string& path, const MoveitExportOptions& o) {
  if (o.frame_id.empty()) throw Error(path, "--frame-id", "expected the object's frame id, got an empty one", "give e.g. --frame-id object");
  if (!(o.posture_seconds > 0 && o.posture_seconds < 1e6))
    throw Error(path, "--posture-seconds", "expected a time > 0 s, got " + num(o.posture_seconds), "give e.g. --posture-seconds 1");
  if (!(o.min_fraction >= 0 && o.min_fraction <= 1))
    throw Error(path, "--min-fraction", "expected a fraction in [0, 1], got " + num(o.min_fraction), "give e.g. --min-fraction 1");
  for (const Grasp& g : list.grasps)
    if (!g.motion.planned)
      throw Error(path, "grasp " + std::to_string(g.rank), "the grasp has no motion (pre-grasp, approach, squeeze, retreat): a MoveIt grasp needs one",
                  "regenerate the list with the planner's motions (run its job again with this graspgen)");
  std::ostringstream s;
  s << "# moveit_msgs/Grasp[] written by graspgen export from " << yamlQuoted(path) << " (hand " << yamlQuoted(list.header.hand_name)
    << "); best first\n";
  if (list.grasps.empty()) s << "[]\n";
  const double force = maxContactForce(list.header);
  for (const Grasp& g : list.grasps) grasp(s, g, force, o);
  return s.str();
}

}  // namespace graspgen
