#pragma once
// The graspgen job file: what to plan (hand, object), how densely (positions x orientations), the
// model parameters of the paper and where to write. Relative paths resolve against the job file.
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "graspgen/grasp/planner_options.hpp"
#include "graspgen/hand/workspace_options.hpp"
#include "graspgen/io/output_name.hpp"
#include "graspgen/io/stability_keys.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/physics/shake_options.hpp"

namespace graspgen {

// Every key's default is the default of the stage option struct that uses it (planner, workspace
// spheres, object model, shake), read from that struct and written nowhere else; the keys below
// that no library stage has (the list's ranking, floor, duplicates, thinning and cap; the shake's
// enabled, keep and candidates; the run and the outputs) are the job's own. A few keys default to
// a value derived from the hand ("0" / "< 0" below): loadJobModels derives it (grasp_job.hpp).
struct Job {
  std::string path;  // the job file as given
  // inputs (absolute paths)
  std::string hand_yaml;
  std::string object;            // an object descriptor (.yaml) or a mesh file
  double object_scale = 0.0;     // > 0 overrides the descriptor's scale
  double object_target_size = 0.0;  // > 0 overrides: largest bounding-box side in metres

  // ---- object model (3.3; ObjectModelOptions, mesh/object_model.hpp)
  double sample_step = 0.0;  // 0 = derived: half the smallest fingertip radius (jobSampleStep)
  double sharp_edge_angle = ObjectModelOptions{}.sharp_edge_angle;  // radians

  // ---- workspace spheres (3.4, Algorithm 1; WorkspaceOptions, hand/workspace_options.hpp)
  int k_max = WorkspaceOptions{}.k_max;
  double r_min = WorkspaceOptions{}.r_min;

  // ---- planner (3.1-3.6; PlannerOptions, grasp/planner_options.hpp)
  // grasp frames: "surface" (thumb-to-fingers axis across the object from surface points) or
  // "grid" (paper 3.1: positions in the bounding box x orientations)
  std::string frames = frameKindName(PlannerOptions{}.frames);
  long long positions = static_cast<long long>(PlannerOptions{}.positions);
  long long orientations = static_cast<long long>(PlannerOptions{}.orientations);
  long long surface_points = static_cast<long long>(PlannerOptions{}.surface.points);
  int rolls = PlannerOptions{}.surface.rolls;
  std::vector<double> standoffs = PlannerOptions{}.surface.standoffs;
  // surface frames with fingertip contacts: candidates tried per finger, nearest its chord end first
  int thumb_candidates = PlannerOptions{}.thumb_candidates;
  int finger_candidates = PlannerOptions{}.finger_candidates;
  // "fingertips" (paper: fingertip point contacts through the sphere hierarchy), "links"
  // (fingers close from their rest pose until their links touch: power grasps) or "pads" (a
  // parallel gripper closes until both pads touch: grasp/pad_contacts.hpp)
  std::string contacts = contactKindName(PlannerOptions{}.contacts);
  // contact filters (3.5, 3.6.1); the force-ellipsoid angle is the authors' code's (paper: 60)
  double force_ellipsoid_angle = PlannerOptions{}.force_ellipsoid_angle;
  double sharp_edge_distance = -1.0;  // < 0 = derived: the contact patch radius of the fingertip (jobSharpEdgeDistance)
  bool use_hierarchy = PlannerOptions{}.use_hierarchy;  // false: finger IK on every surface point (benchmark)
  // stability (3.6.2); the robust quality and the shake use the same friction
  double friction = PlannerOptions{}.friction;
  int cone_edges = PlannerOptions{}.cone_edges;
  int min_contacts = PlannerOptions{}.min_contacts;  // contacts: pads: kPadMinContacts unless given
  // soft-finger contacts (m, PlannerOptions::torsional_friction); < 0 = derived (jobTorsionalFriction)
  double torsional_friction = -1.0;

  // ---- the list (finishJob, grasp_job.hpp): the job's own stage
  // grasps that hold: "paper" (3.6.3 comparison) | "robust" (grasp/robust_quality.hpp)
  std::string ranking = "robust";
  double min_epsilon = 0.01;           // grasps with a lower fine (16-edge) epsilon are not written
  bool remove_duplicates = false;
  double duplicate_tolerance = 0.005;  // metres, between palm origins
  double duplicate_angle = 10.0 * M_PI / 180.0;  // radians, between palm orientations
  long long thin_to = 0;               // > 0: thin the list to this many grasps (farthest-point sampling)
  double thin_length = 0.0;            // metres per radian in the thinning pose distance; 0 = palmReach of the list
  long long max_grasps = 0;            // 0 = no cap

  // ---- the shake test of the written list (ShakeOptions, physics/shake_options.hpp)
  bool shake = false;                  // shake.enabled (the job's)
  bool shake_keep = false;             // shake.keep: write only the grasps that hold (the job's)
  int shake_candidates = 0;            // shake.candidates: shake the best N (0 = all); holding first (the job's)
  double shake_mass = ShakeOptions{}.mass;                    // shake.mass (kg)
  double shake_max_torque = ShakeOptions{}.max_torque;        // shake.max_torque (N m per finger joint)
  double shake_squeeze_force = ShakeOptions{}.squeeze_force;  // shake.squeeze_force (N per touching finger)
  double shake_max_drift_mm = ShakeOptions{}.max_drift_mm;    // shake.max_drift_mm, .max_drift_deg: the pass thresholds
  double shake_max_drift_deg = ShakeOptions{}.max_drift_deg;

  // ---- run (every stage's seed and threads)
  std::uint64_t seed = 1;
  int threads = 1;
  // outputs
  std::string out_dir;                 // absolute
  std::string name;                    // file stem of the outputs
  bool write_csv = true, write_yaml = true;
  int scene_exports = 1;               // PLY scenes of the best N grasps
  std::string cache_dir;               // workspace-sphere cache; "" = none
  std::vector<std::pair<std::string, std::string>> parameters;  // as written, for the list header
};

// budgets of a job (docs/robustness.md, 'Input limits'): frames are planned one by one, but the position and
// orientation grids are held in memory
constexpr long long kMaxPositions = 10'000'000;
constexpr long long kMaxOrientations = 1'000'000;
constexpr long long kMaxFrames = 1'000'000'000;
// a gripper's grasp is its two pads: min_contacts' default with contacts: pads
constexpr int kPadMinContacts = 2;

class YamlMap;

// the planner's defaults of the stability keys (io/stability_keys.hpp)
inline StabilityKeys plannerStability() {
  const PlannerOptions d;
  return {d.friction, d.cone_edges, d.min_contacts, d.torsional_friction};
}

// reads and checks a job; throws Error naming the file, line and key
Job readJob(const std::string& path);
// the same for a job given as text (the Python module's Job(**keywords)); path names it in
// messages and relative paths resolve against its folder
Job readJobText(const std::string& text, const std::string& path);

}  // namespace graspgen
