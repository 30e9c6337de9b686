// contacts: links — power grasps (GraspIt!'s auto-grasp, in graspgen's frames and checks). Each
// finger closes from its rest pose (the pre-shape): its closing joints move together toward their
// far limits; when a link touches the object, the joints that move that link stop and the ones
// beyond it go on (so a proximal contact lets the distal phalanges wrap), until every joint has
// stopped or reached its limit. Every touching link is a point contact with friction, its point
// and normal from the exact nearest points of link and object; force closure over them all.
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/finger_placement.hpp"
#include "graspgen/grasp/frame_sampler.hpp"
#include "graspgen/grasp/stage_timer.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

namespace graspgen {
namespace {

// bisection steps on the closing parameter between the last free and the first touching step
constexpr int kBisections = 14;
// a touching link stops this far (m, at most: travel bounds every point's motion) from the surface
constexpr double kBackoff = 1e-4;

}  // namespace

bool FramePlanner::movingLinksHitObject(int finger, const std::vector<int>& moving, int* touched, int first) {
  const Finger& F = hand_.fingers[finger];
  auto hits = [&](int l) {
    bool moved = false;
    for (int j : moving) moved |= moves_link_[j][l];
    return moved && (coreCrossesSurface(l) || linkCollides(collision_, l, object_collision_) || linkBuried(l));
  };
  if (first >= 0 && hits(first)) {
    if (touched) *touched = first;
    return true;
  }
  for (int l : F.links) {
    if (l == first || !hits(l)) continue;
    if (touched) *touched = l;
    return true;
  }
  return false;
}

bool FramePlanner::fingerHitsHand(int finger) {
  const Finger& F = hand_.fingers[finger];
  for (int l : F.links)
    for (size_t m = 0; m < hand_.links.size(); ++m) {
      const int owner = link_finger_order_[m];
      if (owner == finger && int(m) <= l) continue;  // own links: each pair once
      if (rest_overlap_[l][m]) continue;  // touching in the model's own rest pose: not a stop
      if (linksCollide(hand_, collision_, l, int(m))) return true;
    }
  return false;
}

bool FramePlanner::linkContact(int finger, int link, LinkTouch& out) const {
  // the link overlaps the surface by the last bisection step: the mean of FCL's contact points,
  // snapped onto the mesh (exact closest point and triangle); the normal is the triangle's
  // outward normal (FCL's nearest points are no help here: it leaves them unset at zero distance)
  fcl::CollisionRequestd req(8, true);
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (const auto& co : collision_.objects[link]) {
    fcl::CollisionResultd res;
    object_collision_.collide(*co, req, res);
    for (size_t i = 0; i < res.numContacts(); ++i, ++n) sum += res.getContact(i).pos;
  }
  const bool found = n > 0;
  const Vec3 p_link = found ? Vec3(sum / n) : Vec3::Zero();
  if (!found) return false;
  Vec3 closest;
  int tri = -1;
  if (object_.surface().surfaceDistance(p_link, &closest, &tri) > options_.contact_tolerance || tri < 0) return false;
  out.finger = finger;
  out.link = link;
  out.p = closest;
  out.n = object_.mesh.faceNormal(tri);
  out.triangle = tri;
  double sharp = 0;
  surfaceProperties(closest, tri, out.curvature_score, sharp);
  out.passes = sharp >= options_.sharp_edge_distance;
  return true;
}

bool FramePlanner::handHitsObject() {
  // the same OR over every link and test, in a cheaper order: the link that touched last first
  // (the retreat moves the hand by a step between calls), then the ray test of every link (a
  // certain collision), then FCL and the inside test
  auto hits = [&](int l) {
    return coreCrossesSurface(l) || linkCollides(collision_, l, object_collision_) || linkBuried(l);
  };
  const int links = int(hand_.links.size());
  if (last_hit_link_ >= 0 && last_hit_link_ < links && hits(last_hit_link_)) return true;
  for (int l = 0; l < links; ++l)
    if (l != last_hit_link_ && coreCrossesSurface(l)) {
      last_hit_link_ = l;
      return true;
    }
  for (int l = 0; l < links; ++l)
    if (l != last_hit_link_ && (linkCollides(collision_, l, object_collision_) || linkBuried(l))) {
      last_hit_link_ = l;
      return true;
    }
  return false;
}

bool FramePlanner::retreatUntilFree(PlannerStats& st) {
  StageTimer timer(st.t_collision);
  const Vec3 back_O = -(X_OP_.linear() * axis_->approach_P);
  const Pose X0 = X_OP_;
  auto at = [&](double s) {
    X_OP_ = X0;
    X_OP_.translation() += s * back_O;
    X_PO_ = X_OP_.inverse();
    poseHand(hand_, data_, X_OP_, collision_);
  };
  touches_.clear();
  if (!handHitsObject()) return true;  // already free: the frame's stand-off stands
  // 1 cm steps back, then bisection to 0.3 mm of the first free offset (within contact tolerance)
  constexpr double kStep = 0.01;
  double lo = 0, hi = -1;
  for (double s = kStep; s <= retreat_max_ + 1e-12; s += kStep) {
    at(s);
    if (!handHitsObject()) { hi = s; break; }
    lo = s;
  }
  if (hi < 0) return false;
  for (int it = 0; it < 5; ++it) {
    const double mid = 0.5 * (lo + hi);
    at(mid);
    (handHitsObject() ? lo : hi) = mid;
  }
  // the palm (and every link no finger moves) touching just before the hand came free holds a
  // contact: where it overlaps the surface at the last colliding offset, 0.3 mm from the free one
  if (lo > 0) {
    at(lo);
    for (size_t l = 0; l < hand_.links.size(); ++l) {
      LinkTouch c;
      if (link_finger_order_[l] < 0 && linkCollides(collision_, int(l), object_collision_) && linkContact(-1, int(l), c))
        touches_.push_back(c);
    }
  }
  at(hi + kBackoff);
  return true;
}

void FramePlanner::closeFingerLinks(int finger, PlannerStats& st) {
  const Finger& F = hand_.fingers[finger];
  // per-thread scratch, no allocation per sweep: the closing joints, start and far configurations
  std::vector<int>& moving = closing_;
  moving.clear();
  for (int j : F.joints)
    if (!locked_[j] && j != F.abduction) moving.push_back(j);
  while (!moving.empty()) {
    ++st.closing_sweeps;
    VecX& q0 = q_start_;
    VecX& q1 = q_close_;
    q0 = q_;
    q1 = q0;
    for (int j : moving)
      q1[j] = std::abs(hand_.q_upper[j] - q0[j]) >= std::abs(q0[j] - hand_.q_lower[j]) ? hand_.q_upper[j] : hand_.q_lower[j];
    auto at = [&](double t) {
      for (int j : moving) q_[j] = q0[j] + t * (q1[j] - q0[j]);
      fingerForwardKinematics(hand_, data_, q_, finger);
      poseFinger(hand_, data_, X_OP_, finger, collision_);
    };
    // steps that move any point of the finger by less than a fingertip radius (thinner than a link)
    at(0.0);
    const double reach = (fingertipCentre(hand_, data_, finger) - data_.X_PL[F.links.front()].translation()).norm() + F.tip_radius;
    double travel = 0;
    for (int j : moving) travel += std::abs(q1[j] - q0[j]) * (prismatic_q_[j] ? 1.0 : reach);
    const int n = std::clamp(int(std::ceil(travel / F.tip_radius)), 1, 1000);
    double lo = 0;
    int touched = -1, hit_link = -1;
    bool hit_hand = false;
    {
      StageTimer timer(st.t_collision);
      int k = 1;
      for (; k <= n; ++k) {
        at(double(k) / n);
        if (movingLinksHitObject(finger, moving, &hit_link)) break;
        if (fingerHitsHand(finger)) { hit_hand = true; break; }
        lo = double(k) / n;
      }
      if (k > n) return;  // closed to the limits without touching: q_ at the far limits
      if (!hit_hand) {
        double hi = double(k) / n;
        for (int it = 0; it < kBisections; ++it) {
          const double mid = 0.5 * (lo + hi);
          at(mid);
          // the link that stopped the step (or the last bisection) first: it usually touches again
          (movingLinksHitObject(finger, moving, &hit_link, hit_link) ? hi : lo) = mid;
        }
        at(hi);
        LinkTouch c;
        if (movingLinksHitObject(finger, moving, &touched) && linkContact(finger, touched, c)) touches_.push_back(c);
      }
      // the last free configuration, backed off by kBackoff: a gap of a micrometre passes FCL's
      // boolean test but not every penetration test (a re-check must find the link free too)
      if (!hit_hand) lo = std::max(0.0, lo - kBackoff / std::max(travel, 1e-9));
      at(lo);
    }
    if (hit_hand || touched < 0) return;  // stopped by the hand itself: no contact there
    // the joints that move the touching link stop; those beyond it go on closing
    const size_t before = moving.size();
    moving.erase(std::remove_if(moving.begin(), moving.end(), [&](int j) { return moves_link_[j][touched]; }), moving.end());
    if (moving.size() == before) return;
  }
}

bool FramePlanner::planLinks(std::uint64_t f, Grasp& g, PlannerStats& st) {
  const int nf = int(hand_.fingers.size());
  if (moves_link_.empty()) {
    // link pairs that overlap already at rest (shapes of a URDF that meet at a joint) never stop a finger
    rest_overlap_.assign(hand_.links.size(), std::vector<bool>(hand_.links.size(), false));
    {
      HandData rest = makeHandData(hand_);
      forwardKinematics(hand_, rest, hand_.q_rest);
      HandCollisionData cd = makeHandCollisionData(hand_);
      poseHand(hand_, rest, Pose::Identity(), cd);
      for (size_t a = 0; a < hand_.links.size(); ++a)
        for (size_t b = 0; b < hand_.links.size(); ++b)
          rest_overlap_[a][b] = a != b && linksCollide(hand_, cd, int(a), int(b));
    }
    ensure(axis_ != nullptr, "contacts: links needs the run's grasp axis");
    // never farther back than the hand is long
    retreat_max_ = 0;
    for (const Pose& X : data_.X_PL) retreat_max_ = std::max(retreat_max_, X.translation().norm());
    retreat_max_ += 0.05;
    // which actuated joint moves which link (through the chain of parent joints, couplings too)
    moves_link_.assign(hand_.nq(), std::vector<bool>(hand_.links.size(), false));
    for (size_t l = 0; l < hand_.links.size(); ++l)
      for (int j = hand_.links[l].parent_joint; j >= 0; j = hand_.links[hand_.joints[j].parent_link].parent_joint) {
        const HandJoint& J = hand_.joints[j];
        const int src = J.actuated >= 0 ? J.actuated : J.mimic_source;
        if (src >= 0) moves_link_[src][l] = true;
      }
  }
  if (st.fingers.size() < size_t(nf)) st.fingers.resize(nf);
  if (!retreatUntilFree(st)) { ++st.palm_collisions; return false; }
  // touches_ holds the palm's contacts from the retreat
  for (int fi = 0; fi < nf; ++fi) {
    const size_t before = touches_.size();
    closeFingerLinks(fi, st);
    for (int j : hand_.fingers[fi].joints) locked_[j] = true;
    FingerStats& fs = st.fingers[fi];
    ++fs.searched;
    bool good = false;
    for (size_t i = before; i < touches_.size(); ++i) good |= touches_[i].passes;
    ++(touches_.size() == before ? fs.at_rest : good ? fs.contact : fs.filtered);
    if (touches_.size() > before) ++st.fingers_placed; else ++st.fingers_at_rest;
    for (size_t i = before; i < touches_.size(); ++i) st.filtered_sharp_edge += !touches_[i].passes;
    // as with fingertips (3.5): no grasp without the opposing finger, so a frame whose first finger
    // closes without a contact is dropped before the others close (on the mug and the horse every
    // Barrett force-closure grasp had one; their closing sweeps were ~60 % of the run)
    if (fi == 0 && !good && options_.require_thumb) { ++st.too_few_contacts; return false; }
  }
  std::vector<ContactPoint> contacts;
  for (const LinkTouch& t : touches_)
    if (t.passes) contacts.push_back({t.p, t.n});
  ++st.placed_histogram[std::min<size_t>(touches_.size(), 5)];
  ++st.contact_histogram[std::min<size_t>(contacts.size(), 5)];
  if (int(contacts.size()) < options_.min_contacts) { ++st.too_few_contacts; return false; }
  ++st.with_min_contacts;
  const GraspQuality quality = stability(contacts, st);
  if (!quality.force_closure) { ++st.not_force_closure; return false; }
  ++st.force_closure;

  g = Grasp();
  g.frame_index = f;
  g.X_OP = X_OP_;
  g.contact_count = int(contacts.size());
  g.epsilon = quality.epsilon;
  g.curvature_quality = 1.0;
  // a finger's most distal contact is its entry in `fingers`; its other contacts follow in
  // link_contacts (touches_ are in finger order, base to tip within a finger)
  for (int fi = 0; fi < nf; ++fi) {
    FingerContact fc;
    fc.finger = hand_.fingers[fi].name;
    fc.status = ContactStatus::Rest;
    int last = -1;
    for (size_t i = 0; i < touches_.size(); ++i)
      if (touches_[i].finger == fi) last = int(i);
    if (fi == 0)  // palm contacts first in link_contacts
      for (const LinkTouch& t : touches_)
        if (t.finger < 0) g.link_contacts.push_back(linkFingerContact(t, "palm"));
    for (size_t i = 0; i < touches_.size(); ++i) {
      if (touches_[i].finger != fi) continue;
      const LinkTouch& t = touches_[i];
      const FingerContact c = linkFingerContact(t, fc.finger);
      if (t.passes) g.curvature_quality = std::min(g.curvature_quality, t.curvature_score);
      if (int(i) == last) fc = c;
      else g.link_contacts.push_back(c);
    }
    g.fingers.push_back(fc);
  }
  for (const LinkTouch& t : touches_)
    if (t.finger < 0 && t.passes) g.curvature_quality = std::min(g.curvature_quality, t.curvature_score);
  const auto names = hand_.movableJointNames();
  const VecX values = hand_.movableJointValues(q_);
  for (size_t i = 0; i < names.size(); ++i) g.joints.emplace_back(names[i], values[i]);
  return true;
}

FingerContact FramePlanner::linkFingerContact(const LinkTouch& t, const std::string& finger) const {
  FingerContact c;
  c.finger = finger;
  c.status = t.passes ? ContactStatus::Contact : ContactStatus::FilteredSharpEdge;
  c.in_contact = t.passes;
  c.link = hand_.links[t.link].name;
  c.p_O = t.p;
  c.n_O = t.n;
  c.triangle = t.triangle;
  c.curvature_score = t.curvature_score;
  return c;
}

}  // namespace graspgen
