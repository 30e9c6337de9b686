#include "graspgen/hand/sphere_union.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspgen {
namespace {

// a voxel is whole inside or outside a sphere only with this much room (relative to the radius):
// rounding in |p - c|^2 <= r^2 is ~1e-16 relative, so the verdict of every point stays the test's
constexpr double kMargin = 1e-9;

}  // namespace

SphereUnion::SphereUnion(const std::vector<WorkspaceSphere>& spheres, int max_cells) : spheres_(spheres) {
  if (spheres_.empty()) return;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const WorkspaceSphere& s : spheres_) {
    lo = lo.cwiseMin(s.centre_P - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.centre_P + Vec3::Constant(s.radius));
  }
  const double cell = std::max((hi - lo).maxCoeff() / double(std::max(1, max_cells)), 1e-9);
  // a hundredth of a cell of room on every side: a point on a sphere's extreme is inside the grid
  lo -= Vec3::Constant(0.01 * cell);
  hi += Vec3::Constant(0.01 * cell);
  lo_ = lo;
  inv_cell_ = 1.0 / cell;
  for (int k = 0; k < 3; ++k) n_[k] = std::max(1, int(std::ceil((hi[k] - lo[k]) * inv_cell_)));
  cell_.assign(size_t(n_[0]) * n_[1] * n_[2], kOutside);
  for (int x = 0; x < n_[0]; ++x)
    for (int y = 0; y < n_[1]; ++y)
      for (int z = 0; z < n_[2]; ++z) {
        // the voxel's box, widened a little: points on its faces land in either neighbour
        const Vec3 b_lo = lo_ + cell * Vec3(x, y, z) - Vec3::Constant(kMargin * cell);
        const Vec3 b_hi = b_lo + Vec3::Constant(cell * (1 + 2 * kMargin));
        std::int32_t& v = cell_[(size_t(x) * n_[1] + y) * n_[2] + z];
        const size_t start = lists_.size();
        for (size_t i = 0; i < spheres_.size() && v != kInside; ++i) {
          const WorkspaceSphere& s = spheres_[i];
          const double near2 = (s.centre_P.cwiseMax(b_lo).cwiseMin(b_hi) - s.centre_P).squaredNorm();
          if (near2 > s.radius * s.radius * (1 + kMargin)) continue;  // misses the voxel
          // the farthest corner within the sphere: every point of the voxel is
          const Vec3 far = (b_lo - s.centre_P).cwiseAbs().cwiseMax((b_hi - s.centre_P).cwiseAbs());
          if (far.squaredNorm() < s.radius * s.radius * (1 - kMargin)) v = kInside;
          else lists_.push_back(std::int32_t(i));
        }
        if (v == kInside) lists_.resize(start);
        else if (lists_.size() > start) {
          lists_.push_back(-1);
          v = std::int32_t(start);
        }
      }
}

bool SphereUnion::testAll(const Vec3& p, std::int32_t start) const {
  for (size_t k = size_t(start); lists_[k] >= 0; ++k) {
    const WorkspaceSphere& s = spheres_[size_t(lists_[k])];
    if ((p - s.centre_P).squaredNorm() <= s.radius * s.radius) return true;
  }
  return false;
}

bool SphereUnion::contains(const Vec3& p) const {
  if (cell_.empty()) return false;
  const Vec3 g = (p - lo_) * inv_cell_;
  if (!(g.minCoeff() >= 0)) return false;  // below the box (or NaN)
  const int x = int(g.x()), y = int(g.y()), z = int(g.z());
  if (x >= n_[0] || y >= n_[1] || z >= n_[2]) return false;
  const std::int32_t v = cell_[(size_t(x) * n_[1] + y) * n_[2] + z];
  return v == kInside || (v >= 0 && testAll(p, v));
}

}  // namespace graspgen
