// graspgen merge OUT PART... [--threads N] [--quiet]: the shards of one job -> its ranked lists
#include <CLI/CLI.hpp>
#include <iostream>

#include "common/command.hpp"
#include "graspgen/job/job_part.hpp"

namespace {

struct MergeArgs {
  std::string out;
  std::vector<std::string> parts;
  std::string threads;
  bool quiet = false;
};

int merge(const MergeArgs& a) {
  const int threads = a.threads.empty() ? 1 : int(graspgen::app::flagInteger("--threads", a.threads, 0, 1024));
  const graspgen::JobReport r = graspgen::mergeJobParts(a.parts, a.out, threads);
  if (!a.quiet)
    std::cerr << "graspgen merge: " << a.parts.size() << " parts, " << r.result.stats.frames << " frames, "
              << r.result.grasps.size() << " planned grasps -> " << r.list.grasps.size() << " written, " << r.seconds_total
              << " s\n";
  std::cout << "wrote:\n";
  for (const auto& o : r.outputs) std::cout << "  " << o << "\n";
  return 0;
}

graspgen::app::Register reg({"merge", "rank the union of a job's shard parts into its lists (as the unsharded run)", [](CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  app.add_option("out", a->out, "output folder of the merged lists")->required();
  app.add_option("parts", a->parts, "every part file of the job (NAME.part-K-of-N), once each")->required();
  app.add_option("--threads", a->threads, "worker threads of the ranking stages (0 = all cores)");
  app.add_flag("--quiet", a->quiet, "no summary on stderr");
  return [a] { return merge(*a); };
}});

}  // namespace
