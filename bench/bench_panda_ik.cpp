// bench_panda_ik: Franka Panda (7 DOF) IK on random reachable poses (FK images of random in-limit
// configurations, fixed seed): damped least squares alone (the fast first try), and DLS followed
// by the Ipopt refinement that spends the redundancy on the distance from the joint limits.
// For each: solve rate (pose within 1e-9 m / 1e-9 rad, joints within limits), mean and worst CPU
// time per pose, and the mean normalised joint-limit margin of the solutions
// (min over joints of min(q - lo, hi - q) / half-range: 0 at a limit, 1 at every centre) and the
// mean of the per-joint margins. Seed: the zero configuration clamped into the limits, as the
// selector does.
// usage: bench_panda_ik [POSES]   (default 10,000)
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

#include "graspgen/select/arm_ik.hpp"
#include "graspgen/select/ipopt_ik.hpp"

using namespace graspgen;

namespace {

double cpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

double meanJointMargin(const ArmModel& m, const VecX& q) {
  double s = 0;
  for (int i = 0; i < m.nq(); ++i) {
    const double half = 0.5 * (m.joints[i].upper - m.joints[i].lower);
    s += std::min(q[i] - m.joints[i].lower, m.joints[i].upper - q[i]) / half;
  }
  return s / m.nq();
}

struct Stats {
  int solved = 0, improved = 0;
  double seconds = 0, worst = 0, margin = 0, joint_margin = 0;
  long ipopt_iterations = 0;
};

void print(const char* name, const Stats& s, int n) {
  std::printf("%-28s solved %6.2f %%  mean %8.1f us  worst %8.0f us  min-joint margin %.4f  "
              "mean-joint margin %.4f",
              name, 100.0 * s.solved / n, 1e6 * s.seconds / n, 1e6 * s.worst, s.margin / std::max(1, s.solved),
              s.joint_margin / std::max(1, s.solved));
  if (s.ipopt_iterations) std::printf("  refined %.1f %%, %.1f Ipopt iterations", 100.0 * s.improved / n, double(s.ipopt_iterations) / n);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::stoi(argv[1]) : 10000;
  const std::string urdf = std::string(GRASPGEN_SOURCE_DIR) + "/config/robots/panda/panda.urdf";
  const auto arm = loadArm(urdf, "panda_link0", "panda_link8");
  std::vector<Pose> poses;
  {
    ArmData fk = makeArmData(*arm);
    Rng rng(2012);
    for (int k = 0; k < n; ++k) {
      VecX q(arm->nq());
      for (int i = 0; i < arm->nq(); ++i) q[i] = rng.uniform(arm->joints[i].lower, arm->joints[i].upper);
      forwardKinematics(*arm, fk, q);
      poses.push_back(flangePose(fk));
    }
  }
  std::printf("Panda, %d random reachable poses (seed 2012), CPU time per pose\n", n);
  const VecX seed = VecX::Zero(arm->nq());
  NumericIkRequest dls_request;
  ArmData check = makeArmData(*arm);
  auto verified = [&](const Pose& X, const VecX& q) {
    forwardKinematics(*arm, check, q);
    const Pose& F = flangePose(check);
    return arm->withinLimits(q) && (F.translation() - X.translation()).norm() <= 1e-9 &&
           Eigen::AngleAxisd(F.linear().transpose() * X.linear()).angle() <= 1e-9 * 1.01;
  };
  for (bool refine : {false, true}) {
    NumericIkData dls = makeNumericIkData(*arm);
    IpoptIkData ipopt;
    if (refine) ipopt = makeIpoptIkData(*arm);
    NumericIkResult res;
    Rng rng(100);
    Stats s;
    for (const Pose& X : poses) {
      const double t0 = cpuSeconds();
      numericIk(*arm, dls, X, seed, rng, dls_request, res);
      VecX q = res.q;
      if (res.success && refine) {
        const IpoptIkResult r = refineIk(*arm, ipopt, dls, X, dls_request, rng, q);
        s.improved += r.improved;
        s.ipopt_iterations += r.iterations;
      }
      const double dt = cpuSeconds() - t0;
      s.seconds += dt;
      s.worst = std::max(s.worst, dt);
      if (!res.success || !verified(X, q)) continue;
      ++s.solved;
      s.margin += jointLimitMargin(*arm, q);
      s.joint_margin += meanJointMargin(*arm, q);
    }
    print(refine ? "DLS + Ipopt (limit margin)" : "DLS (damped least squares)", s, n);
  }
  return 0;
}
