#pragma once
// Collision of the hand's shapes with the object mesh: the answers of fcl::collide(shape, FCL's
// BVHModel<OBBRSS> of the mesh), contacts and their order included, without FCL's tree. That
// tree has a node of 256 bytes per triangle and another per split (a 1.3M-triangle mesh: 670 MB
// and 6-7 s of CPU to fit); this one keeps FCL's triangle order (the order its traversal meets
// them, which decides the contacts kept under a contact cap) in a box tree of a few triangles
// per leaf, and runs FCL's own leaf test and narrow phase on each triangle it reaches:
//  - order: FCL's build is replayed (its covariance, axes and mean split), without fitting and
//    storing a bounding volume per node;
//  - pruning: a node is skipped when FCL's oriented box of the shape misses a box that contains
//    the oriented box FCL fits to each of its triangles, so every triangle FCL's leaf test would
//    pass is reached;
//  - leaf: FCL's box of the single triangle, FCL's overlap test, then the solver's
//    shapeTriangleIntersect, as FCL's mesh-shape traversal does.
// Shapes this does not cover (meshes, planes, cost requests, the GJK solver of FCL's own) go to
// FCL's BVHModel, built on first use. A mesh shape (a link given as STL or DAE) is a
// BVHModel<OBBRSS>, and FCL collides two BVH models only when their node types match (any other
// pair it answers with 0 contacts and a line on stderr): meshes always meet an OBBRSS tree of the
// object, and any other geometry type FCL cannot pair is an Error, never 0 contacts.
// The lean tree pays at query time what FCL's tree stores (an oriented box fitted to each triangle
// it reaches, inside loose leaf boxes): the planner ran 4x slower on the 2k-triangle mug with it.
// So a mesh of up to kFclTreeTriangles triangles (FCL's tree: at most ~100 MB) is queried through
// FCL's own tree, built here; the lean tree is for the larger ones. Both give FCL's answers.
// FCL's tree here has OBB nodes, not OBBRSS: the same tree and traversal (FCL fits and splits an
// OBBRSS by its OBB part and tests overlap on it), but the shape's box then comes in closed form
// instead of a fit to its vertices on every call (Barrett link contacts ~11 % faster).
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>

#include <memory>
#include <mutex>
#include <vector>

#include "graspgen/mesh/object_model.hpp"

namespace graspgen {

class ObjectCollision {
 public:
  static constexpr int kFclTreeTriangles = 200'000;
  // reads mesh on every query: mesh must outlive this and stay where it is
  // fcl_tree_triangles: up to this many triangles, FCL's own tree answers (tests set 0 to query
  // the lean tree on small meshes)
  explicit ObjectCollision(const TriangleMesh& mesh, int fcl_tree_triangles = kFclTreeTriangles);
  ObjectCollision(const ObjectCollision&) = delete;
  ObjectCollision& operator=(const ObjectCollision&) = delete;

  // the mesh's box, as FCL's CollisionObject of the mesh has it (object frame)
  const fcl::AABBd& aabb() const { return aabb_; }
  // fcl::collide(&shape, mesh at the identity, request, result): the same contacts in the same
  // order (each contact's o1, the mesh, is null). Thread-safe.
  std::size_t collide(const fcl::CollisionObjectd& shape, const fcl::CollisionRequestd& request,
                      fcl::CollisionResultd& result) const;
  // fcl::distance from the shape to the mesh through FCL's OBBRSS tree (built on first use): the
  // least distance, <= 0 when they touch. Thread-safe. (The motion stage's clearances: shapes
  // that are neither spheres nor clear by their bounding ball.)
  double distance(const fcl::CollisionObjectd& shape) const;
  // FCL's triangle order (FCL's primitive_indices after its build), for tests
  const std::vector<unsigned>& fclOrder() const { return order_; }

 private:
  struct Node {
    Vec3 lo, hi;         // contains the FCL box of every triangle below
    int right = -1;      // the left child is the next node; -1: a leaf
    int begin = 0, end = 0;  // leaf: order_[begin .. end)
  };
  int buildNode(const std::vector<fcl::Triangle>& tris, int begin, int end, bool ours, int depth);
  template <class Shape>
  std::size_t collideShape(const Shape& s, const fcl::Transform3d& X_OS, const fcl::CollisionRequestd& request,
                           fcl::CollisionResultd& result) const;
  std::size_t collideFcl(const fcl::CollisionObjectd& shape, const fcl::CollisionRequestd& request,
                         fcl::CollisionResultd& result) const;
  const fcl::CollisionObjectd& rssTree() const;  // FCL's BVHModel<OBBRSS> of the mesh, built on first use

  const TriangleMesh& mesh_;
  fcl::AABBd aabb_;
  std::vector<unsigned> order_;  // [nt] triangles in FCL's order
  std::vector<Node> nodes_;      // depth first, node 0 the root
  int depth_ = 0;                // of nodes_
  bool fcl_tree_ = false;  // the mesh is small: every query goes to FCL's tree (built at construction)
  std::unique_ptr<const fcl::CollisionObjectd> obb_object_;  // that tree, OBB nodes (small meshes only)
  // made once: a CollisionObject's constructor writes its geometry's bounding data, which other
  // threads' queries read
  mutable std::once_flag rss_once_;
  mutable std::unique_ptr<const fcl::CollisionObjectd> rss_object_;  // OBBRSS nodes: meshes, and FCL's answers on large meshes
};

}  // namespace graspgen
