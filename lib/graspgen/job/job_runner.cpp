#include "graspgen/job/job_runner.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/digest.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"
#include "graspgen/core/output_set.hpp"
#include "graspgen/grasp/frame_sampler.hpp"
#include "graspgen/grasp/grasp_diversity.hpp"
#include "graspgen/grasp/ranking.hpp"
#include "graspgen/grasp/load_capacity.hpp"
#include "graspgen/grasp/robust_quality.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/job/dense_rounds.hpp"
#include "graspgen/io/ply_writer.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_spec.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "graspgen/physics/mass_properties.hpp"
#include "graspgen/physics/shake.hpp"

namespace graspgen {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

bool isJobOutputSuffix(const std::string& s) {
  if (s == ".csv" || s == ".yaml" || s == ".summary.json") return true;
  // .graspK.ply
  if (s.size() < 11 || s.compare(0, 6, ".grasp") != 0 || s.compare(s.size() - 4, 4, ".ply") != 0) return false;
  for (std::size_t i = 6; i < s.size() - 4; ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

JobModels loadJobModels(const Job& job, std::shared_ptr<const HandModel> hand) {
  JobModels m;
  auto t0 = Clock::now();
  m.hand = hand ? std::move(hand) : loadHand(job.run.hand_yaml);
  m.seconds_hand = since(t0);

  t0 = Clock::now();
  // the job's scale or target size, else the descriptor's
  MeshLoadOptions load;
  if (job.run.object_scale > 0) load = MeshLoadOptions{job.run.object_scale, 0.0};
  if (job.run.object_target_size > 0) load = MeshLoadOptions{1.0, job.run.object_target_size};
  const ObjectModelOptions oo = objectModelOptions(job, *m.hand);
  m.sample_step = oo.sample_step;
  m.sharp_edge_distance = oo.sharp_edge_reach;
  m.torsional_friction = jobTorsionalFriction(job, *m.hand);
  m.object = loadObjectModel(job.run.object, load, oo);
  m.object_mesh = m.object->source;
  m.object_scale = m.object->applied_scale;
  m.seconds_object = since(t0);

  t0 = Clock::now();
  m.workspace = buildHandWorkspace(*m.hand, workspaceOptions(job));
  m.seconds_workspace = since(t0);
  checkGraspableHand(*m.hand, *m.workspace, job.path, "k_max/r_min");  // as hand-info checks it
  return m;
}

double contactPatchRadius(double tip_radius, double sink) { return std::sqrt(2 * tip_radius * sink - sink * sink); }

namespace {
double smallestTipRadius(const HandModel& hand) {
  double min_tip = std::numeric_limits<double>::infinity();
  for (const Finger& f : hand.fingers) min_tip = std::min(min_tip, f.tip_radius);
  return min_tip;
}
}  // namespace

double jobSampleStep(const Job& job, const HandModel& hand) {
  // the paper derives the sampling step from the fingertip radius; half of it by default
  return job.object.sample_step > 0 ? job.object.sample_step : 0.5 * smallestTipRadius(hand);
}

double jobSharpEdgeDistance(const Job& job, const HandModel& hand) {
  // by default the radius of the patch a fingertip touches when pressed as deep as the contact
  // tolerance allows (3.6 mm for a 13 mm fingertip); the paper's fingertip width (26 mm) removes
  // most contacts on low-poly meshes
  return job.planner.sharp_edge_distance >= 0 ? job.planner.sharp_edge_distance
                                      : contactPatchRadius(smallestTipRadius(hand), PlannerOptions{}.contact_tolerance);
}

double jobTorsionalFriction(const Job& job, const HandModel& hand) {
  const PlannerOptions& p = job.planner;
  if (p.torsional_friction >= 0) return p.torsional_friction;
  return p.contacts == ContactKind::Pads ? 2.0 * p.friction * smallestTipRadius(hand) / 3.0 : 0.0;
}

// each stage's struct is the job's, with the run's seed and threads and the values derived from
// the hand (the job holds markers for those: job_options.hpp)
ObjectModelOptions objectModelOptions(const Job& job, const HandModel& hand) {
  ObjectModelOptions oo = job.object;
  oo.sample_step = jobSampleStep(job, hand);
  oo.sharp_edge_reach = jobSharpEdgeDistance(job, hand);
  oo.seed = job.run.seed;
  return oo;
}

WorkspaceOptions workspaceOptions(const Job& job) { return job.workspace; }

RobustOptions robustOptions(const Job& job, const JobModels& models) {
  RobustOptions ro;  // not a stage of the job file: the planner's friction and cone
  ro.friction = job.planner.friction;
  ro.cone_edges = job.planner.cone_edges;
  ro.torsional_friction = models.torsional_friction;
  ro.seed = job.run.seed;
  ro.threads = job.run.threads;
  ro.min_epsilon = job.list.min_epsilon;  // grasps certainly below it are dropped unmeasured
  return ro;
}

LoadCapacityOptions loadCapacityOptions(const Job& job, const JobModels& models, const std::atomic<bool>* cancel) {
  LoadCapacityOptions lo;  // the planner's friction under the shake's load and torque limit
  const ShakeOptions so = shakeOptions(job);
  lo.friction = so.friction;
  lo.torsional_friction = models.torsional_friction;
  lo.mass = so.mass;
  lo.acceleration = so.acceleration;
  lo.max_torque = so.max_torque;
  lo.max_force = so.max_force;
  lo.has_com = true;  // the shake's centre of mass
  lo.com_O = massProperties(models.object->mesh, models.object->report.closed, so.mass).com_O;
  lo.threads = job.run.threads;
  lo.cancel = cancel;
  return lo;
}

ShakeOptions shakeOptions(const Job& job) {
  ShakeOptions so = job.shake;
  if (!so.preset_friction) so.friction = job.planner.friction;  // a preset's own friction stays (dexgraspbench)
  so.threads = job.run.threads;
  return so;
}

PlannerOptions plannerOptions(const Job& job, const JobModels& models) {
  PlannerOptions o = job.planner;
  o.surface.seed = job.run.seed;
  o.sharp_edge_distance = models.sharp_edge_distance;
  o.torsional_friction = models.torsional_friction;
  o.threads = job.run.threads;
  return o;
}

GraspList makeGraspList(const Job& job, const JobModels& models, std::vector<Grasp> grasps) {
  GraspList list;
  GraspListHeader& h = list.header;
  h.program_version = GRASPGEN_VERSION;
  h.job = job.path;
  h.hand_name = models.hand->name;
  h.hand_yaml = models.hand->yaml_path;
  h.hand_urdf = models.hand->urdf_path;
  h.hand_digest = models.hand->digest;
  h.object_mesh = models.object_mesh;
  h.object_scale = models.object_scale;
  h.seed = job.run.seed;
  h.parameters = job.parameters;
  // the values used, where the job left them to their defaults (0 step, negative distance)
  for (auto& [k, v] : h.parameters) {
    if (k == "sample_step") v = formatDouble(models.sample_step);
    if (k == "sharp_edge_distance") v = formatDouble(models.sharp_edge_distance);
    if (k == "torsional_friction") v = formatDouble(models.torsional_friction);
  }
  list.grasps = std::move(grasps);
  return list;
}

JobReport runJob(const Job& job, const std::function<void(std::uint64_t, std::uint64_t, std::uint64_t)>& progress,
                 const std::atomic<bool>* cancel) {
  const auto t_start = Clock::now();
  JobReport r;
  // the output folder is checked (and an interrupted commit of this name finished) before any
  // heavy work; everything is staged beside it and replaces the previous set at the end
  OutputSet outputs(job.run.out_dir, job.run.name, isJobOutputSuffix);
  r.models = loadJobModels(job);
  throwIfCancelled(cancel);
  PlannerOptions po = plannerOptions(job, r.models);
  po.progress = progress;
  po.cancel = cancel;
  if (job.list.target_grasps > 0) planDenseRounds(job, r, po, cancel);
  else r.result = planGrasps(*r.models.object, *r.models.hand, *r.models.workspace, po);
  r.job_digest = jobDigest(job, r.models.hand->digest);
  finishJob(job, r, outputs, t_start, cancel);
  return r;
}

void computeJobQuality(const Job& job, const JobModels& models, std::vector<Grasp>& grasps, const std::atomic<bool>* cancel) {
  if (job.list.ranking == Ranking::Paper && job.list.min_epsilon <= 0) return;
  RobustOptions ro = robustOptions(job, models);
  ro.cancel = cancel;
  // each grasp's measures depend on that grasp alone (its perturbations come from its frame
  // index): the grasps of a merge were measured by their shards and are kept as they are (the
  // shards of one job digest all measure, or none does)
  if (std::all_of(grasps.begin(), grasps.end(), [](const Grasp& g) { return g.holding.has_quality; })) return;
  computeRobustQuality(*models.object, grasps, ro);
}

std::string emptyListReason(const JobReport& r) {
  if (!r.list.grasps.empty()) return "";
  const PlannerStats& s = r.result.stats;
  const auto n = [](std::uint64_t v) { return std::to_string(v); };
  if (s.frames == 0) return "no grasp frame was sampled";
  const std::uint64_t past_early = s.frames - s.rejected_early, palm_free = past_early - s.palm_collisions;
  if (past_early == 0)
    return "early rejection removed all " + n(s.frames) +
           " frames (the thumb's workspace spheres reach no surface point: is the object too small, too large, or scaled wrong?)";
  if (palm_free == 0) return "palm collision removed all " + n(past_early) + " frames past early rejection";
  if (s.with_min_contacts == 0)
    return "no frame kept enough contacts (" + n(palm_free) + " palm-free frames; " + n(s.rest_finger_collisions) +
           " with a stretched finger in the object, the rest lost contacts to IK, collision and filters)";
  if (s.force_closure == 0 && s.no_way_in > 0)
    return "the motion stage found no free way in and out for any of the " + n(s.no_way_in) + " force-closure grasps (no pre-grasp " +
           n(s.motion_no_pregrasp) + ", closing blocked " + n(s.motion_closing_blocked) + ", approach blocked " +
           n(s.motion_approach_blocked) + ", retreat blocked " + n(s.motion_retreat_blocked) +
           "; lower motion.clearance or motion.approach_distance, or set motion.plan: false)";
  if (s.force_closure == 0) return "the force-closure test rejected all " + n(s.with_min_contacts) + " frames with enough contacts";
  const std::uint64_t planned = r.result.grasps.size();
  if (planned > 0 && r.below_min_epsilon == planned)
    return "min_epsilon removed all " + n(planned) + " force-closure grasps (lower min_epsilon to keep them)";
  if (r.shaken && r.shake.passed == 0)
    return "the shake test: none of the " + n(r.shake.shaken) + " shaken grasps held (of " + n(s.force_closure) + " force-closure grasps)";
  return "the list's stages (duplicates, thinning, cap) left none of " + n(planned) + " planned grasps";
}

namespace {

// the list's stages on the planner's ranked list: quality, floor, robust order, duplicates,
// thinning, cap
std::vector<Grasp> listStages(const Job& job, JobReport& r, const std::atomic<bool>* cancel) {
  const ListOptions& L = job.list;
  std::vector<Grasp> grasps = r.result.grasps;
  // the measures of the robust ranking, the quality floor, and the robust order (the
  // planner's list comes in the paper's order)
  if (L.ranking != Ranking::Paper || L.min_epsilon > 0) {
    const auto t_quality = Clock::now();
    computeJobQuality(job, r.models, grasps, cancel);
    r.below_min_epsilon = removeBelowEpsilon(grasps, L.min_epsilon);
    if (L.ranking == Ranking::Robust) rankGraspsRobust(grasps);
    if (L.ranking == Ranking::Holding) {  // the load capacity of every grasp past the floor
      computeLoadCapacity(*r.models.hand, *r.models.object, grasps, loadCapacityOptions(job, r.models, cancel));
      r.below_min_load = removeBelowLoadCapacity(grasps, L.min_load_capacity);
      rankGraspsHolding(grasps);
    }
    for (size_t i = 0; i < grasps.size(); ++i) grasps[i].rank = int(i + 1);
    r.seconds_quality = since(t_quality);
  }
  if (L.remove_duplicates) {
    const size_t before = grasps.size();
    removeDuplicateGrasps(grasps, L.duplicate_tolerance, L.duplicate_angle);
    r.duplicates_removed = before - grasps.size();
  }
  if (L.thin_to > 0 && grasps.size() > size_t(L.thin_to)) {
    const size_t before = grasps.size();
    thinGrasps(grasps, size_t(L.thin_to), L.thin_length > 0 ? L.thin_length : palmReach(grasps));
    r.thinned = before - grasps.size();
  }
  if (L.max_grasps > 0 && grasps.size() > size_t(L.max_grasps)) {
    r.capped = grasps.size() - size_t(L.max_grasps);
    grasps.resize(size_t(L.max_grasps));
  }
  return grasps;
}

// the physics check of the list as it will be written (shake.enabled); verdicts known already
// (a densifying job's rounds) are reused
void shakeList(const Job& job, JobReport& r, const std::atomic<bool>* cancel) {
  const auto t_shake = Clock::now();
  const JobShake shake = makeJobShake(job, r.models, cancel);
  // the best candidates only (shake.candidates); the grasps that hold then come first
  const int candidates = job.list.shake_candidates;
  const size_t n = candidates > 0 ? std::min(r.list.grasps.size(), size_t(candidates)) : r.list.grasps.size();
  const std::vector<Grasp> best(r.list.grasps.begin(), r.list.grasps.begin() + long(n));
  r.shake = applyShake(r.list, shakeCached(shake, best, r.shake_cache), job.list.shake_keep, candidates > 0);
  r.shake.seconds = since(t_shake) + r.rounds.seconds_shake;  // with the rounds' shakes of the same grasps
  r.shake.threads = shake.options.threads;
  r.shake.pushed_limit_mm = shake.options.pushed_limit_mm;
  r.shaken = true;
  for (const auto& kv : shakeOptionList(shake.options, replaysMotions(best, shake.options)))
    r.list.header.parameters.emplace_back("shake." + kv.first, kv.second);
}

}  // namespace

void finishJob(const Job& job, JobReport& r, OutputSet& outputs, std::chrono::steady_clock::time_point t_start,
               const std::atomic<bool>* cancel) {
  r.list = makeGraspList(job, r.models, listStages(job, r, cancel));
  if (job.list.shake) shakeList(job, r, cancel);

  throwIfCancelled(cancel);  // the last check: writing and the commit take milliseconds
  const auto t_write = Clock::now();
  if (job.run.formats.csv) { writeFileAtomic(outputs.stage(".csv"), graspListCsv(r.list)); r.outputs.push_back(outputs.final(".csv")); }
  if (job.run.formats.yaml) { writeFileAtomic(outputs.stage(".yaml"), graspListYaml(r.list)); r.outputs.push_back(outputs.final(".yaml")); }
  for (int i = 0; i < job.run.scene_exports && i < int(r.list.grasps.size()); ++i) {
    const std::string suffix = ".grasp" + std::to_string(i + 1) + ".ply";
    exportGraspScene(outputs.stage(suffix), r.models, r.list.grasps[i]);
    r.outputs.push_back(outputs.final(suffix));
  }
  r.seconds_write = since(t_write);
  r.seconds_total = since(t_start);
  r.outputs.push_back(outputs.final(".summary.json"));
  writeFileAtomic(outputs.stage(".summary.json"), runSummaryJson(job, r));
  outputs.commit();
}

std::string jobDigest(const Job& job, const std::string& hand_digest) {
  // every input that shapes the outputs: the job as read (path, name, parameters, scale, shake,
  // formats, seed), the hand's files (hand_digest) and the object's bytes (descriptor and mesh)
  std::ostringstream s;
  const RunOptions& run = job.run;
  s << "graspgen-job/1|" << GRASPGEN_VERSION << "|" << job.path << "|" << run.name << "|" << hand_digest << "|"
    << formatDouble(run.object_scale) << "|" << formatDouble(run.object_target_size) << "|seed=" << run.seed;
  for (const auto& [k, v] : job.parameters) s << "|" << k << "=" << v;
  s << "|shake=" << job.list.shake << "," << formatDouble(job.shake.mass) << "," << formatDouble(job.shake.max_torque) << ","
    << formatDouble(job.shake.squeeze_force) << "," << job.list.shake_keep;
  // the shake's protocol, where it is not the default (the digests of earlier jobs stay)
  if (job.shake.preset != "graspgen") s << "|shake.preset=" << job.shake.preset;
  if (job.shake.from_grasp) s << "|shake.from_grasp=1";
  if (job.shake.max_force != ShakeOptions{}.max_force) s << "|shake.max_force=" << formatDouble(job.shake.max_force);
  if (job.shake.fast) s << "|shake.fast=1";
  if (job.list.min_load_capacity > 0) s << "|min_load_capacity=" << formatDouble(job.list.min_load_capacity);
  if (job.list.target_grasps > 0) s << "|target_grasps=" << job.list.target_grasps << "," << job.list.max_frames;
  s << "|csv=" << run.formats.csv
    << "|yaml=" << run.formats.yaml << "|scenes=" << run.scene_exports;
  std::uint64_t h = fnv1a64(s.str());
  h = fnv1a64(readInputFile(run.object, "an object file", kMaxMeshBytes), h);
  if (isObjectSpecPath(run.object)) h = fnv1a64(readInputFile(readObjectSpec(run.object).mesh_path, "a mesh file", kMaxMeshBytes), h);
  return hex16(h);
}

namespace {

// the wall clock per stage (the rounds' quality and shake included) and the planner's thread
// seconds per stage
nlohmann::ordered_json secondsJson(const JobReport& r) {
  return {{"load_hand", r.models.seconds_hand},
          {"object_model", r.models.seconds_object},
          {"workspace", r.models.seconds_workspace},
          {"planning_wall", r.result.seconds},
          {"planning_cpu", r.result.cpu_seconds},
          {"robust_quality", r.seconds_quality + r.rounds.seconds_quality},
          {"shake", r.shake.seconds},
          {"write", r.seconds_write},
          {"total", r.seconds_total}};
}

nlohmann::ordered_json threadSecondsJson(const PlannerStats& s) {
  return {{"early_rejection", s.t_rejection}, {"contact_search", s.t_search}, {"finger_ik", s.t_ik},
          {"collision", s.t_collision},       {"contact_filters", s.t_filters}, {"stability", s.t_stability},
          {"motion", s.t_motion}};
}

// the written list's spread: distinct palm poses and the surface its contacts reach
void addDiversity(nlohmann::ordered_json& j, const JobReport& r) {
  // greedy cover of the written list in rank order (grasp_diversity.hpp): two grasps are the same
  // when their palm origins are within d and their palm orientations within the angle
  j["distinct"] = {{"within_10mm_10deg", distinctGrasps(r.list.grasps, 0.010, 10 * M_PI / 180)},
                   {"within_20mm_20deg", distinctGrasps(r.list.grasps, 0.020, 20 * M_PI / 180)}};
  // the surface the written contacts reach: the share of the object's samples within 10 mm of one
  std::vector<Vec3> surface;
  surface.reserve(r.models.object->samples.size());
  for (const SurfaceSample& sm : r.models.object->samples) surface.push_back(sm.p);
  const ContactCoverage cover = contactCoverage(r.list.grasps, surface, kCoverageRadius);
  j["coverage"] = {{"radius", kCoverageRadius}, {"surface_share", cover.surface_share}, {"contact_regions", cover.regions},
                   {"contacts", cover.contacts}};
}

}  // namespace

std::string runSummaryJson(const Job& job, const JobReport& r) {
  nlohmann::ordered_json j;
  j["program_version"] = GRASPGEN_VERSION;
  j["job"] = job.path;
  j["hand"] = r.models.hand->name;
  j["object"] = r.models.object_mesh;
  j["object_scale"] = r.models.object_scale;
  j["seed"] = job.run.seed;
  j["job_digest"] = r.job_digest;
  j["threads"] = r.result.threads;
  j["surface_samples"] = r.models.object->samples.size();
  j["sample_step"] = r.models.sample_step;
  nlohmann::ordered_json frames;
  frames["sampler"] = r.result.frames->kind();
  frames["frames"] = r.result.frames->size();
  for (const auto& [k, v] : r.result.frames->describe()) frames[k] = v;
  j["frames"] = frames;
  nlohmann::ordered_json counts;
  for (const auto& [k, v] : statCounts(r.result.stats)) counts[k] = v;
  counts["duplicates_removed"] = r.duplicates_removed;
  counts["thinned"] = r.thinned;
  counts["capped"] = r.capped;
  counts["below_min_epsilon"] = r.below_min_epsilon;
  if (job.list.min_load_capacity > 0) counts["below_min_load_capacity"] = r.below_min_load;
  if (r.shaken) {
    counts["shaken"] = r.shake.shaken;
    counts["shake_passed"] = r.shake.passed;
    counts["shake_failed"] = r.shake.failed;
    if (r.shake.replayed > 0) {  // grasps replayed from their motion; of those, pushed on the way in
      counts["shake_replayed"] = r.shake.replayed;
      counts["shake_pushed"] = r.shake.pushed;
    }
  }
  counts["written"] = r.list.grasps.size();
  j["counts"] = counts;
  addDiversity(j, r);
  j["short_list_reason"] = shortListReason(r, kShortList);
  if (r.rounds.rounds > 0)
    j["rounds"] = {{"rounds", r.rounds.rounds}, {"frames", r.rounds.frames}, {"target_grasps", job.list.target_grasps},
                   {"kept", r.rounds.kept}, {"reached", r.rounds.reached}, {"stop", r.rounds.stop}};
  // frames that reached the filters, by fingers placed and by contacts left (last bin: 5 or more)
  j["fingers_placed_histogram"] = r.result.stats.placed_histogram;
  j["contacts_histogram"] = r.result.stats.contact_histogram;
  std::vector<nlohmann::ordered_json> spheres;
  for (size_t f = 0; f < r.models.workspace->fingers.size(); ++f)
    spheres.push_back({{"finger", r.models.hand->fingers[f].name},
                       {"spheres", r.models.workspace->fingers[f].spheres.size()}});
  j["workspace_spheres"] = spheres;
  // per finger, over the frames that reached it: contact (passing the filters), filtered, at rest
  std::vector<nlohmann::ordered_json> fingers;
  const auto& fst = r.result.stats.fingers;
  for (size_t f = 0; f < r.models.hand->fingers.size(); ++f) {
    const FingerStats s = f < fst.size() ? fst[f] : FingerStats{};
    fingers.push_back({{"finger", r.models.hand->fingers[f].name}, {"searched", s.searched},
                       {"contact", s.contact}, {"filtered", s.filtered}, {"at_rest", s.at_rest}});
  }
  j["fingers"] = fingers;
  j["seconds"] = secondsJson(r);
  j["thread_seconds"] = threadSecondsJson(r.result.stats);
  j["outputs"] = r.outputs;
  // every file the outputs depend on (a Makefile's dependencies: scripts/dataset)
  std::vector<std::string> inputs{fs::absolute(job.path).lexically_normal().string(), r.models.hand->yaml_path, r.models.hand->urdf_path};
  for (const auto& m : r.models.hand->mesh_files) inputs.push_back(fs::absolute(m).lexically_normal().string());
  inputs.push_back(job.run.object);
  if (r.models.object_mesh != job.run.object) inputs.push_back(r.models.object_mesh);
  j["inputs"] = inputs;
  // paths are bytes: one that is not UTF-8 is written with U+FFFD for its invalid bytes (JSON
  // holds text only), never an exception after the whole run
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void exportGraspScene(const std::string& path, const JobModels& models, const Grasp& g) {
  const HandModel& hand = *models.hand;
  HandData data = makeHandData(hand);
  forwardKinematics(hand, data, namedJointValues(hand, hand.q_rest, g.joints));
  PlyMesh scene;
  auto add = [&](const TriangleMesh& m, std::array<std::uint8_t, 3> c) {
    PlyMesh pm;
    pm.vertices = m.vertices;
    pm.triangles = m.triangles;
    appendMesh(scene, pm, c);
  };
  add(models.object->mesh, {190, 190, 190});
  add(handMesh(hand, data, g.X_OP), {70, 110, 220});
  for (const FingerContact& f : g.fingers) {
    if (!f.in_contact) continue;
    Pose X = Pose::Identity();
    X.translation() = f.p_O;
    add(makeIcosphere(0.003, 1).transformed(X), {230, 40, 40});
  }
  writePly(path, scene);
}

}  // namespace graspgen
