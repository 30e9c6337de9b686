#include "graspgen/mesh/contact_point_tree.hpp"

#include <algorithm>
#include <numeric>

#include "graspgen/core/error.hpp"

namespace graspgen {

ContactPointTree::ContactPointTree(std::vector<Vec3> points, int leaf_size)
    : points_(std::move(points)), leaf_size_(leaf_size) {
  if (leaf_size < 1)
    throw Error("", "leaf_size", "expected a leaf size >= 1, got " + std::to_string(leaf_size), "use 1 (the paper) or 8");
  index_.resize(points_.size());
  std::iota(index_.begin(), index_.end(), 0);
  if (points_.empty()) return;
  nodes_.reserve(2 * points_.size() / static_cast<std::size_t>(leaf_size_) + 1);
  build(0, static_cast<int>(points_.size()), 1);
}

int ContactPointTree::build(int begin, int end, int level) {
  depth_ = std::max(depth_, level);
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box;
  for (int i = begin; i < end; ++i) box.extend(points_[index_[i]]);
  nodes_[id].box = box;
  nodes_[id].begin = begin;
  nodes_[id].end = end;
  if (end - begin <= leaf_size_) return id;
  int axis = 0;
  box.size().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  // ties broken by index: the same tree on every platform
  std::nth_element(index_.begin() + begin, index_.begin() + mid, index_.begin() + end, [&](int a, int b) {
    const double pa = points_[a][axis], pb = points_[b][axis];
    return pa != pb ? pa < pb : a < b;
  });
  const int left = build(begin, mid, level + 1);
  const int right = build(mid, end, level + 1);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

template <bool kAny>
bool ContactPointTree::query(const Vec3& c, double r, std::vector<int>* out, TreeQueryStats* stats) const {
  if (nodes_.empty() || !(r >= 0.0)) return false;
  const double r2 = r * r;
  // depth-first: a median-split tree has depth <= log2(n) + 1, the stack holds <= depth + 1
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  std::int64_t visited = 0, tested = 0;
  bool found = false;
  while (top > 0 && !found) {
    const Node& n = nodes_[stack[--top]];
    ++visited;
    if (n.box.squaredDistance(c) > r2) continue;
    if constexpr (!kAny) {
      // the whole box inside the ball: take every point without testing it
      const Vec3 far = (c - n.box.lo).cwiseAbs().cwiseMax((n.box.hi - c).cwiseAbs());
      if (far.squaredNorm() <= r2) {
        out->insert(out->end(), index_.begin() + n.begin, index_.begin() + n.end);
        continue;
      }
    }
    if (n.left < 0) {
      for (int i = n.begin; i < n.end; ++i) {
        ++tested;
        if ((points_[index_[i]] - c).squaredNorm() <= r2) {
          if constexpr (kAny) { found = true; break; }
          else out->push_back(index_[i]);
        }
      }
      continue;
    }
    stack[top++] = n.right;
    stack[top++] = n.left;
  }
  if (stats) { stats->nodes_visited += visited; stats->points_tested += tested; }
  return found;
}

void ContactPointTree::querySphere(const Vec3& c, double r, std::vector<int>& out) const {
  out.clear();
  query<false>(c, r, &out, nullptr);
}
void ContactPointTree::querySphere(const Vec3& c, double r, std::vector<int>& out, TreeQueryStats& stats) const {
  out.clear();
  query<false>(c, r, &out, &stats);
}
bool ContactPointTree::anyInSphere(const Vec3& c, double r) const { return query<true>(c, r, nullptr, nullptr); }
bool ContactPointTree::anyInSphere(const Vec3& c, double r, TreeQueryStats& stats) const {
  return query<true>(c, r, nullptr, &stats);
}

}  // namespace graspgen
