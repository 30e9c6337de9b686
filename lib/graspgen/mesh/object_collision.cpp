#include "graspgen/mesh/object_collision.hpp"

#include <fcl/geometry/bvh/detail/BV_fitter.h>
#include <fcl/geometry/bvh/detail/BV_splitter.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/ellipsoid.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/geometry/shape/utility.h>
#include <fcl/math/geometry.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/core/error.hpp"

namespace graspgen {
namespace {

// FCL splits its tree down to single triangles; ours stops at this many per leaf (fewer nodes,
// a few more leaf tests)
constexpr int kLeafTriangles = 4;

// a box around the oriented box FCL fits to one triangle: that box's points project on each of
// its axes within the corners' range, which is at most the longest edge L, so they lie within
// sqrt(3) L of any corner; 1.75 L, plus 10 um, leaves room far above the 1e-6 padding of FCL's
// box overlap test
void fclLeafBoxBound(const Vec3& a, const Vec3& b, const Vec3& c, Vec3& lo, Vec3& hi) {
  const double L = std::sqrt(std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()}));
  const double r = 1.75 * L + 1e-5;
  lo = a.cwiseMin(b).cwiseMin(c).array() - r;
  hi = a.cwiseMax(b).cwiseMax(c).array() + r;
}

fcl::OBBd boxAsObb(const Vec3& lo, const Vec3& hi) {
  fcl::OBBd o;
  o.axis.setIdentity();
  o.To = 0.5 * (lo + hi);
  o.extent = 0.5 * (hi - lo);
  return o;
}

}  // namespace

ObjectCollision::ObjectCollision(const TriangleMesh& mesh, int fcl_tree_triangles) : mesh_(mesh) {
  for (const Vec3& v : mesh.vertices) aabb_ += v;  // as BVHModel::computeLocalAABB
  const int nt = static_cast<int>(mesh.triangles.size());
  if (nt == 0) return;
  if (nt <= fcl_tree_triangles) {
    fcl_tree_ = true;
    // OBB nodes: the OBBRSS build's tree exactly (FCL fits an OBBRSS by its OBB part, splits on
    // the OBB axes and tests overlap on the OBB part only), so the same triangles in the same
    // order; but the shape's box comes in closed form, not fitted to its vertices on every call
    obb_object_ = std::make_unique<const fcl::CollisionObjectd>(makeBvhModel<fcl::OBBd>(mesh_));
    return;
  }
  // FCL's index triples (its functions read them), for the build only
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& f : mesh.triangles) tris.emplace_back(f[0], f[1], f[2]);
  order_.resize(mesh.triangles.size());
  for (int t = 0; t < nt; ++t) order_[t] = static_cast<unsigned>(t);
  nodes_.reserve(mesh.triangles.size());  // about 0.7 per triangle; the pages not used cost no memory
  buildNode(tris, 0, nt, true, 0);
}

// replays BVHModel::recursiveBuildTree over order_[begin, end): the split of FCL's fitted box
// (its axes from the covariance of the triangles, the mean of the centroids along the first),
// computed by FCL's own functions, so that order_ ends as FCL's primitive_indices. Our nodes
// (ours: make one here) stop at kLeafTriangles; FCL's recursion goes on to single triangles,
// which still orders them. Returns our node, or -1.
int ObjectCollision::buildNode(const std::vector<fcl::Triangle>& tris, int begin, int end, bool ours, int depth) {
  const int n = end - begin;
  int id = -1;
  if (ours) {
    depth_ = std::max(depth_, depth);
    id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    nodes_[id].begin = begin;
    nodes_[id].end = end;
  }
  if (n > 1) {
    auto* vertices = const_cast<fcl::Vector3d*>(mesh_.vertices.data());
    auto* triangles = const_cast<fcl::Triangle*>(tris.data());
    unsigned* idx = order_.data() + begin;
    // FitImpl<OBBRSS>: the axes; ComputeRuleMeanImpl<OBBRSS>: the split; then FCL's partition
    fcl::OBBRSSd bv;
    fcl::Matrix3d M, E;
    fcl::Vector3d s;
    fcl::getCovariance<double>(vertices, nullptr, triangles, idx, n, M);
    fcl::eigen_old(M, s, E);
    fcl::axisFromEigen(E, s, bv.obb.axis);
    fcl::detail::BVSplitter<fcl::OBBRSSd> splitter(fcl::detail::SPLIT_METHOD_MEAN);
    splitter.set(vertices, triangles, fcl::BVH_MODEL_TRIANGLES);
    splitter.computeRule(bv, idx, n);
    int c1 = 0;
    for (int i = 0; i < n; ++i) {
      const fcl::Triangle& t = triangles[idx[i]];
      fcl::Vector3d p;
      p.noalias() = (vertices[t[0]] + vertices[t[1]] + vertices[t[2]]) / 3.0;
      if (!splitter.apply(p)) std::swap(idx[i], idx[c1++]);
    }
    if (c1 == 0 || c1 == n) c1 = n / 2;
    const bool below = ours && n > kLeafTriangles;
    const int left = buildNode(tris, begin, begin + c1, below, depth + 1);
    const int right = buildNode(tris, begin + c1, end, below, depth + 1);
    if (below) {
      nodes_[id].right = right;
      nodes_[id].lo = nodes_[left].lo.cwiseMin(nodes_[right].lo);
      nodes_[id].hi = nodes_[left].hi.cwiseMax(nodes_[right].hi);
      return id;
    }
  }
  if (ours) {  // our leaf
    Node& leaf = nodes_[id];
    leaf.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    leaf.hi = -leaf.lo;
    for (int i = begin; i < end; ++i) {
      const auto& f = mesh_.triangles[order_[i]];
      Vec3 lo, hi;
      fclLeafBoxBound(mesh_.vertices[f[0]], mesh_.vertices[f[1]], mesh_.vertices[f[2]], lo, hi);
      leaf.lo = leaf.lo.cwiseMin(lo);
      leaf.hi = leaf.hi.cwiseMax(hi);
    }
  }
  return id;
}

const fcl::CollisionObjectd& ObjectCollision::rssTree() const {
  std::call_once(rss_once_, [&] { rss_object_ = std::make_unique<const fcl::CollisionObjectd>(makeCollisionMesh(mesh_)); });
  return *rss_object_;
}

double ObjectCollision::distance(const fcl::CollisionObjectd& shape) const {
  // the mesh first: FCL's distance table has (BVH, shape) pairs, not (shape, BVH)
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return fcl::distance(&rssTree(), &shape, request, result);
}

std::size_t ObjectCollision::collideFcl(const fcl::CollisionObjectd& shape, const fcl::CollisionRequestd& request,
                                        fcl::CollisionResultd& result) const {
  const fcl::CollisionGeometryd& g = *shape.collisionGeometry();
  switch (g.getObjectType()) {
    case fcl::OT_GEOM:  // every primitive FCL has pairs with a BVH of either node type
      return fcl::collide(&shape, fcl_tree_ ? obb_object_.get() : &rssTree(), request, result);
    case fcl::OT_BVH:
      if (g.getNodeType() == fcl::BV_OBBRSS) return fcl::collide(&shape, &rssTree(), request, result);
      break;
    default: break;
  }
  throw Error("", "collision", "FCL cannot collide geometry of node type " + std::to_string(g.getNodeType()) + " with a mesh",
              "give link geometry as box, cylinder, sphere or a mesh file", ErrorKind::Internal);
}

// orientedBVHShapeCollide with MeshShapeCollisionTraversalNodeOBBRSS (FCL 0.7), over our tree
template <class Shape>
std::size_t ObjectCollision::collideShape(const Shape& s, const fcl::Transform3d& X_OS, const fcl::CollisionRequestd& request,
                                          fcl::CollisionResultd& result) const {
  if (request.isSatisfied(result)) return result.numContacts();
  if (nodes_.empty()) return result.numContacts();
  fcl::detail::GJKSolver_libccd<double> solver;  // as fcl::collide sets it up
  solver.collision_tolerance = request.gjk_tolerance;
  const fcl::Transform3d X_OO = fcl::Transform3d::Identity();  // the mesh's pose: the object frame
  fcl::OBBRSSd shape_bv;
  fcl::computeBV(s, X_OS, shape_bv);
  // FCL's box of a single triangle, fitted as at a leaf of its tree (with FCL's functions; the
  // OBB fit is the OBB part of the OBBRSS fit, and OBBRSS overlap is the OBB overlap)
  fcl::Vector3d corner[3];
  fcl::Triangle local(0, 1, 2);
  unsigned zero = 0;
  fcl::detail::BVFitter<fcl::OBBd> fitter;
  fitter.set(corner, &local, fcl::BVH_MODEL_TRIANGLES);
  std::vector<int> stack;
  stack.reserve(static_cast<std::size_t>(depth_) + 2);
  stack.push_back(0);
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    const Node& node = nodes_[id];
    if (!fcl::overlap(X_OO.linear(), X_OO.translation(), shape_bv.obb, boxAsObb(node.lo, node.hi))) continue;
    if (node.right >= 0) {
      // depth first, left first, as FCL's collisionRecurse (the left child follows its parent)
      stack.push_back(node.right);
      stack.push_back(id + 1);
      continue;
    }
    for (int i = node.begin; i < node.end; ++i) {
      const int t = static_cast<int>(order_[i]);
      const auto& f = mesh_.triangles[t];
      for (int k = 0; k < 3; ++k) corner[k] = mesh_.vertices[f[k]];
      if (!fcl::overlap(X_OO.linear(), X_OO.translation(), shape_bv.obb, fitter.fit(&zero, 1))) continue;
      // meshShapeCollisionOrientedNodeLeafTesting
      if (!request.enable_contact) {
        if (solver.shapeTriangleIntersect(s, X_OS, corner[0], corner[1], corner[2], X_OO, nullptr, nullptr, nullptr) &&
            request.num_max_contacts > result.numContacts())
          result.addContact(fcl::Contactd(nullptr, &s, t, fcl::Contactd::NONE));
      } else {
        double depth;
        fcl::Vector3d normal, point;
        if (solver.shapeTriangleIntersect(s, X_OS, corner[0], corner[1], corner[2], X_OO, &point, &depth, &normal) &&
            request.num_max_contacts > result.numContacts())
          result.addContact(fcl::Contactd(nullptr, &s, t, fcl::Contactd::NONE, point, -normal, depth));
      }
      if (request.isSatisfied(result)) return result.numContacts();  // FCL's canStop
    }
  }
  return result.numContacts();
}

std::size_t ObjectCollision::collide(const fcl::CollisionObjectd& shape, const fcl::CollisionRequestd& request,
                                     fcl::CollisionResultd& result) const {
  if (fcl_tree_) return collideFcl(shape, request, result);
  const fcl::CollisionGeometryd* g = shape.collisionGeometry().get();
  // what FCL's traversal would do differently (costs, the other solver, free space): FCL itself
  if (request.num_max_contacts == 0 || request.enable_cost || request.gjk_solver_type != fcl::GST_LIBCCD ||
      !g->isOccupied() || g->getObjectType() != fcl::OT_GEOM)
    return collideFcl(shape, request, result);
  const fcl::Transform3d& X = shape.getTransform();
  switch (g->getNodeType()) {
    case fcl::GEOM_BOX: return collideShape(*static_cast<const fcl::Boxd*>(g), X, request, result);
    case fcl::GEOM_SPHERE: return collideShape(*static_cast<const fcl::Sphered*>(g), X, request, result);
    case fcl::GEOM_CAPSULE: return collideShape(*static_cast<const fcl::Capsuled*>(g), X, request, result);
    case fcl::GEOM_CYLINDER: return collideShape(*static_cast<const fcl::Cylinderd*>(g), X, request, result);
    case fcl::GEOM_CONE: return collideShape(*static_cast<const fcl::Coned*>(g), X, request, result);
    case fcl::GEOM_ELLIPSOID: return collideShape(*static_cast<const fcl::Ellipsoidd*>(g), X, request, result);
    default: return collideFcl(shape, request, result);
  }
}

}  // namespace graspgen
