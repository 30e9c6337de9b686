// bench_panda_ik: Franka Panda (7 DOF) IK on random reachable poses (FK images of random in-limit
// configurations, fixed seed): damped least squares alone (the fast first try), and DLS followed
// by the Ipopt refinement that spends the redundancy on the distance from the joint limits, and
// for comparison the classical alternative: null-space projected gradient descent of the same
// objective.
// For each: solve rate (pose within 1e-9 m / 1e-9 rad, joints within limits), mean and worst CPU
// time per pose, and the mean normalised joint-limit margin of the solutions
// (min over joints of min(q - lo, hi - q) / half-range: 0 at a limit, 1 at every centre) and the
// mean of the per-joint margins. Seed: the zero configuration clamped into the limits, as the
// selector does.
// usage: bench_panda_ik [POSES [MODES]]   (default 10,000 and 021: DLS, null-space, Ipopt)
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
  if (s.improved) std::printf("  refined %.1f %%", 100.0 * s.improved / n);
  if (s.ipopt_iterations) std::printf(", %.1f Ipopt iterations", double(s.ipopt_iterations) / n);
  std::printf("\n");
}

// the classical alternative to an NLP solver (Liegeois 1977): gradient descent of the same
// objective (ipopt_ik.hpp) projected into the Jacobian's null space, each step pulled back onto
// the pose by one DLS start, halved until the cost drops
bool nullSpaceDescent(const ArmModel& m, NumericIkData& dls, const Pose& X, Rng& rng, VecX& q) {
  ArmData d = makeArmData(m);
  NumericIkRequest one;
  one.max_starts = 1;
  NumericIkResult res;
  bool moved = false;
  VecX g(m.nq());
  for (int it = 0; it < 30; ++it) {
    forwardKinematics(m, d, q);
    flangeJacobian(m, d);
    const MatX& J = d.J;
    for (int i = 0; i < m.nq(); ++i) {
      const double half = 0.5 * (m.joints[i].upper - m.joints[i].lower), mid = 0.5 * (m.joints[i].upper + m.joints[i].lower);
      const double u = (q[i] - mid) * (q[i] - mid) / (half * half);
      g[i] = 4.0 * u * u * u * 2.0 * (q[i] - mid) / (half * half);
    }
    const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
    const VecX step = -(g - J.transpose() * JJt.ldlt().solve(J * g));
    if (!(step.norm() > 1e-12)) break;
    double t = 0.2 / step.cwiseAbs().maxCoeff();
    const double f0 = jointLimitCost(m, q);
    bool ok = false;
    for (int h = 0; h < 6 && !ok; ++h, t *= 0.5) {
      VecX qt = q + t * step;
      if (!m.withinLimits(qt)) continue;
      numericIk(m, dls, X, qt, rng, one, res);
      ok = res.success && m.withinLimits(res.q) && jointLimitCost(m, res.q) < f0;
      if (ok) q = res.q;
    }
    if (!ok) break;
    moved = true;
  }
  return moved;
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
  // modes: 0 DLS, 2 DLS + null-space descent, 1 DLS + Ipopt
  const std::string modes = argc > 2 ? argv[2] : "021";
  for (char c : modes) {
    const int mode = c - '0';
    if (mode < 0 || mode > 2) continue;
    const bool refine = mode == 1;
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
      if (res.success && mode == 2) s.improved += nullSpaceDescent(*arm, dls, X, rng, q);
      const double dt = cpuSeconds() - t0;
      s.seconds += dt;
      s.worst = std::max(s.worst, dt);
      if (!res.success || !verified(X, q)) continue;
      ++s.solved;
      s.margin += jointLimitMargin(*arm, q);
      s.joint_margin += meanJointMargin(*arm, q);
    }
    print(mode == 1 ? "DLS + Ipopt (limit margin)" : mode == 2 ? "DLS + null-space descent" : "DLS (damped least squares)", s, n);
  }
  return 0;
}
