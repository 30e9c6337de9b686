// Quick IK figures for hand-info and the benchmark: targets from FK, solve rate and mean time.
#include <chrono>

#include "graspgen/core/rng.hpp"
#include "graspgen/hand/finger_ik.hpp"

namespace graspgen {

FingerIKStats measureFingerIK(const HandModel& M, int f, int targets, FingerIKMethod method, std::uint64_t seed) {
  Rng rng(seed);
  HandData d = makeHandData(M);
  std::vector<Vec3> pts;
  for (int i = 0; i < targets; ++i) {
    VecX q = M.q_rest;
    for (int a : M.fingers[static_cast<size_t>(f)].joints) q[a] = rng.uniform(M.q_lower[a], M.q_upper[a]);
    fingerForwardKinematics(M, d, q, f);
    pts.push_back(fingertipCentre(M, d, f));
  }
  FingerIKStats s;
  s.targets = targets;
  FingerIKRequest req;
  req.method = method;
  const auto t0 = std::chrono::steady_clock::now();
  for (const Vec3& p : pts) {
    VecX q = M.q_rest;
    const FingerIKResult r = solveFingerIK(M, d, f, p, q, req);
    if (r.reached) {
      ++s.solved;
      s.worst_error = std::max(s.worst_error, r.error);
    }
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.mean_seconds = targets > 0 ? sec / targets : 0;
  return s;
}

}  // namespace graspgen
