#include "graspgen/job/dense_rounds.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "graspgen/core/error.hpp"
#include "graspgen/grasp/frame_sampler.hpp"
#include "graspgen/grasp/load_capacity.hpp"
#include "graspgen/physics/shake.hpp"

namespace graspgen {
namespace {

// a count of the sampler's description (surface_points: chords used, chords: chords there are)
std::uint64_t described(const GraspFrameSampler& frames, const std::string& name) {
  for (const auto& [k, v] : frames.describe())
    if (k == name) return std::uint64_t(v);
  return 0;
}

// of a round's new grasps (measured here, in place): how many the list would write: past
// min_epsilon, and with the shake's keep those that held (shaken now; the verdicts are cached)
std::uint64_t keptOfRound(const Job& job, JobReport& r, std::vector<Grasp>& grasps, const std::optional<JobShake>& shake,
                          const std::atomic<bool>* cancel) {
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const auto t_quality = Clock::now();
  computeJobQuality(job, r.models, grasps, cancel);
  r.rounds.seconds_quality += since(t_quality);
  std::vector<Grasp> candidates;
  for (const Grasp& g : grasps)
    if (!(g.holding.has_quality && g.holding.epsilon_fine < job.list.min_epsilon)) candidates.push_back(g);
  if (job.list.ranking == Ranking::Holding && job.list.min_load_capacity > 0) {  // the list's floor, before the shake
    computeLoadCapacity(*r.models.hand, *r.models.object, candidates, loadCapacityOptions(job, r.models, cancel));
    removeBelowLoadCapacity(candidates, job.list.min_load_capacity);
  }
  if (!shake || !job.list.shake_keep) return candidates.size();
  const auto t_shake = Clock::now();
  std::uint64_t held = 0;
  for (const ShakeOutcome& o : shakeCached(*shake, candidates, r.shake_cache)) held += o.pass ? 1 : 0;
  r.rounds.seconds_shake += since(t_shake);
  return held;
}

// the round into the run's result: its frames are new, so its counts add up
void addRound(PlannerResult& all, PlannerResult&& round) {
  all.stats.add(round.stats);
  for (Grasp& g : round.grasps) all.grasps.push_back(std::move(g));
  all.frames = round.frames;
  all.seconds += round.seconds;
  all.cpu_seconds += round.cpu_seconds;
  all.threads = round.threads;
}

// the next round's frames: twice the chords while there are unused ones, else twice the passes;
// false when the frames would exceed max_frames
bool growFrames(PlannerOptions& po, const GraspFrameSampler& frames, std::uint64_t max_frames, std::string& stop) {
  const std::uint64_t used = described(frames, "surface_points"), there = described(frames, "chords");
  if (used == 0) {
    stop = "frames exhausted";
    return false;
  }
  SurfaceFrameOptions next = po.surface;
  if (used < there) next.points = std::min(2 * used, there);
  else next.passes *= 2;
  const std::uint64_t chords = std::min<std::uint64_t>(next.points, there);
  const double size = double(chords) * next.rolls * double(next.standoffs.size()) * double(next.passes);
  if (size > double(max_frames)) {
    stop = "max_frames";
    return false;
  }
  po.surface = next;
  po.frame_begin = frames.size();
  return true;
}

}  // namespace

void planDenseRounds(const Job& job, JobReport& r, const PlannerOptions& po_job, const std::atomic<bool>* cancel) {
  ensure(po_job.frames == FrameKind::Surface, "target_grasps needs surface frames");
  const ListOptions& L = job.list;
  std::optional<JobShake> shake;
  if (L.shake) shake = makeJobShake(job, r.models, cancel);
  PlannerOptions po = po_job;
  DenseRounds& d = r.rounds;
  d = DenseRounds{};
  std::uint64_t max_frames = 0;
  for (;;) {
    throwIfCancelled(cancel);
    PlannerResult round = planGrasps(*r.models.object, *r.models.hand, *r.models.workspace, po);
    if (d.rounds == 0)
      max_frames = L.max_frames > 0 ? std::uint64_t(L.max_frames) : std::min<std::uint64_t>(16 * round.frames->size(), kMaxFrames);
    d.kept += keptOfRound(job, r, round.grasps, shake, cancel);
    d.frames = round.frames->size();
    ++d.rounds;
    const std::shared_ptr<const GraspFrameSampler> frames = round.frames;
    addRound(r.result, std::move(round));
    if (d.kept >= std::uint64_t(L.target_grasps)) {
      d.reached = true;
      d.stop = "target";
      break;
    }
    if (!growFrames(po, *frames, max_frames, d.stop)) break;
  }
  orderPlannedGrasps(r.result.grasps);
}

}  // namespace graspgen
