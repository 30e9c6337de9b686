#include "graspgen/mesh/aabb_tree.hpp"

#include <algorithm>
#include <numeric>

namespace graspgen {

void AabbTree::build(const std::vector<Aabb>& boxes, int leaf_size) {
  nodes_.clear();
  order_.resize(boxes.size());
  std::iota(order_.begin(), order_.end(), 0);
  if (boxes.empty()) return;
  std::vector<Vec3> centres(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) centres[i] = boxes[i].centre();
  nodes_.reserve(2 * boxes.size());
  buildNode(boxes, centres, 0, static_cast<int>(boxes.size()), std::max(1, leaf_size));
}

int AabbTree::buildNode(const std::vector<Aabb>& boxes, const std::vector<Vec3>& centres, int begin, int end,
                        int leaf_size) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box, cbox;
  for (int i = begin; i < end; ++i) {
    box.extend(boxes[order_[i]]);
    cbox.extend(centres[order_[i]]);
  }
  nodes_[id].box = box;
  nodes_[id].begin = begin;
  nodes_[id].end = end;
  if (end - begin <= leaf_size) return id;
  int axis = 0;
  cbox.size().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  // ties broken by index so the tree is the same on every standard library
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
    const double ca = centres[a][axis], cb = centres[b][axis];
    return ca != cb ? ca < cb : a < b;
  });
  const int left = buildNode(boxes, centres, begin, mid, leaf_size);
  const int right = buildNode(boxes, centres, mid, end, leaf_size);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

}  // namespace graspgen
