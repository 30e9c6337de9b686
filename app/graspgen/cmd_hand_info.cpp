// graspgen hand-info HAND.yaml [--k-max K] [--r-min R] [--samples N] [--cache-dir DIR]
//                   [--ik-targets N] [--spheres-ply OUT] [--workspace-ply OUT]
// Prints the hand model (fingers, joints, limits, couplings), quick finger IK figures, and the
// workspace spheres (Algorithm 1) with coverage and soundness. Bad hand files: exit code 2.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/command.hpp"
#include "graspgen/collision/self_collision.hpp"
#include "graspgen/hand/finger_ik.hpp"
#include "graspgen/grasp/frame_sampler.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/io/ply_writer.hpp"
#include "graspgen/mesh/primitives.hpp"

namespace {

// the workspace defaults are Algorithm 1's (WorkspaceOptions), as a job's are
struct HandInfoArgs {
  std::string path, spheres_ply, workspace_ply, cache_dir;
  int k_max = graspgen::WorkspaceOptions{}.k_max, samples = graspgen::WorkspaceOptions{}.samples_per_joint, ik_targets = 2000;
  int self_samples = 200;
  double r_min = graspgen::WorkspaceOptions{}.r_min;
};

// finger colours in planning order (paper Fig. 5: red, green, blue, magenta)
std::array<std::uint8_t, 3> colour(size_t f) {
  static const std::array<std::uint8_t, 3> c[] = {{220, 40, 40}, {40, 180, 40}, {40, 80, 220}, {200, 40, 200}, {40, 200, 200}, {220, 180, 40}};
  return c[f % 6];
}

const char* typeName(graspgen::JointType t) {
  switch (t) {
    case graspgen::JointType::Revolute: return "revolute";
    case graspgen::JointType::Continuous: return "continuous";
    case graspgen::JointType::Prismatic: return "prismatic";
    case graspgen::JointType::Fixed: return "fixed";
  }
  return "?";
}

// link pairs that collide over the joint range (allowed pairs and parent/child left out); a pair
// colliding in every configuration overlaps by design: it must be allowed, as MoveIt's setup
// assistant would disable it
void printSelfCollisions(const graspgen::HandModel& H, int samples) {
  for (const std::string& note : H.notes) std::printf("note: %s\n", note.c_str());
  std::printf("\nself-collision (%zu allowed pairs; %d configurations, the first at rest):\n", H.allowed_pairs.size(), samples);
  if (samples <= 0) return;
  const auto pairs = graspgen::sampleSelfCollisions(H, samples, 1);
  std::vector<std::string> always;
  for (const auto& p : pairs) {
    const std::string a = H.links[static_cast<size_t>(p.link_a)].name, b = H.links[static_cast<size_t>(p.link_b)].name;
    std::printf("  %-22s %-22s collide in %d of %d%s\n", a.c_str(), b.c_str(), p.colliding, samples, p.at_rest ? " (also at rest)" : "");
    if (p.colliding == samples) always.push_back("[" + a + ", " + b + "]");
  }
  if (pairs.empty()) std::printf("  no pair collides\n");
  if (!always.empty()) {
    std::printf("  pairs colliding in every configuration overlap by design; allow them in hand.yaml:\n    allowed_collisions: [");
    for (size_t i = 0; i < always.size(); ++i) std::printf("%s%s", i ? ", " : "", always[i].c_str());
    std::printf("]\n");
  }
}

void printJoints(const graspgen::HandModel& H) {
  using namespace graspgen;
  std::printf("\njoints (value: q = actuated, m*q[src]+o = mimic, fixed = held for planning):\n");
  for (const HandJoint& J : H.joints) {
    if (!J.movable()) continue;
    std::printf("  %-22s %-10s [%9.5f, %9.5f]", J.name.c_str(), typeName(J.type), J.lower, J.upper);
    if (J.actuated >= 0)
      std::printf("  q[%d] in [%.5f, %.5f], rest %.5f, workspace [%.5f, %.5f]\n", J.actuated, H.q_lower[J.actuated], H.q_upper[J.actuated],
                  H.q_rest[J.actuated], H.ws_lower[J.actuated], H.ws_upper[J.actuated]);
    else if (J.mimic_source >= 0)
      std::printf("  mimic %.4g * %s + %.4g\n", J.mimic_multiplier, H.q_names[static_cast<size_t>(J.mimic_source)].c_str(), J.mimic_offset);
    else
      std::printf("  fixed at %.6f for planning\n", J.fixed_value);
  }
}

void printFingers(const graspgen::HandModel& H) {
  using namespace graspgen;
  std::printf("\nfingers (planning order):\n");
  for (const Finger& F : H.fingers) {
    std::printf("  %-10s tip %s offset (%.4f %.4f %.4f) radius %.4f; joints:", F.name.c_str(), H.links[static_cast<size_t>(F.tip_link)].name.c_str(),
                F.tip_offset.x(), F.tip_offset.y(), F.tip_offset.z(), F.tip_radius);
    for (int q : F.joints) std::printf(" %s%s", H.q_names[static_cast<size_t>(q)].c_str(), q == F.abduction ? "(abduction)" : "");
    const std::string cf = std::string("closed form (") + (F.ik.azimuth_joint >= 0 ? "azimuth, then " : "") +
                           (F.ik.q_c >= 0 ? "planar 2 variables as a 1-D root search)" : "planar 1 variable: nearest point of a curve)");
    std::printf("\n             IK: %s\n", F.ik.closed_form ? cf.c_str() : ("numeric: " + F.ik.reason).c_str());
  }
}

void printFingerIK(const graspgen::HandModel& H, int targets) {
  using namespace graspgen;
  std::printf("\nfinger IK on %d FK targets each (from rest, tolerance 1e-4 m):\n", targets);
  for (size_t f = 0; f < H.fingers.size(); ++f) {
    const FingerIKStats c = measureFingerIK(H, static_cast<int>(f), targets, FingerIKMethod::Auto, 1000 + f);
    const FingerIKStats n = measureFingerIK(H, static_cast<int>(f), targets, FingerIKMethod::Numeric, 1000 + f);
    std::printf("  %-10s auto: %6.2f %% solved, %7.2f us/call | numeric: %6.2f %% solved, %7.2f us/call\n", H.fingers[f].name.c_str(),
                100.0 * c.solved / std::max(1, c.targets), 1e6 * c.mean_seconds, 100.0 * n.solved / std::max(1, n.targets), 1e6 * n.mean_seconds);
  }
}

void printWorkspace(const graspgen::HandModel& H, const graspgen::HandWorkspace& ws) {
  using namespace graspgen;
  for (size_t f = 0; f < ws.fingers.size(); ++f) {
    const FingerWorkspace& w = ws.fingers[f];
    std::printf("  %-10s %2zu spheres", H.fingers[f].name.c_str(), w.spheres.size());
    if (!w.spheres.empty()) std::printf(", radii %.4f .. %.4f m", w.spheres.front().radius, w.spheres.back().radius);
    std::printf(", coverage %.1f %%, soundness %.1f %% (%d points, median IK error %.2g m), dimension %d, W %d, E %d, grid %d/joint, h %.4f m%s\n",
                100 * w.coverage, 100 * w.soundness, w.soundness_samples, w.soundness_median_error, w.dimension, w.interior_points,
                w.envelope_points, w.samples_per_joint, w.envelope_spacing,
                w.dimension < 3 ? "  [degenerate: spheres enclose a zero-volume workspace]" : "");
  }
}

// the grasp centre, and the axis the surface frame sampler opposes across the object
void printGraspAxis(const graspgen::HandModel& H, const graspgen::HandWorkspace& ws) {
  using namespace graspgen;
  std::printf("grasp centre (palm frame): %.5f %.5f %.5f, depth %.5f m\n", ws.grasp_centre_P.x(), ws.grasp_centre_P.y(), ws.grasp_centre_P.z(),
              ws.grasp_centre_depth);
  const HandGraspAxis a = handGraspAxis(H, ws);
  std::printf("grasp axis (palm frame): thumb centre %.4f %.4f %.4f, fingers centre %.4f %.4f %.4f\n", a.thumb_P.x(),
              a.thumb_P.y(), a.thumb_P.z(), a.fingers_P.x(), a.fingers_P.y(), a.fingers_P.z());
  std::printf("  thumb pushes %.4f %.4f %.4f, fingers push %.4f %.4f %.4f\n", a.thumb_push_P.x(), a.thumb_push_P.y(),
              a.thumb_push_P.z(), a.fingers_push_P.x(), a.fingers_push_P.y(), a.fingers_push_P.z());
  std::printf("  centre %.4f %.4f %.4f\n", a.centre_P.x(), a.centre_P.y(), a.centre_P.z());
  std::printf("  axis %.4f %.4f %.4f, approach %.4f %.4f %.4f, opening %.4f m (at most %.4f m)\n", a.axis_P.x(),
              a.axis_P.y(), a.axis_P.z(), a.approach_P.x(), a.approach_P.y(), a.approach_P.z(), a.opening, a.max_opening);
}

// the spheres, tessellated and coloured by finger
void writeSpheresPly(const graspgen::HandWorkspace& ws, const std::string& path) {
  using namespace graspgen;
  PlyMesh all;
  for (size_t f = 0; f < ws.fingers.size(); ++f)
    for (const WorkspaceSphere& s : ws.fingers[f].spheres) {
      const TriangleMesh m = makeIcosphere(s.radius, 2);
      PlyMesh pm;
      for (const Vec3& v : m.vertices) pm.vertices.push_back(v + s.centre_P);
      pm.triangles = m.triangles;
      appendMesh(all, pm, colour(f));
    }
  writePly(path, all);
  std::printf("wrote %s (%zu triangles)\n", path.c_str(), all.triangles.size());
}

// the sampled workspace points (W and E) of every finger
void writeWorkspacePly(const graspgen::HandModel& H, int samples, const std::string& path) {
  using namespace graspgen;
  PlyPoints pts;
  std::vector<double> finger, envelope;
  for (size_t f = 0; f < H.fingers.size(); ++f) {
    const FingerSamples S = sampleFinger(H, static_cast<int>(f), samples);
    for (int e = 0; e < 2; ++e)
      for (const Vec3& p : e ? S.envelope : S.interior) {
        pts.positions.push_back(p);
        pts.colors.push_back(colour(f));
        finger.push_back(static_cast<double>(f));
        envelope.push_back(e);
      }
  }
  pts.fields = {{"finger", finger}, {"envelope", envelope}};
  writePly(path, pts);
  std::printf("wrote %s (%zu points)\n", path.c_str(), pts.positions.size());
}

int handInfo(const HandInfoArgs& a) {
  using namespace graspgen;
  const auto H = loadHand(a.path);
  std::printf("hand: %s\nurdf: %s\ndigest: %s\n", H->name.c_str(), H->urdf_path.c_str(), H->digest.c_str());
  std::printf("links: %zu, joints: %zu (movable %zu), actuated: %d\n", H->links.size(), H->joints.size(), H->movableJointNames().size(), H->nq());
  printJoints(*H);
  printFingers(*H);
  printSelfCollisions(*H, a.self_samples);
  printFingerIK(*H, a.ik_targets);
  WorkspaceOptions o;
  o.k_max = a.k_max;
  o.r_min = a.r_min;
  o.samples_per_joint = a.samples;
  o.cache_dir = a.cache_dir;
  const auto t0 = std::chrono::steady_clock::now();
  const auto ws = buildHandWorkspace(*H, o);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("\nworkspace spheres (Algorithm 1, k_max %d, r_min %.4g m): %.3f s%s\n", a.k_max, a.r_min, sec, ws->from_cache ? " (from cache)" : "");
  printWorkspace(*H, *ws);
  // the job's check, with its message (exit 2): the table above shows which finger got no sphere
  checkGraspableHand(*H, *ws, a.path, "--k-max/--r-min");
  printGraspAxis(*H, *ws);
  if (!a.spheres_ply.empty()) writeSpheresPly(*ws, a.spheres_ply);
  if (!a.workspace_ply.empty()) writeWorkspacePly(*H, a.samples, a.workspace_ply);
  return 0;
}

const graspgen::app::Register reg{{"hand-info", "hand model, finger IK figures, workspace spheres (Algorithm 1)",
                                   [](CLI::App& app) {
                                     auto a = std::make_shared<HandInfoArgs>();
                                     app.add_option("HAND", a->path, "hand.yaml")->required();
                                     app.add_option("--k-max", a->k_max, "maximum spheres per finger")->capture_default_str()->check(CLI::Range(1, 100000));
                                     app.add_option("--r-min", a->r_min, "minimum sphere radius (m)")->capture_default_str()->check(CLI::Range(0.0, 1.0));
                                     app.add_option("--samples", a->samples, "grid samples per joint (0: auto)")->check(CLI::Range(0, 1000));
                                     app.add_option("--cache-dir", a->cache_dir, "workspace cache folder (default: none)");
                                     app.add_option("--self-collision-samples", a->self_samples, "configurations sampled for the self-collision report (0: none)")->capture_default_str()->check(CLI::Range(0, 100000));
                                     app.add_option("--ik-targets", a->ik_targets, "FK targets per finger for the IK figures")->capture_default_str()->check(CLI::Range(0, 10000000));
                                     app.add_option("--spheres-ply", a->spheres_ply, "write the spheres (tessellated, coloured by finger)");
                                     app.add_option("--workspace-ply", a->workspace_ply, "write the sampled workspace points (W and E)");
                                     return [a] { return handInfo(*a); };
                                   }}};

}  // namespace
