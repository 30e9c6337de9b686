#include "graspgen/job/job_runner.hpp"

// The job's shake and load floor: the stages a densifying job's rounds (dense_rounds.hpp) and the
// list's stages (finishJob) share.
#include <algorithm>

#include "graspgen/physics/shake.hpp"

namespace graspgen {

std::size_t removeBelowLoadCapacity(std::vector<Grasp>& grasps, double min_load_capacity) {
  if (!(min_load_capacity > 0)) return 0;
  const size_t before = grasps.size();
  grasps.erase(std::remove_if(grasps.begin(), grasps.end(),
                              [&](const Grasp& g) { return g.holding.load_capacity < min_load_capacity; }),
               grasps.end());
  return before - grasps.size();
}

JobShake makeJobShake(const Job& job, const JobModels& models, const std::atomic<bool>* cancel) {
  JobShake s;
  s.options = shakeOptions(job);
  if (!s.options.preset_friction) s.options.torsional_friction = models.torsional_friction;  // derived from the hand, as the planner's
  s.options.cancel = cancel;
  checkShakeOptions(s.options, job.path);
  s.model = makeShakeModel(models.hand, *models.object, s.options.mass, s.options.link_mass);
  return s;
}

std::vector<ShakeOutcome> shakeCached(const JobShake& shake, const std::vector<Grasp>& grasps,
                                      std::map<std::uint64_t, ShakeOutcome>& cache) {
  std::vector<Grasp> todo;
  for (const Grasp& g : grasps)
    if (!cache.count(g.frame_index)) todo.push_back(g);
  const std::vector<ShakeOutcome> fresh = shakeGrasps(*shake.model, todo, shake.options);
  for (size_t i = 0; i < todo.size(); ++i) cache[todo[i].frame_index] = fresh[i];
  std::vector<ShakeOutcome> out;
  out.reserve(grasps.size());
  for (const Grasp& g : grasps) out.push_back(cache.at(g.frame_index));
  return out;
}

}  // namespace graspgen
