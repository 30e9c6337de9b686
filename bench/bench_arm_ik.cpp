// bench_arm_ik: UR5 IK solve rate and mean time on 10,000 random reachable poses (FK images of
// random in-limit configurations, fixed seed), closed form and numeric (zero seed).
// Reference (TRAC-IK README, 1e-5 tolerance): UR5 KDL 16.5 % / 4.21 ms, TRAC-IK 99.17 % / 0.37 ms.
#include <chrono>
#include <cstdio>
#include <string>

#include "graspgen/select/arm_ik.hpp"

using namespace graspgen;
using Clock = std::chrono::steady_clock;

int main() {
  const std::string urdf = std::string(GRASPGEN_SOURCE_DIR) + "/config/robots/ur5/ur5.urdf";
  const auto arm = loadArm(urdf, "base_link", "tool0");
  const int n = 10000;
  std::vector<Pose> poses;
  {
    ArmData fk = makeArmData(*arm);
    Rng rng(2012);
    for (int k = 0; k < n; ++k) {
      VecX q(6);
      for (int i = 0; i < 6; ++i) q[i] = rng.uniform(arm->joints[i].lower, arm->joints[i].upper);
      forwardKinematics(*arm, fk, q);
      poses.push_back(flangePose(fk));
    }
  }
  std::printf("UR5, %d random reachable poses (seed 2012)\n", n);

  {  // closed form, all branches
    const UrDh dh;
    UrIkResult res;
    int solved = 0, branches = 0;
    const auto t0 = Clock::now();
    for (const Pose& X : poses) {
      urInverse(dh, X, UrIkRequest{}, res);
      solved += res.count > 0;
      branches += res.count;
    }
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
    std::printf("closed form (all branches): solved %.2f %%, mean %.2f us per pose, %.2f branches\n",
                100.0 * solved / n, us, double(branches) / n);
  }
  for (double tol : {1e-5, 1e-9}) {  // numeric, one solution from a zero seed
    NumericIkData data = makeNumericIkData(*arm);
    NumericIkRequest req;
    req.position_tolerance = req.rotation_tolerance = tol;
    NumericIkResult res;
    Rng rng(100);
    int solved = 0;
    long starts = 0;
    double worst_us = 0;
    const auto t0 = Clock::now();
    for (const Pose& X : poses) {
      const auto a = Clock::now();
      numericIk(*arm, data, X, VecX::Zero(6), rng, req, res);
      worst_us = std::max(worst_us, std::chrono::duration<double, std::micro>(Clock::now() - a).count());
      solved += res.success;
      starts += res.starts;
    }
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
    std::printf("numeric LM (tolerance %.0e): solved %.2f %%, mean %.1f us per pose, worst %.0f us, "
                "%.2f starts per pose\n", tol, 100.0 * solved / n, us, worst_us, double(starts) / n);
  }
  return 0;
}
