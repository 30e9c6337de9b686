#include "graspgen/grasp/motion/motion_model.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/grasp/strategies/pad_contacts.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"

namespace graspgen {
namespace {

// the actuated joint that drives joint J (itself, or the source of its coupling), -1 if none
int drivingJoint(const HandJoint& J) { return J.actuated >= 0 ? J.actuated : J.mimic_source; }

// MotionModel::reach: up the chain from the link, each joint's lever is the length so far
// (the link's bounding balls from its origin, then the joint offsets); a sliding joint moves every
// point by |dq| and lengthens the chain above it by its travel
std::vector<std::vector<double>> linkReach(const PlannerModel& m) {
  const HandModel& hand = m.hand;
  std::vector<std::vector<double>> reach(hand.nq(), std::vector<double>(hand.links.size(), 0.0));
  for (size_t l = 0; l < hand.links.size(); ++l) {
    double len = 0;
    for (const auto& [c, r] : m.link_balls[l]) len = std::max(len, c.norm() + r);
    for (int j = hand.links[l].parent_joint; j >= 0; j = hand.links[hand.joints[j].parent_link].parent_joint) {
      const HandJoint& J = hand.joints[j];
      const bool slides = J.type == JointType::Prismatic;
      if (const int src = drivingJoint(J); src >= 0)
        reach[src][l] += (J.actuated >= 0 ? 1.0 : std::abs(J.mimic_multiplier)) * (slides ? 1.0 : len);
      len += J.X_parent_joint.translation().norm() + (slides ? std::max(std::abs(J.lower), std::abs(J.upper)) : 0.0);
    }
  }
  return reach;
}

}  // namespace

MotionModel makeMotionModel(const PlannerModel& m) {
  const HandModel& hand = m.hand;
  MotionModel mm;
  const HandGraspAxis axis = m.pads ? m.pads->axis : m.axis ? *m.axis : handGraspAxis(hand, m.workspace);
  mm.approach_P = axis.approach_P.normalized();
  mm.axis_P = axis.axis_P.normalized();
  // every joint opens, abductions too: opened flexions with the grasp's abductions kept ran the
  // SAH's straightened neighbour fingers into each other (the rest spreads them apart)
  mm.opens.assign(hand.nq(), true);
  mm.reach = linkReach(m);
  mm.chain.resize(hand.links.size());
  for (size_t l = 0; l < hand.links.size(); ++l) {
    for (int j = hand.links[l].parent_joint; j >= 0; j = hand.links[hand.joints[j].parent_link].parent_joint)
      mm.chain[l].push_back(j);
    std::reverse(mm.chain[l].begin(), mm.chain[l].end());
  }
  // pairs apart at the open rest (a URDF's shapes that meet at a joint's seam never count)
  HandData rest = makeHandData(hand);
  forwardKinematics(hand, rest, hand.q_rest);
  HandCollisionData cd = makeHandCollisionData(hand);
  poseHand(hand, rest, Pose::Identity(), cd);
  mm.max_backoff = 0;
  for (size_t l = 0; l < hand.links.size(); ++l)
    for (const auto& [c, r] : m.link_balls[l]) mm.max_backoff = std::max(mm.max_backoff, (rest.X_PL[l] * c).norm() + r);
  auto moved = [&](size_t l) {
    for (int a = 0; a < hand.nq(); ++a)
      if (mm.reach[a][l] > 0) return true;
    return false;
  };
  for (size_t a = 0; a < hand.links.size(); ++a)
    for (size_t b = a + 1; b < hand.links.size(); ++b)
      if ((moved(a) || moved(b)) && !hand.collisionAllowed(int(a), int(b)) && !linksCollide(hand, cd, int(a), int(b)))
        mm.self_pairs.emplace_back(int(a), int(b));
  for (double level = m.options.motion.clearance; level > m.options.contact_tolerance; level *= 0.5) mm.levels.push_back(level);
  mm.grown_boxes.resize(hand.links.size());
  for (size_t l = 0; l < hand.links.size(); ++l)
    for (const LinkShape& s : hand.links[l].shapes) {
      auto& grown = mm.grown_boxes[l].emplace_back();
      if (s.geometry->getNodeType() != fcl::GEOM_BOX) continue;
      const Vec3 side = static_cast<const fcl::Boxd&>(*s.geometry).side;
      for (double level : mm.levels) grown.push_back(std::make_shared<fcl::Boxd>(side + Vec3::Constant(2 * level)));
    }
  mm.grown_cylinders.resize(hand.links.size());
  const double c = m.options.motion.clearance;
  for (size_t l = 0; l < hand.links.size(); ++l)
    for (const LinkShape& s : hand.links[l].shapes) {
      auto& grown = mm.grown_cylinders[l].emplace_back();
      if (s.geometry->getNodeType() != fcl::GEOM_CYLINDER) continue;
      const auto& cyl = static_cast<const fcl::Cylinderd&>(*s.geometry);
      grown = std::make_shared<fcl::Cylinderd>(cyl.radius + c, cyl.lz + 2 * c);
    }
  return mm;
}

MotionScratch makeMotionScratch(const MotionModel& mm) {
  MotionScratch s;
  s.grown_boxes.resize(mm.grown_boxes.size());
  for (size_t l = 0; l < mm.grown_boxes.size(); ++l)
    for (const auto& levels : mm.grown_boxes[l]) {
      auto& objects = s.grown_boxes[l].emplace_back();
      for (const auto& g : levels) objects.push_back(std::make_shared<fcl::CollisionObjectd>(g));
    }
  s.box_level.resize(mm.grown_boxes.size());
  for (size_t l = 0; l < mm.grown_boxes.size(); ++l) s.box_level[l].assign(mm.grown_boxes[l].size(), 0);
  s.grown_cylinders.resize(mm.grown_cylinders.size());
  for (size_t l = 0; l < mm.grown_cylinders.size(); ++l)
    for (const auto& g : mm.grown_cylinders[l]) s.grown_cylinders[l].push_back(g ? std::make_shared<fcl::CollisionObjectd>(g) : nullptr);
  return s;
}

}  // namespace graspgen
