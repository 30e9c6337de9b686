// graspselect: the online phase (Saut & Sidobre 2012, 3.7): pick a reachable, collision-free
// grasp from a graspgen list for a mobile manipulator in a scene.
//   graspselect SELECT.yaml [--threads N] [--seed S] [--out DIR] [--quiet]
//   graspselect --keys: the selection file's keys as a Markdown table (docs/selection-reference.md)
// Exit codes: 0 done (also when no solution exists: the summary says why), 2 bad input,
// 1 internal failure.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "common/command.hpp"
#include "graspgen/core/output_set.hpp"
#include "graspgen/select/select_keys.hpp"
#include "graspgen/select/select_run.hpp"

int main(int argc, char** argv) {
  graspgen::installSignalCleanup();  // SIGINT/SIGTERM remove staged outputs and temporaries
  CLI::App app("graspselect " GRASPGEN_VERSION ": reachable, collision-free grasps for a mobile manipulator",
               "graspselect");
  std::string selection, out;
  std::string threads, seed;  // checked as whole numbers in range (graspgen::app::flagInteger)
  bool quiet = false;
  app.add_option("SELECT.yaml", selection, "selection file (see config/mug_select.yaml)")->required();
  app.add_option("--threads", threads, "worker threads (0 = every core; default: the file's)");
  app.add_option("--seed", seed, "base-sampling seed (default: the file's)");
  app.add_option("--out", out, "put every output into this folder");
  app.add_flag("--quiet", quiet, "print nothing but errors");
  // a callback runs before CLI11 checks that SELECT.yaml is given (as --help does)
  app.add_flag_callback("--keys", [] {
    std::cout << graspgen::selectKeyTable();
    throw CLI::Success();
  }, "print the selection file's keys as a Markdown table (docs/selection-reference.md) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return graspgen::app::guarded([&] {
    graspgen::SelectOverrides ov;
    if (!threads.empty()) ov.threads = int(graspgen::app::flagInteger("--threads", threads, 0, 1024));
    if (!seed.empty()) ov.seed = std::uint64_t(graspgen::app::flagInteger("--seed", seed, 0, 1LL << 62));
    if (!out.empty()) ov.out_dir = std::filesystem::absolute(out).lexically_normal().string();
    const graspgen::SelectRunReport r = graspgen::runSelection(selection, ov);
    const auto& S = r.result.summary;
    if (!quiet) {
      std::cerr << "graspselect: " << selection << " (seed " << r.job.seed << ", " << S.threads << " thread(s))\n"
                << "  bases " << S.bases_sampled << " (" << S.bases_in_collision << " in collision), grasps "
                << S.grasps_tried << " (" << S.grasps_hand_in_collision << " hand in collision), base/grasp pairs "
                << S.candidates << " (" << S.unreachable << " unreachable), IK branches " << S.ik_branches
                << " (" << S.joint_limits << " outside limits), configurations checked " << S.configurations
                << ", collision-free " << S.valid << "\n";
      if (S.seconds_to_first >= 0)
        std::fprintf(stderr, "  %.3f s total (%.3f s CPU), first solution after %.3f s (%.3f s CPU)\n", S.seconds_total,
                     S.cpu_seconds_total, S.seconds_to_first, S.cpu_seconds_to_first);
      else
        std::fprintf(stderr, "  %.3f s total (%.3f s CPU), no solution\n", S.seconds_total, S.cpu_seconds_total);
      for (const auto& f : r.outputs) std::cerr << "  wrote " << f << "\n";
    }
    if (r.result.solutions.empty())
      std::cerr << "graspselect: " << r.message << "\n";
    else if (!quiet)
      std::cerr << "graspselect: " << r.message << "\n";
    return 0;
  });
}
