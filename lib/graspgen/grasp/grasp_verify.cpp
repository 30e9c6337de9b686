#include "graspgen/grasp/grasp_verify.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/narrowphase/collision_object.h>

#include <map>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/force_closure.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

namespace graspgen {

namespace {

void fail(GraspCheck& c, const std::string& s) {
  c.ok = false;
  c.problems.push_back(s);
}

// joints: every movable joint by name, actuated ones within limits, couplings consistent.
// Returns the actuated joint values
VecX checkJoints(const HandModel& hand, const Grasp& g, GraspCheck& c) {
  std::map<std::string, double> by_name(g.joints.begin(), g.joints.end());
  VecX q = hand.q_rest;
  for (int i = 0; i < hand.nq(); ++i) {
    const auto it = by_name.find(hand.q_names[i]);
    if (it == by_name.end()) { fail(c, "joint " + hand.q_names[i] + " missing"); continue; }
    q[i] = it->second;
    if (q[i] < hand.q_lower[i] - 1e-9 || q[i] > hand.q_upper[i] + 1e-9) fail(c, "joint " + hand.q_names[i] + " outside its limits");
  }
  const auto names = hand.movableJointNames();
  const VecX values = hand.movableJointValues(q);
  for (size_t i = 0; i < names.size(); ++i) {
    const auto it = by_name.find(names[i]);
    if (it == by_name.end()) fail(c, "joint " + names[i] + " missing");
    else if (std::abs(it->second - values[i]) > 1e-9) fail(c, "joint " + names[i] + " breaks its coupling");
  }
  return q;
}

// the posed hand a grasp is checked in
struct PosedHand {
  const HandModel& hand;
  HandData data;
  HandCollisionData hcd;
};

// A grasp of link contacts (contacts: links) touches with the links' own shapes: the hand.yaml
// fingertip spheres are the fingertip strategy's model, not part of the hand (on a mesh hand a
// sphere that holds the tip sticks out of the pad), so its links are checked with no sphere
// checks and no allowance at the tips
bool isLinkGrasp(const Grasp& g) {
  bool links = !g.link_contacts.empty();
  for (const FingerContact& fc : g.fingers) links = links || !fc.link.empty();
  return links;
}

// fingertips: none sinks into the object; each fingertip contact touches its recorded point,
// which lies on the surface, from the normal's side. Appends the contacts in touch
void checkFingertips(const ObjectModel& object, const PosedHand& P, const Grasp& g, const VerifyOptions& o,
                     GraspCheck& c, std::vector<ContactPoint>& contacts) {
  const HandModel& hand = P.hand;
  for (size_t f = 0; f < g.fingers.size() && f < hand.fingers.size(); ++f) {
    const FingerContact& fc = g.fingers[f];
    const Finger& F = hand.fingers[f];
    const Vec3 tip_O = g.X_OP * fingertipCentre(hand, P.data, int(f));
    const double d = object.surface().surfaceDistance(tip_O);
    if (d < F.tip_radius - o.contact_tolerance) fail(c, F.name + ": fingertip sinks into the object");
    if (object.surface().inside(tip_O)) fail(c, F.name + ": fingertip centre inside the object");
    if (fc.status == ContactStatus::Rest) continue;
    if (!fc.link.empty()) continue;  // a link contact: checked with the others
    if (std::abs((tip_O - fc.p_O).norm() - F.tip_radius) > o.contact_tolerance)
      fail(c, F.name + ": fingertip does not touch the recorded contact");
    if (object.surface().surfaceDistance(fc.p_O) > 1e-6) fail(c, F.name + ": contact point is not on the surface");
    if ((tip_O - fc.p_O).normalized().dot(fc.n_O) < 0.99) fail(c, F.name + ": fingertip is not on the normal's side");
    if (fc.in_contact) contacts.push_back({fc.p_O, fc.n_O});
  }
}

// a link contact (contacts: links): the named link's shapes reach the recorded point, which lies
// on the surface. Appends it when in touch
void checkLinkContact(const ObjectModel& object, const PosedHand& P, const FingerContact& fc, const VerifyOptions& o,
                      GraspCheck& c, std::vector<ContactPoint>& contacts) {
  if (fc.status == ContactStatus::Rest || fc.link.empty()) return;
  const int l = P.hand.linkIndex(fc.link);
  if (l < 0) { fail(c, fc.finger + ": unknown link " + fc.link); return; }
  if (object.surface().surfaceDistance(fc.p_O) > 1e-6) fail(c, fc.link + ": contact point is not on the surface");
  // a tiny box, not a sphere: FCL 0.7's special sphere-cylinder distance ignores the cylinder's rotation
  auto probe = std::make_shared<fcl::Boxd>(1e-9, 1e-9, 1e-9);
  fcl::CollisionObjectd point(probe, fcl::Transform3d(Eigen::Translation3d(fc.p_O)));
  double d = std::numeric_limits<double>::infinity();
  for (const auto& co : P.hcd.objects[l]) {
    fcl::DistanceResultd res;
    fcl::distance(co.get(), &point, fcl::DistanceRequestd(), res);
    d = std::min(d, res.min_distance);
  }
  if (d > o.contact_tolerance) fail(c, fc.link + ": link does not touch its recorded contact (" + std::to_string(d) + " m)");
  if (fc.in_contact) contacts.push_back({fc.p_O, fc.n_O});
}

// no link collides with the object (the fingertip spheres touching at their contacts aside, in a
// grasp of fingertip contacts) or is buried in it, and no two links collide
void checkCollisions(const ObjectModel& object, PosedHand& P, const Grasp& g, bool link_grasp, const VerifyOptions& o, GraspCheck& c) {
  const HandModel& hand = P.hand;
  std::vector<int> tip_of_link(hand.links.size(), -1);
  for (size_t f = 0; f < hand.fingers.size() && !link_grasp; ++f) tip_of_link[hand.fingers[f].tip_link] = int(f);
  fcl::CollisionRequestd req(16, true);
  for (size_t l = 0; l < hand.links.size(); ++l) {
    for (size_t s = 0; s < P.hcd.objects[l].size(); ++s) {
      fcl::CollisionResultd res;
      object.collision->collide(*P.hcd.objects[l][s], req, res);
      for (size_t k = 0; k < res.numContacts(); ++k) {
        const int f = tip_of_link[l];
        const bool at_tip = f >= 0 && (res.getContact(k).pos - g.X_OP * fingertipCentre(hand, P.data, f)).norm() <=
                                          hand.fingers[f].tip_radius + o.contact_tolerance;
        if (!at_tip) { fail(c, "link " + hand.links[l].name + " collides with the object"); break; }
      }
      const LinkShape& shape = hand.links[l].shapes[s];
      if (object.surface().inside(g.X_OP * (P.data.X_PL[l] * shape.X_LS * shape.p_S_witness))) fail(c, "link " + hand.links[l].name + " is buried in the object");
    }
    for (size_t m = l + 1; m < hand.links.size(); ++m)
      if (linksCollide(hand, P.hcd, int(l), int(m))) fail(c, "links " + hand.links[l].name + " and " + hand.links[m].name + " collide");
  }
}

}  // namespace

GraspCheck verifyGrasp(const ObjectModel& object, const HandModel& hand, const Grasp& g, const VerifyOptions& o) {
  GraspCheck c;
  const VecX q = checkJoints(hand, g, c);
  if (!c.ok) return c;

  PosedHand P{hand, makeHandData(hand), makeHandCollisionData(hand)};
  forwardKinematics(hand, P.data, q);
  poseHand(hand, P.data, g.X_OP, P.hcd);
  ensure(object.collision != nullptr, "verify needs the object's collision geometry (ObjectModelOptions::collision_geometry)");

  std::vector<ContactPoint> contacts;
  const bool link_grasp = isLinkGrasp(g);
  if (!link_grasp) checkFingertips(object, P, g, o, c, contacts);
  // a finger's entry in `fingers` may be a link contact too
  for (const FingerContact& fc : g.fingers) checkLinkContact(object, P, fc, o, c, contacts);
  for (const FingerContact& fc : g.link_contacts) checkLinkContact(object, P, fc, o, c, contacts);
  checkCollisions(object, P, g, link_grasp, o, c);
  if (int(contacts.size()) != g.contact_count) fail(c, "contact count does not match the fingers in contact");
  if (int(contacts.size()) < o.min_contacts) fail(c, "fewer contacts than the minimum");
  WrenchOptions wo;
  wo.mu = o.friction;
  wo.cone_edges = o.cone_edges;
  wo.torsion = o.torsional_friction;
  wo.torque_origin = object.bounds.centre();
  if (!contacts.empty() && !forceClosure(contacts, wo).force_closure) fail(c, "not force closure");
  return c;
}

}  // namespace graspgen
