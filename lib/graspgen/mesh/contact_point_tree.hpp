#pragma once
// The contact point tree (paper 3.3, Fig. 2): the root is the smallest axis-aligned box holding
// all surface samples; a node is split in two along the largest side of its box, at the median
// point along that axis, until a node holds leaf_size points (1 in the paper). Nodes are stored
// flat; the point indices are permuted so every node owns a contiguous range. Queries are const:
// any number of threads may share a tree.
#include <cstdint>
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

// optional diagnostics of one query
struct TreeQueryStats {
  std::int64_t nodes_visited = 0;  // nodes whose box was tested
  std::int64_t points_tested = 0;  // point-in-sphere tests done
};

class ContactPointTree {
 public:
  struct Node {
    Aabb box;                   // smallest box of the node's points
    int begin = 0, end = 0;     // points index()[begin .. end)
    int left = -1, right = -1;  // children, -1 for a leaf
  };

  ContactPointTree() = default;
  // points: the sample positions (copied); leaf_size >= 1
  explicit ContactPointTree(std::vector<Vec3> points, int leaf_size = 1);

  // clears out, then appends the index of every point p with |p - c| <= r (a closed ball)
  void querySphere(const Vec3& c, double r, std::vector<int>& out) const;
  void querySphere(const Vec3& c, double r, std::vector<int>& out, TreeQueryStats& stats) const;
  // true when at least one point lies in the closed ball; stops at the first one
  bool anyInSphere(const Vec3& c, double r) const;
  bool anyInSphere(const Vec3& c, double r, TreeQueryStats& stats) const;

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<int>& index() const { return index_; }    // [n] point indices in tree order
  const std::vector<Vec3>& points() const { return points_; }  // [n] as given
  int leafSize() const { return leaf_size_; }
  int depth() const { return depth_; }

 private:
  int build(int begin, int end, int level);
  template <bool kAny>
  bool query(const Vec3& c, double r, std::vector<int>* out, TreeQueryStats* stats) const;
  std::vector<Vec3> points_;
  std::vector<int> index_;
  std::vector<Node> nodes_;
  int leaf_size_ = 1, depth_ = 0;
};

}  // namespace graspgen
