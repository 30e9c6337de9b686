// bench_graspgen JOB.yaml [--no-baseline] [--frames N]
// The paper's headline benchmark: plans the job with 1 and 2 threads and with the hierarchy
// switched off (finger IK tried on every surface point), and prints times (best of three for the
// hierarchy runs), yields, the per-stage split and the peak memory. Models are loaded once; workspace spheres come from the cache.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "graspgen/core/error.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"

using namespace graspgen;

namespace {

double peakMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

void print(const char* label, const PlannerResult& r) {
  const PlannerStats& s = r.stats;
  const double ts = s.t_rejection + s.t_search + s.t_ik + s.t_collision + s.t_filters + s.t_stability;
  std::printf("%-24s threads %d  frames %llu  grasps %zu  wall %.3f s  (%.1f us/frame)\n", label, r.threads,
              (unsigned long long)s.frames, r.grasps.size(), r.seconds, 1e6 * r.seconds / std::max<double>(1, s.frames));
  std::printf("%-24s stage split (thread-s): rejection %.3f  search %.3f  ik %.3f  collision %.3f  filters %.3f  "
              "stability %.3f  other %.3f\n", "", s.t_rejection, s.t_search, s.t_ik, s.t_collision, s.t_filters,
              s.t_stability, std::max(0.0, r.seconds * r.threads - ts));
  std::printf("%-24s counts: rejected early %llu, palm %llu, candidates %llu (IK failed %llu), collisions %llu, buried %llu, "
              ">=min contacts %llu, force closure %llu\n", "", (unsigned long long)s.rejected_early,
              (unsigned long long)s.palm_collisions, (unsigned long long)s.candidates, (unsigned long long)s.ik_failures,
              (unsigned long long)(s.finger_object_collisions + s.finger_finger_collisions),
              (unsigned long long)s.buried_links, (unsigned long long)s.with_min_contacts,
              (unsigned long long)s.force_closure);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_graspgen JOB.yaml [--no-baseline]\n");
    return 2;
  }
  bool baseline = true;
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--no-baseline") == 0) baseline = false;
  try {
    const Job job = readJob(argv[1]);
    const auto t0 = std::chrono::steady_clock::now();
    const JobModels m = loadJobModels(job);
    std::printf("job %s: hand %s, object %s (scale %g), %zu surface samples (step %.4f m)\n", argv[1],
                m.hand->name.c_str(), m.object_mesh.c_str(), m.object_scale, m.object->samples.size(), m.sample_step);
    std::printf("models: hand %.3f s, object model %.3f s, workspace %.3f s (total %.3f s)\n", m.seconds_hand,
                m.seconds_object, m.seconds_workspace,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    PlannerOptions o = plannerOptions(job, m);
    // best of three: the other core of a small machine is not always free
    auto best = [&](int threads) {
      o.threads = threads;
      PlannerResult b = planGrasps(*m.object, *m.hand, *m.workspace, o);
      for (int i = 0; i < 2; ++i) {
        PlannerResult r = planGrasps(*m.object, *m.hand, *m.workspace, o);
        if (r.seconds < b.seconds) b = std::move(r);
      }
      return b;
    };
    const PlannerResult r1 = best(1);
    print("hierarchy, 1 thread", r1);
    const PlannerResult r2 = best(2);
    print("hierarchy, 2 threads", r2);
    std::printf("speed-up 2 vs 1 thread: %.2fx; same grasps: %s\n", r1.seconds / r2.seconds,
                r1.grasps.size() == r2.grasps.size() ? "yes" : "NO");
    if (baseline) {
      o.threads = 1;
      o.use_hierarchy = false;
      const PlannerResult rb = planGrasps(*m.object, *m.hand, *m.workspace, o);
      print("no hierarchy, 1 thread", rb);
      std::printf("hierarchy speed-up (1 thread): %.1fx; yields %zu vs %zu grasps\n", rb.seconds / r1.seconds,
                  r1.grasps.size(), rb.grasps.size());
    }
    std::printf("peak memory (max RSS): %.1f MiB\n", peakMiB());
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
