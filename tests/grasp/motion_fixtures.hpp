#pragma once
// What the planner's tests share (test_motion.cpp, test_swept_clearance.cpp,
// test_planner_stages.cpp): a planner model and data for a mesh and a hand, the shipped hands'
// paths, an oracle's own BVH of a mesh, and the open Barrett round the can with seeded palm poses
// for the brute-force tests.
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>

#include <memory>
#include <optional>
#include <random>
#include <string>

#include "../test_temp.hpp"
#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/grasp/planner_stages.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

namespace graspgen::motion_test {

struct Setup {
  PlannerOptions options;
  std::shared_ptr<const HandModel> hand;
  std::shared_ptr<const HandWorkspace> workspace;
  std::shared_ptr<const ObjectModel> object;
  std::optional<PlannerModel> model;
  std::optional<PlannerData> data;
};

inline std::unique_ptr<Setup> setup(const TriangleMesh& mesh, const std::string& hand_yaml, double sample_step, const PlannerOptions& options = {}) {
  auto s = std::make_unique<Setup>();
  s->hand = loadHand(hand_yaml);
  ObjectModelOptions oo;
  oo.sample_step = sample_step;
  s->object = buildObjectModel(mesh, "test mesh", oo);
  WorkspaceOptions wo;
  wo.cache_dir = test::scratchDir("cache").string();
  s->workspace = buildHandWorkspace(*s->hand, wo);
  s->options = options;
  s->model.emplace(makePlannerModel(*s->object, *s->hand, *s->workspace, s->options));
  s->data.emplace(makePlannerData(*s->model));
  return s;
}

inline std::string shipped(const std::string& hand) { return std::string(GRASPGEN_SOURCE_DIR) + "/hands/" + hand + "/hand.yaml"; }
// the oracle's object: a BVH of its own of the mesh (FCL's mesh, not the planner's ObjectCollision)
inline std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> oracleMesh(const TriangleMesh& mesh) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  bvh->beginModel();
  for (const auto& t : mesh.triangles) bvh->addTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
  bvh->endModel();
  return bvh;
}

// the brute-force tests' scene: the open Barrett (cylinder, box and sphere links; FK at its rest
// in data) round objects/cylinder.yaml's can, and the oracle's own mesh of the can
struct OpenBarrettRoundTheCan {
  TriangleMesh mesh;
  std::unique_ptr<Setup> s;
  fcl::CollisionObjectd object;
  HandData data;
  HandCollisionData cd;
  explicit OpenBarrettRoundTheCan(const TriangleMesh& object_mesh = makeCylinder(0.035, 0.12, 32), const PlannerOptions& options = {})
      : mesh(object_mesh), s(setup(mesh, shipped("barrett"), 0.0065, options)), object(oracleMesh(mesh)),
        data(makeHandData(*s->hand)), cd(makeHandCollisionData(*s->hand)) {
    forwardKinematics(*s->hand, data, s->hand->q_rest);
  }
};

// a seeded palm pose round the can: any orientation, 3 to 20 cm from its axis, +-6 cm along it
inline Pose palmRoundTheCan(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Pose X = Pose::Identity();
  X.linear() = Quat(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  const Vec3 dir = Vec3(u(rng), u(rng), 0).normalized();
  X.translation() = (0.03 + 0.17 * (u(rng) + 1) / 2) * dir + Vec3(0, 0, 0.06 * u(rng));
  return X;
}

}  // namespace graspgen::motion_test
