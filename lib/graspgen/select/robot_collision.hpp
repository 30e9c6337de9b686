#pragma once
// Collision checks of the whole robot (mobile base, arm, hand) against itself, the scene and the
// object. FCL style: immutable geometry in RobotCollisionModel (shared by threads), per-thread
// CollisionObjects in RobotCollisionData, a check fills a CollisionVerdict.
#include <fcl/fcl.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/select/robot.hpp"
#include "graspgen/select/scene.hpp"

namespace graspgen {

// what a check found first (checks run in a fixed order, the first hit is reported)
struct CollisionVerdict {
  bool free = true;
  std::string reason;    // e.g. "self_collision", "arm_vs_scene", "hand_vs_object"
  std::string obstacle;  // scene obstacle name, "object", "mobile_base"; empty for robot-internal hits
  std::string links;     // the robot link(s) involved: "link" or "linkA|linkB"
};

struct RobotCollisionModel {
  std::shared_ptr<const RobotModel> robot;
  const Scene* scene = nullptr;
  ShapeGeometry object;                     // object frame
  std::shared_ptr<const SurfaceQuery> object_solid;  // inside test of the object mesh
  Pose X_WO = Pose::Identity();
  std::vector<std::pair<int, int>> arm_self_pairs;  // arm link pairs checked (non-adjacent, not allowed)
  std::vector<std::pair<int, int>> arm_hand_pairs;  // (arm link, hand link) checked
  std::vector<bool> arm_vs_base;            // [arm links] checked against the mobile base
  double tip_allowance = 0.001;             // fingertip contacts within tip_radius + this are allowed
};

RobotCollisionModel makeRobotCollisionModel(std::shared_ptr<const RobotModel> robot, const Scene& scene,
                                            ShapeGeometry object, const Pose& X_WO);

// the shapes of one link
using LinkObjects = std::vector<std::unique_ptr<fcl::CollisionObjectd>>;

// per-thread FCL objects (share the model's geometry)
struct RobotCollisionData {
  std::vector<LinkObjects> arm;                          // [arm link][shape]
  HandCollisionData hand;                                // the planner's hand objects

  std::vector<fcl::CollisionObjectd> scene;              // [obstacle], posed once
  std::unique_ptr<fcl::CollisionObjectd> object;         // posed once
  std::unique_ptr<fcl::CollisionObjectd> base;           // mobile base footprint
  HandData hand_data;
};

RobotCollisionData makeRobotCollisionData(const RobotCollisionModel& model);

// true when shape intersects obstacle obs (pose X_WS), or lies wholly inside it: FCL meshes
// are hollow, so when solid is given, a shape whose AABB overlaps obs without touching the surface
// is tested by its witness point p_S_witness (shape frame; LinkShape: the centre of a primitive,
// a vertex of a mesh): inside the mesh means buried, the rule the planner's buried-link test uses
bool shapeHits(const fcl::CollisionObjectd& shape, const fcl::CollisionObjectd& obs, const SurfaceQuery* solid,
               const Pose& X_WS, const Vec3& p_S_witness = Vec3::Zero());

// the hand at palm pose X_WP with actuated joints q against the scene only, or the scene and the
// object (with_object: every link, no contact allowed: the hand on its way in); X_WS as below
CollisionVerdict checkHandVsScene(const RobotCollisionModel& model, RobotCollisionData& data, const Pose& X_WP,
                                  const VecX& q, std::vector<std::vector<Pose>>& X_WS, bool with_object = false);
// the hand at palm pose X_WP with actuated joints q against the scene and the object; fingertip
// links of fingers placed on the surface (status "contact" or "filtered:...") may touch the
// object within tip_radius + tip_allowance of their recorded contact point p_O, nowhere else
// X_WS receives the world pose of every hand shape [hand links][shapes] for placeHand
CollisionVerdict checkHandStatic(const RobotCollisionModel& model, RobotCollisionData& data,
                                 const Pose& X_WP, const VecX& q, const Grasp& grasp,
                                 std::vector<std::vector<Pose>>& X_WS);
// places the hand shapes at poses computed by checkHandStatic
void placeHand(RobotCollisionData& data, const std::vector<std::vector<Pose>>& X_WS);
// places the mobile base at X_WM and checks it against the scene and the object
CollisionVerdict checkBase(const RobotCollisionModel& model, RobotCollisionData& data, const Pose& X_WM);
// hand (posed by the last checkHandStatic or placeHand) vs the mobile base (placed by the last checkBase)
CollisionVerdict checkHandVsBase(const RobotCollisionModel& model, RobotCollisionData& data);
// arm with link poses X_WL [arm links]: self, vs hand, vs mobile base, vs object, vs scene
// (hand and base as placed by the last checkHandStatic or placeHand / checkBase)
CollisionVerdict checkArm(const RobotCollisionModel& model, RobotCollisionData& data, const std::vector<Pose>& X_WL);

// the smallest gap of a collision-free robot and the pair that has it
struct Clearance {
  double distance = std::numeric_limits<double>::infinity();  // m
  std::string between;  // "robot link|obstacle" or "linkA|linkB" ("mobile_base", "object" too)
};
// exact minimum distance (FCL distance queries) of the robot as placed by the last checkBase,
// checkHandStatic/placeHand and checkArm: mobile base, arm and hand vs every scene obstacle, base
// and arm vs the object (the hand touches it by design), and every robot pair the collision
// check tests (arm-arm, arm-hand, arm-base, hand-base). Pairs whose bounding boxes are farther
// apart than the smallest distance so far cannot lower it and are skipped.
Clearance robotClearance(const RobotCollisionModel& model, RobotCollisionData& data);

}  // namespace graspgen
