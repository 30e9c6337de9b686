#include "graspgen/grasp/grasp_planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <mutex>
#include <optional>
#include <thread>

#include "graspgen/core/error.hpp"
#include "graspgen/core/parallel.hpp"
#include "graspgen/grasp/grasp_frames.hpp"
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/grasp/planner_stages.hpp"
#include "graspgen/grasp/strategies/pad_contacts.hpp"
#include "graspgen/grasp/ranking.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace graspgen {

void PlannerStats::add(const PlannerStats& o) {
  frames += o.frames; rejected_early += o.rejected_early; palm_collisions += o.palm_collisions;
  candidates += o.candidates; ik_failures += o.ik_failures;
  finger_object_collisions += o.finger_object_collisions; finger_finger_collisions += o.finger_finger_collisions;
  buried_links += o.buried_links; fingers_placed += o.fingers_placed; closing_sweeps += o.closing_sweeps; fingers_at_rest += o.fingers_at_rest;
  rest_finger_collisions += o.rest_finger_collisions; filtered_force_ellipsoid += o.filtered_force_ellipsoid;
  filtered_sharp_edge += o.filtered_sharp_edge; too_few_contacts += o.too_few_contacts;
  with_min_contacts += o.with_min_contacts; not_force_closure += o.not_force_closure; force_closure += o.force_closure;
  no_way_in += o.no_way_in; motion_no_pregrasp += o.motion_no_pregrasp; motion_closing_blocked += o.motion_closing_blocked;
  motion_approach_blocked += o.motion_approach_blocked; motion_retreat_blocked += o.motion_retreat_blocked;
  for (size_t i = 0; i < placed_histogram.size(); ++i) {
    placed_histogram[i] += o.placed_histogram[i];
    contact_histogram[i] += o.contact_histogram[i];
  }
  if (fingers.size() < o.fingers.size()) fingers.resize(o.fingers.size());
  for (size_t f = 0; f < o.fingers.size(); ++f) {
    fingers[f].searched += o.fingers[f].searched;
    fingers[f].contact += o.fingers[f].contact;
    fingers[f].filtered += o.fingers[f].filtered;
    fingers[f].at_rest += o.fingers[f].at_rest;
  }
  t_rejection += o.t_rejection; t_search += o.t_search; t_ik += o.t_ik; t_collision += o.t_collision;
  t_filters += o.t_filters; t_stability += o.t_stability; t_motion += o.t_motion;
}

const std::vector<std::pair<const char*, std::uint64_t PlannerStats::*>>& statCounters() {
  static const std::vector<std::pair<const char*, std::uint64_t PlannerStats::*>> kCounters = {
      {"frames", &PlannerStats::frames},
      {"rejected_early", &PlannerStats::rejected_early},
      {"palm_collisions", &PlannerStats::palm_collisions},
      {"candidates", &PlannerStats::candidates},
      {"ik_failures", &PlannerStats::ik_failures},
      {"finger_object_collisions", &PlannerStats::finger_object_collisions},
      {"finger_finger_collisions", &PlannerStats::finger_finger_collisions},
      {"buried_links", &PlannerStats::buried_links},
      {"fingers_placed", &PlannerStats::fingers_placed},
      {"closing_sweeps", &PlannerStats::closing_sweeps},
      {"fingers_at_rest", &PlannerStats::fingers_at_rest},
      {"rest_finger_collisions", &PlannerStats::rest_finger_collisions},
      {"filtered_force_ellipsoid", &PlannerStats::filtered_force_ellipsoid},
      {"filtered_sharp_edge", &PlannerStats::filtered_sharp_edge},
      {"too_few_contacts", &PlannerStats::too_few_contacts},
      {"with_min_contacts", &PlannerStats::with_min_contacts},
      {"not_force_closure", &PlannerStats::not_force_closure},
      {"force_closure", &PlannerStats::force_closure},
      {"no_way_in", &PlannerStats::no_way_in},
      {"motion_no_pregrasp", &PlannerStats::motion_no_pregrasp},
      {"motion_closing_blocked", &PlannerStats::motion_closing_blocked},
      {"motion_approach_blocked", &PlannerStats::motion_approach_blocked},
      {"motion_retreat_blocked", &PlannerStats::motion_retreat_blocked}};
  return kCounters;
}

std::vector<std::pair<std::string, std::uint64_t>> statCounts(const PlannerStats& s) {
  std::vector<std::pair<std::string, std::uint64_t>> out;
  for (const auto& [name, member] : statCounters()) out.emplace_back(name, s.*member);
  return out;
}

std::shared_ptr<const GraspFrameSampler> makeFrameSampler(const ObjectModel& object, const HandModel& hand, const HandWorkspace& workspace,
                                                          const PlannerOptions& options) {
  // pads: frames along the gripper's closing axis, centred between its pads
  const bool pads = options.contacts == ContactKind::Pads;
  if (options.frames == FrameKind::Grid)
    return std::make_shared<GridFrameSampler>(makeGraspFrameGrid(object.bounds, options.positions, options.orientations),
                                              pads ? padGraspAxis(hand).centre_P : workspace.grasp_centre_P);
  SurfaceFrameOptions so = options.surface;
  so.thumb_at_surface = options.contacts == ContactKind::Fingertips;
  if (pads) return std::make_shared<SurfaceFrameSampler>(object, hand, padGraspAxis(hand), so);
  return std::make_shared<SurfaceFrameSampler>(object, hand, workspace, so);
}

void orderPlannedGrasps(std::vector<Grasp>& grasps) {
  // canonical order before ranking: by frame index
  std::sort(grasps.begin(), grasps.end(), [](const Grasp& a, const Grasp& b) { return a.frame_index < b.frame_index; });
  rankGrasps(grasps);
}

PlannerResult planGrasps(const ObjectModel& object, const HandModel& hand, const HandWorkspace& workspace,
                         const PlannerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  ensure(workspace.fingers.size() == hand.fingers.size(), "workspace and hand disagree on fingers");
  PlannerResult result;
  result.frames = makeFrameSampler(object, hand, workspace, options);
  const std::uint64_t all = result.frames->size();
  ensure(options.shards >= 1 && options.shard < options.shards, "shard outside 0..shards-1");
  // this shard's frames from frame_begin on: the j-th is frame shard + (j0 + j) * shards
  const std::uint64_t j0 = options.frame_begin > options.shard ? (options.frame_begin - options.shard + options.shards - 1) / options.shards : 0;
  const std::uint64_t n_all = all > options.shard ? (all - options.shard + options.shards - 1) / options.shards : 0;
  const std::uint64_t n = n_all > j0 ? n_all - j0 : 0;
  const int threads = workerCount(options.threads, std::size_t(n));
  result.threads = threads;

  // frames are handed out in small chunks; each result lands in its frame's slot, so the merged
  // list is the same whatever the thread count
  std::vector<std::vector<Grasp>> per_thread(threads);
  std::vector<PlannerStats> stats(threads);
  std::atomic<std::uint64_t> next{0}, done{0}, found{0};
  std::mutex progress_mutex;
  constexpr std::uint64_t kChunk = 16;
  // what all threads share, derived once (the grasp axis, link and shape data, the strategy)
  const PlannerModel model = makePlannerModel(object, hand, workspace, options);
  // every thread's data is built here, one after the other: FCL's CollisionObject constructor
  // writes the shared geometry's bounding data (computeLocalAABB), so no thread may build one
  // while another reads that geometry
  std::vector<PlannerData> data;
  for (int t = 0; t < threads; ++t) data.push_back(makePlannerData(model));
  // the first exception of a thread is rethrown after the join; the others stop at their next chunk
  runThreads(threads, [&](int t, const std::atomic<bool>& stop) {
    PlannerData& d = data[t];
    while (!stop) {
      const std::uint64_t begin = next.fetch_add(kChunk);
      if (begin >= n) break;
      const std::uint64_t end = std::min(n, begin + kChunk);
      for (std::uint64_t j = begin; j < end; ++j) {
        throwIfCancelled(options.cancel);
        const std::uint64_t f = options.shard + (j0 + j) * options.shards;
        Grasp g;
        Vec3 target[2];  // the chord ends, when the frame has them
        const bool has_target = result.frames->contactTargets(f, target[0], target[1]);
        const FrameOutcome& outcome = planFrame(model, d, f, result.frames->palmPose(f), g, has_target ? target : nullptr);
        stats[t].add(outcome.counts);
        if (outcome.grasp) {
          per_thread[t].push_back(std::move(g));
          found.fetch_add(1);
        }
      }
      const std::uint64_t d = done.fetch_add(end - begin) + (end - begin);
      if (options.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(d, n, found.load());
      }
    }
  });
  for (int t = 0; t < threads; ++t) {
    result.stats.add(stats[t]);
    for (Grasp& g : per_thread[t]) result.grasps.push_back(std::move(g));
  }
  orderPlannedGrasps(result.grasps);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return result;
}

}  // namespace graspgen
