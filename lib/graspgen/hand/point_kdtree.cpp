#include "graspgen/hand/point_kdtree.hpp"

#include <algorithm>
#include <limits>

namespace graspgen {

PointKdTree::PointKdTree(std::vector<Vec3> points) : points_(std::move(points)) {
  if (!points_.empty()) build(0, static_cast<int>(points_.size()), 0);
}

int PointKdTree::build(int begin, int end, int depth) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{begin, end});
  if (end - begin <= 8 || depth > 60) return id;  // leaf
  Aabb box;
  for (int i = begin; i < end; ++i) box.extend(points_[static_cast<size_t>(i)]);
  int axis = 0;
  box.size().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(points_.begin() + begin, points_.begin() + mid, points_.begin() + end,
                   [axis](const Vec3& a, const Vec3& b) { return a[axis] < b[axis]; });
  nodes_[static_cast<size_t>(id)].axis = axis;
  nodes_[static_cast<size_t>(id)].split = points_[static_cast<size_t>(mid)][axis];
  const int l = build(begin, mid, depth + 1);
  const int r = build(mid, end, depth + 1);
  nodes_[static_cast<size_t>(id)].left = l;
  nodes_[static_cast<size_t>(id)].right = r;
  return id;
}

void PointKdTree::search(int id, const Vec3& p, double& best) const {
  const Node& n = nodes_[static_cast<size_t>(id)];
  if (n.axis < 0) {
    for (int i = n.begin; i < n.end; ++i) best = std::min(best, (points_[static_cast<size_t>(i)] - p).squaredNorm());
    return;
  }
  const double d = p[n.axis] - n.split;
  const int near = d < 0 ? n.left : n.right, far = d < 0 ? n.right : n.left;
  search(near, p, best);
  if (d * d < best) search(far, p, best);
}

double PointKdTree::nearestSquaredDistance(const Vec3& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (!nodes_.empty()) search(0, p, best);
  return best;
}

}  // namespace graspgen
