#pragma once
// A static 3-D k-d tree for nearest-neighbour distances (Algorithm 1: interior point -> envelope).
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

class PointKdTree {
 public:
  explicit PointKdTree(std::vector<Vec3> points);  // builds the tree (median splits)
  // squared distance from p to the nearest point (+inf when empty)
  double nearestSquaredDistance(const Vec3& p) const;
  size_t size() const { return points_.size(); }

 private:
  struct Node { int begin, end, left = -1, right = -1, axis = -1; double split = 0; };
  int build(int begin, int end, int depth);
  void search(int node, const Vec3& p, double& best) const;
  std::vector<Vec3> points_;  // reordered so that each node holds a contiguous range
  std::vector<Node> nodes_;
};

}  // namespace graspgen
