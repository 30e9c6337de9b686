#pragma once
// A bounding-volume hierarchy of axis-aligned boxes over arbitrary primitives (triangles, edge
// segments), stored flat. Queries are templates taking the primitive test as a function, so the
// same tree serves ray crossing counts, closest points and nearest segments. Read-only after
// build: any number of threads may query one tree.
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

struct AabbTreeNode {
  Aabb box;
  int left = -1, right = -1;  // children (both -1 for a leaf)
  int begin = 0, end = 0;     // leaf: primitives order[begin .. end)
};

class AabbTree {
 public:
  // builds over the primitive boxes (median split of box centres along the widest axis)
  void build(const std::vector<Aabb>& boxes, int leaf_size = 4);
  bool empty() const { return nodes_.empty(); }
  const std::vector<AabbTreeNode>& nodes() const { return nodes_; }
  const std::vector<int>& order() const { return order_; }

  // depth-first visit: enter(box) -> bool decides whether to open a node; leaf(i) is called for
  // every primitive i of an entered leaf; leaf returning true stops the whole visit
  template <class Enter, class Leaf>
  void visit(Enter&& enter, Leaf&& leaf) const {
    if (nodes_.empty()) return;
    int stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const AabbTreeNode& n = nodes_[stack[--top]];
      if (!enter(n.box)) continue;
      if (n.left < 0) {
        for (int i = n.begin; i < n.end; ++i)
          if (leaf(order_[i])) return;
      } else {
        stack[top++] = n.right;
        stack[top++] = n.left;
      }
    }
  }

  // best-first search for a minimum: bound(box) is a lower bound of the value over the box,
  // value(i, best) the value of primitive i (it may update its own record of the argmin); best
  // holds the current minimum on entry (+inf to start) and on exit
  template <class Bound, class Value>
  void minimize(Bound&& bound, Value&& value, double& best) const {
    if (nodes_.empty()) return;
    struct Item { int node; double lb; };
    Item stack[kMaxDepth];
    int top = 0;
    stack[top++] = {0, bound(nodes_[0].box)};
    while (top > 0) {
      const Item it = stack[--top];
      if (it.lb >= best) continue;
      const AabbTreeNode& n = nodes_[it.node];
      if (n.left < 0) {
        for (int i = n.begin; i < n.end; ++i) {
          const double v = value(order_[i], best);
          if (v < best) best = v;
        }
        continue;
      }
      const double bl = bound(nodes_[n.left].box), br = bound(nodes_[n.right].box);
      // push the farther child first so the nearer one is opened next
      if (bl <= br) {
        if (br < best) stack[top++] = {n.right, br};
        if (bl < best) stack[top++] = {n.left, bl};
      } else {
        if (bl < best) stack[top++] = {n.left, bl};
        if (br < best) stack[top++] = {n.right, br};
      }
    }
  }

 private:
  // median splits give depth <= log2(n) + 1, and a depth-first stack holds at most depth + 1
  // entries: 128 covers any primitive count that fits in memory
  static constexpr int kMaxDepth = 128;
  int buildNode(const std::vector<Aabb>& boxes, const std::vector<Vec3>& centres, int begin, int end, int leaf_size);
  std::vector<AabbTreeNode> nodes_;
  std::vector<int> order_;
};

}  // namespace graspgen
