// Finger IK figures per shipped finger: solve rate, worst error and mean time per call, for the
// closed form (Auto) and the numeric solver, on 10,000 targets from FK of random configurations.
// usage: bench_finger_ik [HAND.yaml ...] [--targets N]
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "graspgen/hand/finger_ik.hpp"

int main(int argc, char** argv) {
  using namespace graspgen;
  std::vector<std::string> hands;
  int targets = 10000;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--targets") == 0 && i + 1 < argc) targets = std::atoi(argv[++i]);
    else hands.push_back(argv[i]);
  }
  if (hands.empty()) hands = {std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml", std::string(GRASPGEN_SOURCE_DIR) + "/hands/barrett/hand.yaml"};
  std::printf("%-10s %-10s %-9s %9s %11s %12s\n", "hand", "finger", "solver", "solved %", "worst (m)", "us per call");
  for (const auto& path : hands) {
    const auto H = loadHand(path);
    for (size_t f = 0; f < H->fingers.size(); ++f)
      for (FingerIKMethod m : {FingerIKMethod::Auto, FingerIKMethod::Numeric}) {
        const FingerIKStats s = measureFingerIK(*H, static_cast<int>(f), targets, m, 42 + f);
        const char* name = m == FingerIKMethod::Numeric ? "numeric" : (H->fingers[f].ik.closed_form ? "closed" : "auto/num");
        std::printf("%-10s %-10s %-9s %9.2f %11.2e %12.2f\n", H->name.c_str(), H->fingers[f].name.c_str(), name,
                    100.0 * s.solved / std::max(1, s.targets), s.worst_error, 1e6 * s.mean_seconds);
      }
  }
  return 0;
}
