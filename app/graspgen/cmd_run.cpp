// graspgen [run] JOB.yaml [--threads N] [--seed S] [--out DIR] [--shard K/N] [--quiet]
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <iostream>

#include "common/command.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/job/job_part.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace {

struct RunArgs {
  std::string job;
  std::string threads, seed;  // as given: checked like the job's keys (whole numbers in range)
  std::string out;
  std::string shard;  // K/N: plan shard K of N and write a part file (graspgen merge joins them)
  bool quiet = false;
};

// "K/N" with 1 <= K <= N
std::pair<std::uint64_t, std::uint64_t> parseShard(const std::string& v) {
  const auto slash = v.find('/');
  if (slash == std::string::npos)
    throw graspgen::Error("", "--shard", "expected K/N (shard K of N, e.g. 2/4), got '" + v + "'", "give --shard K/N with 1 <= K <= N");
  const long long n = graspgen::app::flagInteger("--shard", v.substr(slash + 1), 1, 1000000);
  const long long k = graspgen::app::flagInteger("--shard", v.substr(0, slash), 1, n);
  return {std::uint64_t(k), std::uint64_t(n)};
}

int runShard(const graspgen::Job& job, const RunArgs& a) {
  const auto [k, n] = parseShard(a.shard);
  if (!a.quiet) std::cerr << "graspgen: job " << a.job << " (seed " << job.run.seed << "), shard " << k << "/" << n << "\n";
  const graspgen::ShardReport r = graspgen::runJobShard(job, k, n);
  if (!a.quiet)
    std::cerr << "graspgen: shard " << k << "/" << n << ": " << r.part.stats.frames << " of " << r.part.frames << " frames, "
              << r.part.grasps.size() << " planned grasps"
              << (r.skipped ? " (complete part of this job found: kept)" : "") << ", " << r.seconds_total << " s\n";
  std::cout << (r.skipped ? "up to date:\n  " : "wrote:\n  ") << r.part_path << "\n";
  return 0;
}


int run(const RunArgs& a) {
  graspgen::Job job = graspgen::readJob(a.job);
  if (!a.threads.empty()) job.run.threads = int(graspgen::app::flagInteger("--threads", a.threads, 0, 1024));
  if (!a.seed.empty()) job.run.seed = std::uint64_t(graspgen::app::flagInteger("--seed", a.seed, 0, 1LL << 62));
  if (!a.out.empty()) job.run.out_dir = std::filesystem::absolute(a.out).lexically_normal().string();
  if (!a.shard.empty()) return runShard(job, a);
  const bool show_progress = !a.quiet && ::isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  double last = -1.0;
  std::function<void(std::uint64_t, std::uint64_t, std::uint64_t)> progress = [&](std::uint64_t done, std::uint64_t total,
                                                                                std::uint64_t found) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el - last < 0.1 && done < total) return;  // about ten updates a second
    last = el;
    const double rate = done / std::max(el, 1e-9);
    std::fprintf(stderr, "\r  frames %llu/%llu  grasps %llu  %.0f frames/s  ETA %.0f s   ",
                 (unsigned long long)done, (unsigned long long)total, (unsigned long long)found, rate,
                 done < total ? (total - done) / std::max(rate, 1e-9) : 0.0);
  };
  // per finger, of the frames that reached it: contact / filtered only / at rest
  auto fingerLine = [](const graspgen::JobReport& rep) {
    std::string line = "  fingers (contact/filtered/rest of frames reaching them):";
    const auto& fs = rep.result.stats.fingers;
    for (size_t f = 0; f < fs.size() && f < rep.models.hand->fingers.size(); ++f)
      line += " " + rep.models.hand->fingers[f].name + " " + std::to_string(fs[f].contact) + "/" +
              std::to_string(fs[f].filtered) + "/" + std::to_string(fs[f].at_rest) + " of " +
              std::to_string(fs[f].searched);
    return line + "\n";
  };
  if (!a.quiet) std::cerr << "graspgen: job " << a.job << " (seed " << job.run.seed << ")\n";
  const graspgen::JobReport r = graspgen::runJob(job, show_progress ? progress : nullptr);
  if (show_progress) std::cerr << "\r" << std::string(78, ' ') << "\r";
  const auto& s = r.result.stats;
  if (!a.quiet) {
    std::cerr << "graspgen: " << r.models.hand->name << " on " << r.models.object_mesh << ": "
              << r.models.object->samples.size() << " surface samples, " << s.frames << " frames\n"
              << "  frames " << s.frames << " -> past early rejection " << s.frames - s.rejected_early
              << " -> palm free " << s.frames - s.rejected_early - s.palm_collisions << " -> >= min contacts "
              << s.with_min_contacts << " -> force closure " << s.force_closure + s.no_way_in
              << (s.no_way_in > 0 ? " -> with a way in " + std::to_string(s.force_closure) : std::string()) << " -> written "
              << r.list.grasps.size() << "\n"
              << "  candidates " << s.candidates << " (IK failed " << s.ik_failures << ", closing sweeps "
              << s.closing_sweeps << "), finger collisions "
              << s.finger_object_collisions + s.finger_finger_collisions << ", buried " << s.buried_links
              << ", filtered: force ellipsoid " << s.filtered_force_ellipsoid << ", sharp edge "
              << s.filtered_sharp_edge << "\n"
              << fingerLine(r) << "  " << r.result.threads << " thread(s), planning " << r.result.seconds << " s (CPU " << r.result.cpu_seconds << " s), total "
              << r.seconds_total << " s\n";
    if (!r.models.workspace->cache_warning.empty()) std::cerr << "graspgen: warning: " << r.models.workspace->cache_warning << "\n";
    for (const auto& note : r.models.hand->notes) std::cerr << "graspgen: note: " << note << "\n";
    if (r.list.grasps.empty()) std::cerr << "graspgen: no grasp written: " << graspgen::emptyListReason(r) << "\n";
  }
  std::cout << "wrote:\n";
  for (const auto& o : r.outputs) std::cout << "  " << o << "\n";
  const size_t top = std::min<size_t>(5, r.list.grasps.size());
  if (top) std::cout << "top grasps (rank, frame, contacts, curvature quality, epsilon):\n";
  for (size_t i = 0; i < top; ++i) {
    const auto& g = r.list.grasps[i];
    std::cout << "  " << g.rank << "  frame " << g.frame_index << "  " << g.contact_count << " contacts  "
              << g.curvature_quality << "  " << g.epsilon << "\n";
  }
  return 0;
}

graspgen::app::Register reg({"run", "plan the grasp list of a job (the default command)", [](CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  app.add_option("job", a->job, "job file (YAML)")->required();
  app.add_option("--threads", a->threads, "worker threads (0 = all cores); overrides the job");
  app.add_option("--seed", a->seed, "random seed; overrides the job");
  app.add_option("--out", a->out, "folder for every output of the run; overrides the job");
  app.add_option("--shard", a->shard, "K/N: plan only shard K of N (frames f with f mod N = K-1) into NAME.part-K-of-N; "
                 "graspgen merge ranks the parts' union");
  app.add_flag("--quiet", a->quiet, "no progress or summary on stderr");
  return [a] { return run(*a); };
}});

}  // namespace
