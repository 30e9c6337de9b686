#pragma once
// The graspgen job file: what to plan (hand, object), how densely (positions x orientations), the
// model parameters of the paper and where to write. Relative paths resolve against the job file.
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace graspgen {

struct Job {
  std::string path;  // the job file as given
  // inputs (absolute paths)
  std::string hand_yaml;
  std::string object;            // an object descriptor (.yaml) or a mesh file
  double object_scale = 0.0;     // > 0 overrides the descriptor's scale
  double object_target_size = 0.0;  // > 0 overrides: largest bounding-box side in metres
  // grasp frames: "surface" (thumb-to-fingers axis across the object from surface points) or
  // "grid" (paper 3.1: positions in the bounding box x orientations)
  std::string frames = "surface";
  long long positions = 64;
  long long orientations = 72;
  long long surface_points = 640;
  int rolls = 8;
  // surface frames with fingertip contacts: candidates tried per finger, nearest its chord end first
  int thumb_candidates = 8, finger_candidates = 16;
  std::vector<double> standoffs{0.0};
  // "fingertips" (paper: fingertip point contacts through the sphere hierarchy) or "links"
  // (fingers close from their rest pose until their links touch: power grasps)
  std::string contacts = "fingertips";
  // workspace spheres (3.4, Algorithm 1)
  int k_max = 40;
  double r_min = 0.004;
  // object surface model (3.3); 0 = half the smallest fingertip radius
  double sample_step = 0.0;
  // contacts and filters (3.5, 3.6.1)
  double force_ellipsoid_angle = 70.0 * M_PI / 180.0;  // the authors' code (paper: 60)
  double sharp_edge_angle = 80.0 * M_PI / 180.0;
  double sharp_edge_distance = -1.0;  // < 0: the contact patch radius of the fingertip
  bool use_hierarchy = true;          // false: try finger IK on every surface point (benchmark)
  // stability (3.6.2)
  double friction = 0.5;
  int cone_edges = 8;
  int min_contacts = 3;
  // list
  long long max_grasps = 0;           // 0 = no cap
  bool remove_duplicates = false;
  double duplicate_tolerance = 0.005;  // metres, between palm origins
  double duplicate_angle = 10.0 * M_PI / 180.0;  // radians, between palm orientations
  long long thin_to = 0;               // > 0: thin the list to this many grasps (farthest-point sampling)
  double thin_length = 0.0;            // metres per radian in the thinning pose distance; 0 = palmReach of the list
  // grasps that hold (issue 9): ranking, quality floor, shake test after ranking
  std::string ranking = "robust";      // "paper" (3.6.3 comparison) | "robust" (grasp/robust_quality.hpp)
  double min_epsilon = 0.01;           // grasps with a lower fine (16-edge) epsilon are not written
  bool shake = false;                  // shake.enabled: run the shake test on the written list
  double shake_mass = 0.2;             // shake.mass (kg)
  double shake_max_torque = 1.0;       // shake.max_torque (N m per finger joint)
  double shake_squeeze_force = 5.0;    // shake.squeeze_force (N per touching finger)
  bool shake_keep = false;             // shake.keep: write only the grasps that hold
  int shake_candidates = 0;            // shake.candidates: shake the best N (0 = all); holding first
  double shake_max_drift_mm = 20.0;    // shake.max_drift_mm, .max_drift_deg: the pass thresholds
  double shake_max_drift_deg = 15.0;
  // run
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

// budgets of a job (README, 'Input limits'): frames are planned one by one, but the position and
// orientation grids are held in memory
constexpr long long kMaxPositions = 10'000'000;
constexpr long long kMaxOrientations = 1'000'000;
constexpr long long kMaxFrames = 1'000'000'000;

// reads and checks a job; throws Error naming the file, line and key
Job readJob(const std::string& path);
// the same for a job given as text (the Python module's Job(**keywords)); path names it in
// messages and relative paths resolve against its folder
Job readJobText(const std::string& text, const std::string& path);

// throws Error(file, where) unless name is a plain file stem: valid UTF-8, no '/' or control
// characters, not '.' or '..', at most 200 bytes
void checkOutputName(const std::string& name, const std::string& file, const std::string& where);

}  // namespace graspgen
