#include "graspgen/grasp/grasp_frames.hpp"

#include <cmath>

#include "graspgen/core/error.hpp"
#include "graspgen/grasp/so3_grid.hpp"

namespace graspgen {
namespace {

Eigen::Vector3i countsForStep(const Vec3& size, double h) {
  Eigen::Vector3i n;
  for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::lround(size[k] / h)));
  return n;
}

}  // namespace

Pose GraspFrameGrid::frame(std::uint64_t f) const {
  ensure(f < size(), "grasp frame index out of range");
  Pose X = Pose::Identity();
  X.linear() = orientations[f % orientations.size()].toRotationMatrix();
  X.translation() = positions_O[f / orientations.size()];
  return X;
}

GraspFrameGrid makeGraspFrameGrid(const Aabb& box, std::uint64_t positions, std::uint64_t orientations) {
  ensure(!box.empty() && positions > 0 && orientations > 0, "grasp frame grid needs a box and counts");
  GraspFrameGrid g;
  const Vec3 size = box.size().cwiseMax(1e-9);
  // scan steps from coarse to fine; keep the count closest to the asked one (first found on ties)
  double h0 = std::cbrt(size.prod() / double(positions));
  // a flat or thin box: axes shorter than the step get one cell and the step comes from the
  // others (else a flat mesh's near-zero side makes the step tiny and the count explode)
  for (int pass = 0; pass < 2; ++pass) {
    double prod = 1.0;
    int dims = 0;
    for (int k = 0; k < 3; ++k)
      if (size[k] >= h0) { prod *= size[k]; ++dims; }
    if (dims == 0 || dims == 3) break;
    h0 = std::pow(prod / double(positions), 1.0 / dims);
  }
  long long best_err = -1;
  for (int i = -200; i <= 200; ++i) {
    const double h = h0 * std::pow(1.01, i);
    const Eigen::Vector3i n = countsForStep(size, h);
    const long long err = std::llabs(static_cast<long long>(n.cast<long long>().prod()) - static_cast<long long>(positions));
    if (best_err < 0 || err < best_err) { best_err = err; g.counts = n; g.step = h; }
  }
  const Vec3 cell = size.cwiseQuotient(g.counts.cast<double>());
  for (int ix = 0; ix < g.counts.x(); ++ix)
    for (int iy = 0; iy < g.counts.y(); ++iy)
      for (int iz = 0; iz < g.counts.z(); ++iz)
        g.positions_O.push_back(box.lo + cell.cwiseProduct(Vec3(ix + 0.5, iy + 0.5, iz + 0.5)));
  g.orientations = IncrementalSO3Grid().prefix(orientations);
  return g;
}

Pose palmPose(const Pose& X_OG, const Vec3& c_P) {
  Pose X_GP = Pose::Identity();
  X_GP.translation() = -c_P;
  return X_OG * X_GP;
}

}  // namespace graspgen
