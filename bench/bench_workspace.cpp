// Workspace spheres (Algorithm 1) per shipped finger: build time, sphere count and radii,
// coverage, soundness; then the cache: first run (compute + write) and second run (load).
// usage: bench_workspace [HAND.yaml ...]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "graspgen/hand/finger_workspace.hpp"

int main(int argc, char** argv) {
  using namespace graspgen;
  using clock = std::chrono::steady_clock;
  std::vector<std::string> hands(argv + 1, argv + argc);
  if (hands.empty()) hands = {std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml", std::string(GRASPGEN_SOURCE_DIR) + "/hands/barrett/hand.yaml"};
  const std::string cache = (std::filesystem::temp_directory_path() / "graspgen_bench_workspace").string();
  std::filesystem::remove_all(cache);
  std::printf("%-8s %-8s %6s %7s %7s %8s %8s %9s %4s %8s\n", "hand", "finger", "spheres", "r_max", "r_min", "cover %", "sound %", "build s", "dim", "W");
  for (const auto& path : hands) {
    const auto H = loadHand(path);
    WorkspaceOptions o;
    for (size_t f = 0; f < H->fingers.size(); ++f) {
      const auto t0 = clock::now();
      const FingerWorkspace w = buildFingerWorkspace(*H, static_cast<int>(f), o);
      const double s = std::chrono::duration<double>(clock::now() - t0).count();
      std::printf("%-8s %-8s %6zu %7.4f %7.4f %8.1f %8.1f %9.3f %4d %8d\n", H->name.c_str(), H->fingers[f].name.c_str(), w.spheres.size(),
                  w.spheres.empty() ? 0.0 : w.spheres.front().radius, w.spheres.empty() ? 0.0 : w.spheres.back().radius, 100 * w.coverage,
                  100 * w.soundness, s, w.dimension, w.interior_points);
    }
    o.cache_dir = cache;
    const auto t1 = clock::now();
    buildHandWorkspace(*H, o);
    const auto t2 = clock::now();
    const auto again = buildHandWorkspace(*H, o);
    const auto t3 = clock::now();
    std::printf("%-8s whole hand: computed + cached %.3f s, loaded from cache %.4f s (%s)\n", H->name.c_str(),
                std::chrono::duration<double>(t2 - t1).count(), std::chrono::duration<double>(t3 - t2).count(), again->from_cache ? "hit" : "MISS");
  }
  std::filesystem::remove_all(cache);
  return 0;
}
