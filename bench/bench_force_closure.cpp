// Speed of the stability test (section 3.6.2) and of the SO(3) grid (section 3.1).
// Prints microseconds per call for evaluateGrasp (3 and 4 contacts, m = 8), the LP alone and
// the hull alone, and the time to generate the 5256-rotation prefix. Single thread.
#include <chrono>
#include <cstdio>
#include <vector>

#include "graspgen/core/rng.hpp"
#include "graspgen/grasp/force_closure.hpp"
#include "graspgen/grasp/grasp_quality.hpp"
#include "graspgen/grasp/so3_grid.hpp"

using namespace graspgen;

namespace {

using Clock = std::chrono::steady_clock;

// random grasps on a sphere of radius 5 cm, normals tilted up to 0.5 rad (about half close)
std::vector<std::vector<ContactPoint>> makeGrasps(int n, int contacts, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::vector<ContactPoint>> g(n);
  for (auto& grasp : g)
    for (int i = 0; i < contacts; ++i) {
      const Vec3 p = 0.05 * rng.unitVector();
      const Vec3 axis = p.normalized().cross(rng.unitVector()).normalized();
      grasp.push_back({p, Eigen::AngleAxisd(rng.uniform(0, 0.5), axis) * p.normalized()});
    }
  return g;
}

template <class F>
double microsecondsPerCall(int n, F&& f) {
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) f(i);
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
}

}  // namespace

int main() {
  WrenchOptions o;
  o.mu = 0.5;
  o.cone_edges = 8;
  o.lambda = 0.05;
  const int n = 4000;
  std::printf("bench_force_closure: %d random grasps per row, mu %.2f, m %d, one thread\n", n, o.mu,
              o.cone_edges);
  for (int contacts : {3, 4}) {
    const auto grasps = makeGrasps(n, contacts, 100 + contacts);
    std::vector<MatX> W;
    for (const auto& g : grasps) W.push_back(wrenchMatrix(contactWrenches(g, o)));
    int closure = 0;
    const double t_eval = microsecondsPerCall(n, [&](int i) { closure += evaluateGrasp(grasps[i], o).force_closure; });
    volatile double sink = 0;
    const double t_lp = microsecondsPerCall(n, [&](int i) { sink = sink + forceClosureLP(W[i]).lp_value; });
    const double t_hull = microsecondsPerCall(n, [&](int i) { sink = sink + ferrariCannyL1(W[i]).epsilon; });
    std::printf("  %d contacts (%d wrenches): evaluateGrasp %.1f us (%.0f%% closure), LP alone %.1f us, "
                "hull alone %.1f us\n", contacts, contacts * o.cone_edges, t_eval, 100.0 * closure / n, t_lp, t_hull);
  }
  IncrementalSO3Grid grid;
  const int reps = 20;
  std::size_t total = 0;
  const double t_grid = microsecondsPerCall(reps, [&](int) { total += grid.prefix(5256).size(); });
  std::printf("  SO(3) grid: prefix(5256) in %.3f ms (%.3f us per rotation)\n", t_grid / 1000.0,
              t_grid / 5256.0);
  return total == static_cast<std::size_t>(reps) * 5256 ? 0 : 1;
}
