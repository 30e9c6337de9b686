#pragma once
// The offline planner (paper Fig. 1, Alg. 2): for every grasp frame, fingers placed one by one
// (thumb first) on surface points found by intersecting workspace spheres with the contact point
// tree, then contact filters, force closure and ranking.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graspgen/grasp/planner_options.hpp"
#include "graspgen/grasp/surface_frames.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

struct ObjectModel;
struct HandModel;
struct HandWorkspace;

// how one finger fared over the frames that reached it (Alg. 2 runs finger by finger)
struct FingerStats {
  std::uint64_t searched = 0;   // frames where the finger looked for a contact
  std::uint64_t contact = 0;    // ... and got one that passes the filters
  std::uint64_t filtered = 0;   // ... got only contacts the filters drop (the finger keeps them)
  std::uint64_t at_rest = 0;    // ... got none and stayed at rest
};

// what each stage removed; all counts are sums over frames (identical for any thread count)
struct PlannerStats {
  std::uint64_t frames = 0;
  std::uint64_t rejected_early = 0;       // thumb workspace spheres touch no surface point (3.2)
  std::uint64_t palm_collisions = 0;      // palm, or a link no finger moves, in collision or buried
  std::uint64_t candidates = 0;           // surface points tried as a fingertip contact
  std::uint64_t ik_failures = 0;
  std::uint64_t finger_object_collisions = 0;
  std::uint64_t finger_finger_collisions = 0;
  std::uint64_t buried_links = 0;         // a link inside the object (FCL meshes are hollow)
  std::uint64_t fingers_placed = 0;       // fingers that reached a contact
  std::uint64_t closing_sweeps = 0;       // closing motions of fingers with < 3 free joints
  std::uint64_t fingers_at_rest = 0;      // fingers with no contact, left stretched
  std::uint64_t rest_finger_collisions = 0;  // frames dropped because a resting finger collides
  std::uint64_t filtered_force_ellipsoid = 0;
  std::uint64_t filtered_sharp_edge = 0;
  std::uint64_t too_few_contacts = 0;     // frames with fewer than min_contacts after filtering
  std::uint64_t with_min_contacts = 0;    // frames reaching the stability test
  std::uint64_t not_force_closure = 0;
  std::uint64_t force_closure = 0;        // grasps kept (force closure, and a way in when motions are planned)
  // the motion stage (grasp/motion/plan_motion.hpp): force-closure grasps dropped for want of a
  // free way in or out, and the farthest part that failed for each (they sum to no_way_in)
  std::uint64_t no_way_in = 0;
  std::uint64_t motion_no_pregrasp = 0;       // no posture clear by the clearance, in place or backed off
  std::uint64_t motion_closing_blocked = 0;   // the closing touches the object or the hand itself
  std::uint64_t motion_approach_blocked = 0;  // the approach touches the object
  std::uint64_t motion_retreat_blocked = 0;   // no free way out (so no way in looked for)
  // frames reaching the filters, by number of fingers placed / contacts left after the filters
  std::array<std::uint64_t, 6> placed_histogram{}, contact_histogram{};  // index min(n, 5)
  std::vector<FingerStats> fingers;  // [fingers], planning order
  // thread-seconds spent per stage (summed over threads)
  double t_rejection = 0, t_search = 0, t_ik = 0, t_collision = 0, t_filters = 0, t_stability = 0, t_motion = 0;
  void add(const PlannerStats& o);
};

struct PlannerResult {
  std::vector<Grasp> grasps;  // ranked best first
  PlannerStats stats;
  std::shared_ptr<const GraspFrameSampler> frames;
  double seconds = 0;         // wall clock of planGrasps
  double cpu_seconds = 0;     // process CPU time (user + sys, every thread) of planGrasps: the
                              // figure for grasps per CPU second on a loaded machine
  int threads = 1;
};

// the frame sampler the options ask for
std::shared_ptr<const GraspFrameSampler> makeFrameSampler(const ObjectModel& object, const HandModel& hand, const HandWorkspace& workspace,
                                                          const PlannerOptions& options);

PlannerResult planGrasps(const ObjectModel& object, const HandModel& hand, const HandWorkspace& workspace,
                         const PlannerOptions& options);

// the planner's canonical order of its grasps: by frame index, then ranked (rankGrasps). A
// merge of shards (job/job_part.hpp) calls it on the union so the order equals the unsharded run's.
void orderPlannedGrasps(std::vector<Grasp>& grasps);

// the counters of PlannerStats by name, in a fixed order (summaries, shard part files)
const std::vector<std::pair<const char*, std::uint64_t PlannerStats::*>>& statCounters();
// names and values of the stats in that order (for summaries)
std::vector<std::pair<std::string, std::uint64_t>> statCounts(const PlannerStats& s);

}  // namespace graspgen
