#pragma once
// A whole graspgen job: load the hand and the object, build (or load) the workspace spheres, plan,
// rank, and write the grasp list (CSV, YAML), the run summary (JSON) and scenes (PLY).
// Everything that can fail on bad input fails before the first output is written.
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graspgen/grasp/grasp_planner.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/physics/shake_options.hpp"
#include "graspgen/physics/shake_result.hpp"

namespace graspgen {

struct ObjectModel;
struct HandModel;
struct HandWorkspace;
struct RobustOptions;
struct LoadCapacityOptions;
struct ShakeModel;

struct JobModels {
  std::shared_ptr<const HandModel> hand;
  std::shared_ptr<const ObjectModel> object;
  std::shared_ptr<const HandWorkspace> workspace;
  std::string object_mesh;      // absolute path of the mesh file
  double object_scale = 1.0;    // factor applied to the mesh
  double sample_step = 0.0;     // the step actually used
  double sharp_edge_distance = 0.0;
  double torsional_friction = 0.0;  // the value used (jobTorsionalFriction)
  double seconds_hand = 0, seconds_object = 0, seconds_workspace = 0;
};

// loads the hand (unless given: loaded already from job.run.hand_yaml), the object and the workspace
// spheres of a job
JobModels loadJobModels(const Job& job, std::shared_ptr<const HandModel> hand = nullptr);

// The options of each stage of a job: the job's struct of the stage, with the job's seed and
// threads. Two keys default to a value derived from the hand: the sampling step (half the smallest
// fingertip radius) and the sharp-edge distance (the contact patch radius of the smallest
// fingertip at PlannerOptions::contact_tolerance).
ObjectModelOptions objectModelOptions(const Job& job, const HandModel& hand);
WorkspaceOptions workspaceOptions(const Job& job);
PlannerOptions plannerOptions(const Job& job, const JobModels& models);
RobustOptions robustOptions(const Job& job, const JobModels& models);
// the load capacity's contacts (the planner's friction, 16 cone edges) under the shake's load and torque limit
LoadCapacityOptions loadCapacityOptions(const Job& job, const JobModels& models, const std::atomic<bool>* cancel = nullptr);
ShakeOptions shakeOptions(const Job& job);
// the derived defaults (the job's markers kDerivedSampleStep, kDerivedSharpEdgeDistance), or the job's values
double jobSampleStep(const Job& job, const HandModel& hand);
double jobSharpEdgeDistance(const Job& job, const HandModel& hand);
// the radius of the patch a sphere of tip_radius touches when pressed sink deep into a plane:
// sqrt(2 r d - d^2)
double contactPatchRadius(double tip_radius, double sink);
// the job's torsional friction, or when it is left out: 0 (point contacts) except with contacts: pads,
// where a pad presses a patch: 2/3 friction x the smallest fingertip radius (the moment of
// uniform pressure on a disc of that radius; a pad hand's fingertip sphere is the one inscribed
// in its pad)
double jobTorsionalFriction(const Job& job, const HandModel& hand);

// the ranked list of a finished run as written to disk (header + grasps after dedupe and cap)
GraspList makeGraspList(const Job& job, const JobModels& models, std::vector<Grasp> grasps);

// how a densifying job's rounds went (target_grasps, dense_rounds.hpp; the summary's "rounds")
struct DenseRounds {
  int rounds = 0;              // 0: the job planned its frames once
  std::uint64_t frames = 0;    // frames planned in all
  std::uint64_t kept = 0;      // grasps the list would write after the last round
  bool reached = false;        // kept >= target_grasps
  std::string stop;            // why the rounds stopped: "target", "max_frames", "frames exhausted"
  double seconds_quality = 0, seconds_shake = 0;  // wall clock of the rounds' quality and shake
};

struct JobReport {
  JobModels models;
  PlannerResult result;
  GraspList list;
  std::uint64_t duplicates_removed = 0, thinned = 0, capped = 0;
  std::uint64_t below_min_epsilon = 0;  // dropped by min_epsilon (fine epsilon)
  std::uint64_t below_min_load = 0;     // dropped by min_load_capacity
  bool shaken = false;                  // job.list.shake: the written list went through the shake test
  ShakeSummary shake;                   // its counts
  double seconds_quality = 0;           // robust quality measures
  DenseRounds rounds;                   // target_grasps
  std::map<std::uint64_t, ShakeOutcome> shake_cache;  // verdicts known before the list's shake, by frame index
  std::vector<std::string> outputs;  // files written
  double seconds_write = 0, seconds_total = 0;
  std::string job_digest;            // jobDigest of the run
};

// why a finished run wrote no grasp: the first stage of the funnel (planner, then the list's
// min_epsilon and shake) that left nothing, with its counts; "" when the list is not empty
std::string emptyListReason(const JobReport& r);

// a written list shorter than this is short (the summary's short_list_reason; issue 23's target)
constexpr std::uint64_t kShortList = 100;
// the summary's coverage: contact regions and the surface reached within this distance (m)
constexpr double kCoverageRadius = 0.010;
// why a written list is shorter than `wanted`: "" when it is not, emptyListReason when it is
// empty; else the cause in words (fewer force-closure grasps than wanted: the planner stage that
// removed the most frames; otherwise the later stage, min_epsilon to the shake, that removed the
// most grasps), then every stage's loss in funnel order
std::string shortListReason(const JobReport& r, std::uint64_t wanted);

// true for the suffixes of a job's outputs (NAME + suffix): .csv, .yaml, .summary.json, .graspK.ply
bool isJobOutputSuffix(const std::string& suffix);

// runs the job and writes its outputs into job.run.out_dir, as a set (core/output_set.hpp): the
// folder is checked before planning; the previous run's files of the name are replaced at the end.
// Once *cancel becomes true (another thread sets it) the run throws Cancelled within a frame or a
// grasp of the stage it is in, leaving the previous outputs as they were (the hand, object and
// workspace spheres are loaded or computed before the first check).
JobReport runJob(const Job& job, const std::function<void(std::uint64_t, std::uint64_t, std::uint64_t)>& progress = {},
                 const std::atomic<bool>* cancel = nullptr);

class OutputSet;

// the shake of a job (shake.enabled): the options as the job sets them and the model, built once
struct JobShake {
  ShakeOptions options;
  std::shared_ptr<const ShakeModel> model;
};
JobShake makeJobShake(const Job& job, const JobModels& models, const std::atomic<bool>* cancel = nullptr);
// the verdict of every grasp: from the cache (by frame index) where it is there, else shaken now
// (in parallel) and added to it
std::vector<ShakeOutcome> shakeCached(const JobShake& shake, const std::vector<Grasp>& grasps,
                                      std::map<std::uint64_t, ShakeOutcome>& cache);

// the per-grasp measures of the robust ranking (robust_quality.hpp), when the job ranks robustly
// or has a min_epsilon floor and some grasp lacks them: a shard measures its own grasps (they
// depend on each grasp alone), so a merge only ranks
void computeJobQuality(const Job& job, const JobModels& models, std::vector<Grasp>& grasps,
                       const std::atomic<bool>* cancel = nullptr);

// drops the grasps below min_load_capacity (ranking: holding; computeLoadCapacity first); returns
// how many were dropped
std::size_t removeBelowLoadCapacity(std::vector<Grasp>& grasps, double min_load_capacity);

// the stages after planning, on r.result (the planner's ranked list): robust quality, min_epsilon,
// robust order, duplicates, thinning, cap, shake; then writes the outputs into the staged set and
// commits it. runJob and a merge of shards (job_part.hpp) both end here, so a merge writes the
// bytes the unsharded run writes.
void finishJob(const Job& job, JobReport& r, OutputSet& outputs, std::chrono::steady_clock::time_point t_start,
               const std::atomic<bool>* cancel = nullptr);

// 16 hex digits over every input that shapes a job's outputs: the job as read (path, name,
// parameters, seed, formats), the hand's files (hand_digest: HandModel::digest) and the object's
// bytes. Parts of another job, hand, seed or parameters carry another digest.
std::string jobDigest(const Job& job, const std::string& hand_digest);

// the JSON run summary (counts per stage, distinct grasps at 10 mm / 10 deg and 20 mm / 20 deg,
// seconds per stage, threads)
std::string runSummaryJson(const Job& job, const JobReport& report);

// one mesh with the object (grey), the hand posed at grasp g (blue) and the contacts (red)
void exportGraspScene(const std::string& path, const JobModels& models, const Grasp& g);

}  // namespace graspgen
