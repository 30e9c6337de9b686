#pragma once
// Point membership in a finger's workspace spheres (paper 3.4), in O(1) for most points: a voxel
// grid over the spheres' bounding box where each voxel is wholly inside one sphere, outside all of
// them, or lists the spheres that reach into it. The answer is that of testing every sphere with
// |p - c|^2 <= r^2: a voxel is called inside or outside only with a margin far above rounding.
#include <cstdint>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/hand/finger_workspace.hpp"

namespace graspgen {

class SphereUnion {
 public:
  SphereUnion() = default;
  // cells per axis at most max_cells (the longest side of the spheres' box gets that many)
  explicit SphereUnion(const std::vector<WorkspaceSphere>& spheres, int max_cells = 24);
  bool contains(const Vec3& p) const;

 private:
  static constexpr std::int32_t kOutside = -1, kInside = -2;
  std::vector<WorkspaceSphere> spheres_;
  Vec3 lo_ = Vec3::Zero();
  double inv_cell_ = 0;
  int n_[3] = {0, 0, 0};
  // per voxel: kOutside, kInside, or the start of its sphere list in lists_ (ended by -1)
  std::vector<std::int32_t> cell_;
  std::vector<std::int32_t> lists_;
  bool testAll(const Vec3& p, std::int32_t start) const;
};

}  // namespace graspgen
