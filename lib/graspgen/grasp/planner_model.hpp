#pragma once
// What every planning thread reads and none writes: the run's inputs and what is derived from them
// once per run (Pinocchio's Model). Each thread's PlannerData (planner_data.hpp) holds its own
// scratch; the stages are free functions over the two. The contact strategy is chosen here, once.
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/grasp/frame_sampler.hpp"
#include "graspgen/grasp/grasp_wrench.hpp"
#include "graspgen/grasp/planner_options.hpp"
#include "graspgen/hand/sphere_union.hpp"

namespace graspgen {

struct ObjectModel;
struct HandModel;
struct HandWorkspace;
struct PadModel;
struct MotionModel;
class ObjectCollision;
class ContactStrategy;

// What the object's distance queries can decide about one collision shape of a link, before
// FCL: a sphere is its own ball; a cylinder lies between two capsules on its axis, the one of its
// radius over its whole length (holds it) and the one of radius min(r, half length) over the
// length less that radius at each end (inside it). Link frame.
struct ShapeBounds {
  enum class Kind { Other, Sphere, Cylinder } kind = Kind::Other;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();    // outer capsule's segment (a sphere: a = b, its centre)
  double r = 0;
  Vec3 ia = Vec3::Zero(), ib = Vec3::Zero();  // inner capsule's segment
  double ir = 0;
};

struct PlannerModel {
  // throws when the object has no collision geometry (ObjectModelOptions::collision_geometry)
  PlannerModel(const ObjectModel& o, const HandModel& h, const HandWorkspace& w, const PlannerOptions& opt);
  const ObjectModel& object;
  const HandModel& hand;
  const HandWorkspace& workspace;
  const PlannerOptions& options;
  const ObjectCollision& object_collision;  // object.collision
  // how the fingers reach the object (PlannerOptions::contacts): fingertips, links or pads
  std::shared_ptr<const ContactStrategy> strategy;

  // torques are divided by this (the largest distance from the torque origin, the box centre, to
  // a vertex) so that forces and torques weigh alike in the wrench space (Ferrari-Canny)
  double torque_scale = 1e-9;
  std::vector<int> link_finger_order;  // [links] planning position of the finger moving it (-1: palm)
  std::vector<bool> prismatic_q;       // [nq] actuated joint is prismatic (moves the tip by |dq|)
  std::vector<std::vector<std::pair<Vec3, Vec3>>> cores;  // [links] core segments (shape_core.hpp), link frame
  std::vector<int> tip_sphere_shape;   // [fingers] shape index of the fingertip sphere in its tip link, -1 none
  std::vector<std::pair<Vec3, double>> sphere_bounds;  // [fingers] a ball around its workspace spheres, palm frame
  std::vector<std::vector<ShapeBounds>> shape_bounds;  // [links][shapes] what distance queries decide
  std::vector<std::vector<std::pair<Vec3, double>>> link_balls;  // [links][shapes] bounding ball, link frame
  std::vector<SphereUnion> sphere_unions;              // [fingers] its workspace spheres' union, palm frame

  // contacts: links (strategies/link_contacts.hpp); empty otherwise
  std::optional<HandGraspAxis> axis;   // the hand's grasp axis: the palm retreats along its approach
  double retreat_max = 0.0;            // how far the palm may move back (m): the hand's length + 5 cm
  std::vector<std::vector<bool>> moves_link;    // [nq][links] the actuated joint moves the link (couplings too)
  std::vector<std::vector<bool>> rest_overlap;  // [links][links] the pair overlaps in the rest pose
  // clearance certificates: per actuated joint how far the link's points can be from the axes it
  // drives (a bound on their speed per radian)
  std::vector<std::vector<double>> link_reach;                   // [nq][links]
  // certificates hold only where a point's inside/outside vote cannot change without crossing the
  // surface: on a closed mesh. On an open one (glmark2's cat) a certified-free fingertip was
  // buried: there every link is tested at every step
  bool certificates = false;

  // contacts: pads (strategies/pad_contacts.hpp); null otherwise
  std::shared_ptr<const PadModel> pads;

  // options.motion.plan: what the motion stage reads off the hand (grasp/motion/motion_model.hpp); null otherwise
  std::shared_ptr<const MotionModel> motion;
};

// how the run's contacts become wrenches (3.6.2): its friction, cone edges and torsional
// friction, torques about the object's box centre divided by torque_scale
WrenchOptions plannerWrenchOptions(const PlannerModel& model);

// builds it once, before the threads start (FCL's CollisionObject constructor writes the shared
// geometry's bounding data, so the rest-pose overlap test must not run beside planning threads)
PlannerModel makePlannerModel(const ObjectModel& object, const HandModel& hand, const HandWorkspace& workspace,
                              const PlannerOptions& options);

}  // namespace graspgen
