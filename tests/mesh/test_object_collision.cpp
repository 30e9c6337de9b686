// ObjectCollision against FCL itself: the same triangle order as FCL's BVHModel<OBBRSS> build,
// and for random poses of every shape kind the same contacts, in the same order, as
// fcl::collide with the mesh's BVHModel<OBBRSS> (boolean requests and capped contact lists
// alike), on smooth, faceted and irregular meshes: the lean tree and the small meshes' OBB tree.
#include <gtest/gtest.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include <random>

#include "graspgen/mesh/object_collision.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;

namespace {

// an icosphere with its vertices pushed in and out at random: irregular triangles and normals
TriangleMesh bumpy(int subdivisions, std::uint32_t seed) {
  TriangleMesh m = makeIcosphere(0.04, subdivisions);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.8, 1.2);
  for (Vec3& v : m.vertices) v *= u(rng);
  return m;
}

std::vector<TriangleMesh> meshes() {
  return {makeBox(Vec3(0.06, 0.04, 0.1)), makeCylinder(0.03, 0.1, 24), makeIcosphere(0.05, 4), bumpy(3, 7)};
}

std::vector<std::shared_ptr<fcl::CollisionGeometryd>> shapes() {
  return {std::make_shared<fcl::Boxd>(0.02, 0.01, 0.05), std::make_shared<fcl::Cylinderd>(0.008, 0.04),
          std::make_shared<fcl::Sphered>(0.012), std::make_shared<fcl::Capsuled>(0.006, 0.03)};
}

}  // namespace

TEST(ObjectCollision, TriangleOrderIsFcls) {
  for (const TriangleMesh& mesh : meshes()) {
    const ObjectCollision oc(mesh, 0);  // the lean tree, not FCL's
    const auto bvh = makeCollisionMesh(mesh);
    ASSERT_EQ(oc.fclOrder().size(), static_cast<std::size_t>(bvh->num_tris));
    // FCL's leaves in depth-first order name the triangles in its primitive order
    std::vector<unsigned> fcl_order;
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const auto& n = bvh->getBV(stack.back());
      stack.pop_back();
      if (n.isLeaf()) { fcl_order.push_back(static_cast<unsigned>(n.primitiveId())); continue; }
      stack.push_back(n.rightChild());
      stack.push_back(n.leftChild());
    }
    EXPECT_EQ(oc.fclOrder(), fcl_order);
  }
}

TEST(ObjectCollision, ContactsAreFcls) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int collisions = 0, capped = 0;
  // the lean tree, and FCL's tree with OBB nodes (the small-mesh path): both against FCL's
  // BVHModel<OBBRSS>, contacts and order
  for (const int fcl_tree : {0, ObjectCollision::kFclTreeTriangles})
  for (const TriangleMesh& mesh : meshes()) {
    const ObjectCollision oc(mesh, fcl_tree);
    const fcl::CollisionObjectd object(makeCollisionMesh(mesh));
    for (const auto& shape : shapes())
      for (int trial = 0; trial < 150; ++trial) {
        // poses around the surface: centres within 6 cm of the origin, any orientation
        const Eigen::Quaterniond q(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized());
        fcl::Transform3d X = fcl::Transform3d::Identity();
        X.linear() = q.toRotationMatrix();
        X.translation() = 0.06 * Vec3(u(rng), u(rng), u(rng));
        const fcl::CollisionObjectd co(shape, X);
        for (const auto& [cap, contacts] : std::vector<std::pair<int, bool>>{{1, false}, {1, true}, {8, true}, {16, true}}) {
          const fcl::CollisionRequestd req(cap, contacts);
          fcl::CollisionResultd want, got;
          fcl::collide(&co, &object, req, want);
          oc.collide(co, req, got);
          ASSERT_EQ(got.numContacts(), want.numContacts()) << "tree " << fcl_tree << " trial " << trial << " cap " << cap;
          for (std::size_t i = 0; i < want.numContacts(); ++i) {
            EXPECT_EQ(got.getContact(i).b1, want.getContact(i).b1);
            if (!contacts) continue;  // a boolean request leaves the contact's geometry unset
            EXPECT_EQ(got.getContact(i).pos, want.getContact(i).pos);
            EXPECT_EQ(got.getContact(i).normal, want.getContact(i).normal);
            EXPECT_EQ(got.getContact(i).penetration_depth, want.getContact(i).penetration_depth);
          }
          collisions += want.isCollision();
          capped += int(want.numContacts()) == cap && cap > 1;
        }
      }
  }
  // the poses exercised both outcomes, and lists cut at their cap (both trees)
  EXPECT_GT(collisions, 1000);
  EXPECT_GT(capped, 100);
}

TEST(ObjectCollision, AabbIsFcls) {
  const TriangleMesh mesh = bumpy(2, 11);
  const ObjectCollision oc(mesh, 0);  // the lean tree, not FCL's
  const fcl::CollisionObjectd object(makeCollisionMesh(mesh));
  EXPECT_EQ(oc.aabb().min_, object.getAABB().min_);
  EXPECT_EQ(oc.aabb().max_, object.getAABB().max_);
}

// a mesh shape goes to FCL's own tree of the object: FCL's answers too
TEST(ObjectCollision, MeshShapesUseFclsTree) {
  const TriangleMesh mesh = bumpy(2, 5);
  const ObjectCollision oc(mesh, 0);  // the lean tree, not FCL's
  const fcl::CollisionObjectd object(makeCollisionMesh(mesh));
  const auto link = makeCollisionMesh(makeBox(Vec3(0.02, 0.01, 0.05)));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int collisions = 0;
  for (int trial = 0; trial < 100; ++trial) {
    fcl::Transform3d X = fcl::Transform3d::Identity();
    X.linear() = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    X.translation() = 0.05 * Vec3(u(rng), u(rng), u(rng));
    const fcl::CollisionObjectd co(link, X);
    const fcl::CollisionRequestd req(8, true);
    fcl::CollisionResultd want, got;
    fcl::collide(&co, &object, req, want);
    oc.collide(co, req, got);
    ASSERT_EQ(got.numContacts(), want.numContacts());
    for (std::size_t i = 0; i < want.numContacts(); ++i) EXPECT_EQ(got.getContact(i).pos, want.getContact(i).pos);
    collisions += want.isCollision();
  }
  EXPECT_GT(collisions, 10);
  EXPECT_LT(collisions, 90);
}
