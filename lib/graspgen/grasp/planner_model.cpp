#include "graspgen/grasp/planner_model.hpp"

#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <cmath>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/collision/shape_core.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/contact_strategy.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/strategies/pad_contacts.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace graspgen {
namespace {

// a ball around the shape's origin (link frame) holding the shape: exact for spheres and
// cylinders, from the local AABB otherwise. A ball clear of the surface is wholly in or out, as
// the shape's witness point (linkBuried's inside test) is.
ShapeBounds shapeBounds(const LinkShape& s) {
  ShapeBounds sb;
  const fcl::CollisionGeometryd& g = *s.geometry;
  if (g.getNodeType() == fcl::GEOM_SPHERE) {
    sb.kind = ShapeBounds::Kind::Sphere;
    sb.a = sb.b = sb.ia = sb.ib = s.X_LS.translation();
    sb.r = sb.ir = static_cast<const fcl::Sphered&>(g).radius;
  } else if (g.getNodeType() == fcl::GEOM_CYLINDER) {
    // FCL's cylinder: centred on its frame, along its z axis
    const auto& c = static_cast<const fcl::Cylinderd&>(g);
    const double h = 0.5 * c.lz;
    sb.kind = ShapeBounds::Kind::Cylinder;
    sb.r = c.radius;
    sb.ir = std::min(c.radius, h);
    sb.a = s.X_LS * Vec3(0, 0, -h);
    sb.b = s.X_LS * Vec3(0, 0, h);
    sb.ia = s.X_LS * Vec3(0, 0, -(h - sb.ir));
    sb.ib = s.X_LS * Vec3(0, 0, h - sb.ir);
  }
  return sb;
}

std::pair<Vec3, double> boundingBall(const LinkShape& s) {
  const fcl::CollisionGeometryd& g = *s.geometry;
  if (g.getNodeType() == fcl::GEOM_SPHERE) return {s.X_LS.translation(), static_cast<const fcl::Sphered&>(g).radius};
  if (g.getNodeType() == fcl::GEOM_CYLINDER) {
    const auto& c = static_cast<const fcl::Cylinderd&>(g);
    return {s.X_LS.translation(), std::hypot(c.radius, 0.5 * c.lz)};
  }
  return {s.X_LS.translation(), g.aabb_center.norm() + g.aabb_radius};
}

const ObjectCollision& objectCollision(const ObjectModel& object) {
  ensure(object.collision != nullptr, "planning needs the object's collision geometry (ObjectModelOptions::collision_geometry)");
  return *object.collision;
}

// the actuated joint that drives joint J (itself, or the source of its coupling), -1 if none
int drivingJoint(const HandJoint& J) { return J.actuated >= 0 ? J.actuated : J.mimic_source; }

void addLinkContactData(PlannerModel& m) {
  const HandModel& hand = m.hand;
  const size_t links = hand.links.size();
  m.axis = handGraspAxis(hand, m.workspace);
  m.certificates = m.object.report.closed;
  // link pairs that overlap already at rest (shapes of a URDF that meet at a joint) never stop a finger
  HandData rest = makeHandData(hand);
  forwardKinematics(hand, rest, hand.q_rest);
  {
    HandCollisionData cd = makeHandCollisionData(hand);
    poseHand(hand, rest, Pose::Identity(), cd);
    m.rest_overlap.assign(links, std::vector<bool>(links, false));
    for (size_t a = 0; a < links; ++a)
      for (size_t b = 0; b < links; ++b) m.rest_overlap[a][b] = a != b && linksCollide(hand, cd, int(a), int(b));
  }
  // never farther back than the hand is long
  m.retreat_max = 0;
  for (const Pose& X : rest.X_PL) m.retreat_max = std::max(m.retreat_max, X.translation().norm());
  m.retreat_max += 0.05;
  // which actuated joint moves which link (through the chain of parent joints, couplings too)
  m.moves_link.assign(hand.nq(), std::vector<bool>(links, false));
  for (size_t l = 0; l < links; ++l)
    for (int j = hand.links[l].parent_joint; j >= 0; j = hand.links[hand.joints[j].parent_link].parent_joint)
      if (const int src = drivingJoint(hand.joints[j]); src >= 0) m.moves_link[src][l] = true;
  // clearance certificates: each link's bounding balls, and how far its points are from the axes
  // that move it (the chain of joint offsets up from the link: any configuration)
  m.link_reach.assign(hand.nq(), std::vector<double>(links, 0.0));
  for (size_t l = 0; l < links; ++l) {
    double len = 0;
    for (const auto& [c, r] : m.link_balls[l]) len = std::max(len, c.norm() + r);
    for (int j = hand.links[l].parent_joint; j >= 0; j = hand.links[hand.joints[j].parent_link].parent_joint) {
      const HandJoint& J = hand.joints[j];
      const int src = drivingJoint(J);
      const double mult = J.actuated >= 0 ? 1.0 : std::abs(J.mimic_multiplier);
      const bool slides = J.type == JointType::Prismatic;
      // a sliding joint moves every point by |dq| but stretches the chain: no useful certificate
      if (src >= 0) m.link_reach[src][l] += mult * (slides ? 1e9 : len);
      len += J.X_parent_joint.translation().norm() + (slides ? std::max(std::abs(J.lower), std::abs(J.upper)) : 0.0);
    }
  }
}

}  // namespace

PlannerModel::PlannerModel(const ObjectModel& o, const HandModel& h, const HandWorkspace& w, const PlannerOptions& opt)
    : object(o), hand(h), workspace(w), options(opt), object_collision(objectCollision(o)) {}

PlannerModel makePlannerModel(const ObjectModel& object, const HandModel& hand, const HandWorkspace& workspace,
                              const PlannerOptions& options) {
  PlannerModel m(object, hand, workspace, options);
  m.link_finger_order.assign(hand.links.size(), -1);
  for (size_t f = 0; f < hand.fingers.size(); ++f)
    for (int l : hand.fingers[f].links) m.link_finger_order[l] = int(f);
  m.cores.resize(hand.links.size());
  for (size_t l = 0; l < hand.links.size(); ++l)
    for (const LinkShape& shape : hand.links[l].shapes) {
      const ShapeCore c = shapeCore(shape);
      if (c.valid) m.cores[l].emplace_back(shape.X_LS * c.a_S, shape.X_LS * c.b_S);
    }
  // the fingertip sphere among each tip link's shapes (its centre and radius are the finger's)
  m.tip_sphere_shape.assign(hand.fingers.size(), -1);
  for (size_t f = 0; f < hand.fingers.size(); ++f) {
    const Finger& F = hand.fingers[f];
    const auto& shapes = hand.links[F.tip_link].shapes;
    for (size_t i = 0; i < shapes.size(); ++i) {
      const auto* g = shapes[i].geometry.get();
      if (!g || g->getNodeType() != fcl::GEOM_SPHERE) continue;
      const double r = static_cast<const fcl::Sphered*>(g)->radius;
      if (std::abs(r - F.tip_radius) < 1e-9 && (shapes[i].X_LS.translation() - F.tip_offset).norm() < 1e-9)
        m.tip_sphere_shape[f] = int(i);
    }
  }
  // each finger's sphere set in one ball (palm frame): one tree query for targeted candidates
  for (const FingerWorkspace& fw : workspace.fingers) {
    Vec3 c = Vec3::Zero();
    for (const WorkspaceSphere& s : fw.spheres) c += s.centre_P / double(std::max<size_t>(1, fw.spheres.size()));
    double r = 0;
    for (const WorkspaceSphere& s : fw.spheres) r = std::max(r, (s.centre_P - c).norm() + s.radius);
    m.sphere_bounds.emplace_back(c, r);
    m.sphere_unions.emplace_back(fw.spheres);
  }
  m.shape_bounds.resize(hand.links.size());
  m.link_balls.resize(hand.links.size());
  for (size_t l = 0; l < hand.links.size(); ++l)
    for (const LinkShape& shape : hand.links[l].shapes) {
      m.shape_bounds[l].push_back(shapeBounds(shape));
      m.link_balls[l].push_back(boundingBall(shape));
    }
  m.prismatic_q.assign(hand.nq(), false);
  for (const HandJoint& J : hand.joints)
    if (J.actuated >= 0 && J.type == JointType::Prismatic) m.prismatic_q[J.actuated] = true;
  const Vec3 c = object.bounds.centre();
  for (const Vec3& v : object.mesh.vertices) m.torque_scale = std::max(m.torque_scale, (v - c).norm());
  if (options.contacts == ContactKind::Links) addLinkContactData(m);
  if (options.contacts == ContactKind::Pads) m.pads = std::make_shared<const PadModel>(makePadModel(hand));
  m.strategy = makeContactStrategy(options.contacts);
  if (options.motion.plan) m.motion = std::make_shared<const MotionModel>(makeMotionModel(m));
  return m;
}

WrenchOptions plannerWrenchOptions(const PlannerModel& m) {
  WrenchOptions wo;
  wo.mu = m.options.friction;
  wo.cone_edges = m.options.cone_edges;
  wo.torsion = m.options.torsional_friction;
  wo.torque_origin = m.object.bounds.centre();
  wo.lambda = m.torque_scale;
  return wo;
}

}  // namespace graspgen
