#pragma once
// The job file's keys, declared once. A job holds the option structs of the stages it runs
// (object model, workspace spheres, planner, shake) and two of its own (the list's and the run's);
// each key is one row of jobKeys(): the key, the member it sets, its range, where it applies and
// its line of documentation. The reader (job_file.cpp), the list header's parameters, the defaults
// test and the table of docs/job-reference.md (`graspgen job-keys`) are all made from the rows.
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "graspgen/grasp/planner_options.hpp"
#include "graspgen/hand/workspace_options.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/physics/shake_options.hpp"

namespace graspgen {

// grasps that hold: the paper's comparison (3.6.3), the robust order (grasp/robust_quality.hpp) or
// the load capacity, ties by the robust order (grasp/load_capacity.hpp)
enum class Ranking { Paper, Robust, Holding };

// the list's own stage (finishJob, job_runner.hpp): which planned grasps are written, in which order
struct ListOptions {
  Ranking ranking = Ranking::Robust;
  double min_epsilon = 0.01;           // grasps with a lower fine (16-edge) epsilon are not written
  bool remove_duplicates = false;
  double duplicate_tolerance = 0.005;  // metres, between palm origins
  double duplicate_angle = 10.0 * M_PI / 180.0;  // radians, between palm orientations
  long long thin_to = 0;               // > 0: thin the list to this many grasps (farthest-point sampling)
  double thin_length = 0.0;            // metres per radian in the thinning pose distance; 0 = palmReach of the list
  long long max_grasps = 0;            // 0 = no cap
  bool shake = false;                  // shake.enabled: shake the written list (ShakeOptions)
  bool shake_keep = false;             // shake.keep: write only the grasps that hold
  int shake_candidates = 0;            // shake.candidates: shake the best N (0 = all); holding first
  // ranking: holding: grasps whose load capacity (grasp/load_capacity.hpp) is lower are not written
  // nor shaken; 0 = off
  double min_load_capacity = 0.0;
  // > 0: plan more frames in rounds until the list would write this many grasps (job/dense_rounds.hpp)
  long long target_grasps = 0;
  long long max_frames = 0;            // target_grasps: at most this many frames (0 = 16 x the job's frames)
};

struct OutputFormats {
  bool csv = true, yaml = true;
};

// the run's own keys: inputs, seed and threads (given to every stage), outputs
struct RunOptions {
  std::string hand_yaml;               // absolute
  std::string object;                  // an object descriptor (.yaml) or a mesh file, absolute
  double object_scale = 0.0;           // > 0 overrides the descriptor's scale
  double object_target_size = 0.0;     // > 0 overrides: largest bounding-box side in metres
  std::uint64_t seed = 1;
  int threads = 1;
  std::string out_dir = "out";         // absolute once read
  std::string name;                    // file stem of the outputs ("" before reading: the job's stem)
  OutputFormats formats;
  int scene_exports = 1;               // PLY scenes of the best N grasps
};

// Three keys default to a value derived from the hand (loadJobModels, job_runner.hpp): the job
// holds these markers in its copy of the stage's struct until then
constexpr double kDerivedSampleStep = 0.0;          // ObjectModelOptions::sample_step: half the fingertip radius
constexpr double kDerivedSharpEdgeDistance = -1.0;  // PlannerOptions::sharp_edge_distance: the contact patch radius
constexpr double kDerivedTorsionalFriction = -1.0;  // PlannerOptions::torsional_friction: 0, or the pads' patch

inline ObjectModelOptions jobObjectDefaults() {
  ObjectModelOptions o;
  o.sample_step = kDerivedSampleStep;
  return o;
}
inline PlannerOptions jobPlannerDefaults() {
  PlannerOptions o;
  o.sharp_edge_distance = kDerivedSharpEdgeDistance;
  o.torsional_friction = kDerivedTorsionalFriction;
  return o;
}

// a job: every key's default is its stage struct's, but the three derived ones above
struct Job {
  std::string path;  // the job file as given
  RunOptions run;
  ObjectModelOptions object = jobObjectDefaults();
  WorkspaceOptions workspace;          // cache_dir: the job's (cache_dir:, $GRASPGEN_CACHE, ...)
  PlannerOptions planner = jobPlannerDefaults();
  ShakeOptions shake;                  // friction, torsional friction and threads come from the planner's and the run's
  ListOptions list;
  std::vector<std::pair<std::string, std::string>> parameters;  // as written, for the list header
};

// where a key applies: a key given where it does not is refused, and the list header writes it
// only where it applies
enum class KeyScope {
  Always,
  GridFrames,         // frames: grid
  SurfaceFrames,      // frames: surface
  SurfaceFingertips,  // frames: surface, contacts: fingertips (the header); refused with frames: grid
  PadsOrGiven,        // the header: with contacts: pads, or when given (the torsional friction)
};
enum class KeyUnit {
  Plain,
  Degrees,       // the file writes degrees, the struct holds radians
  Path,          // resolved against the job file's folder
  RequiredPath,  // the same, and the key must be given
};

using KeyMember = std::variant<double*, int*, long long*, std::uint64_t*, bool*, std::vector<double>*, std::string*,
                               FrameKind*, ContactKind*, Ranking*, OutputFormats*>;

struct JobKey {
  const char* key;            // "shake.mass": the key mass of the map shake
  KeyMember (*member)(Job&);  // the member of the job's struct the key sets
  double lo, hi;              // range of a number (or of a list's numbers, an integer)
  const char* doc;            // the meaning (docs/job-reference.md)
  const char* default_doc = nullptr;  // the default in words; nullptr: the default job's value
  KeyUnit unit = KeyUnit::Plain;
  KeyScope scope = KeyScope::Always;
  bool header = true;         // recorded in the list header's parameters
};

// every key of the job file, in the order of the list header's parameters
const std::vector<JobKey>& jobKeys();

// the names the job file writes for the modes
const char* rankingName(Ranking r);
// a key's value as the list header (and docs/job-reference.md) writes it
std::string jobKeyText(const JobKey& k, const Job& job);
// does k apply to this job (KeyScope)?
bool jobKeyApplies(const JobKey& k, const Job& job);
// the Markdown table of the keys (docs/job-reference.md, `graspgen job-keys`)
std::string jobKeyTable();

}  // namespace graspgen
