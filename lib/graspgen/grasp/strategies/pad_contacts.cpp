#include "graspgen/grasp/strategies/pad_contacts.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/core/error.hpp"
#include "graspgen/grasp/closing_joints.hpp"
#include "graspgen/grasp/contact_surface.hpp"
#include "graspgen/grasp/planner_stages.hpp"
#include "graspgen/grasp/stage_timer.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

namespace graspgen {
namespace {

// a sweep step moves any pad by at most this (m): thinner than a pad, so none passes through a wall
constexpr double kStep = 0.001;
// bisection steps between the last free and the first touching step (1 mm / 2^14: 0.06 um)
constexpr int kBisections = 14;
// a pad that touched stops this far (m) from the surface: a re-check finds the hand free
constexpr double kBackoff = 1e-4;
// the fingertips close toward each other within 45 deg, and a pad's contact faces its closing
// direction within 45 deg
const double kPadCone = std::cos(M_PI / 4);
// the distance queries clear a shape only this far (m) from touching (FCL decides nearer)
constexpr double kMargin = 1e-5;

// the closing direction of finger f's fingertip at the data's configuration: its Jacobian along
// dq (palm frame, not normalised)
Vec3 tipVelocity(const HandModel& hand, const HandData& data, int f, const VecX& dq) {
  const Finger& F = hand.fingers[size_t(f)];
  const Eigen::Matrix3Xd J = fingertipJacobian(hand, data, f);
  Vec3 v = Vec3::Zero();
  for (size_t k = 0; k < F.joints.size(); ++k) v += J.col(Eigen::Index(k)) * dq[F.joints[k]];
  return v;
}

}  // namespace

PadModel makePadModel(const HandModel& hand) {
  const std::string& file = hand.yaml_path;
  if (hand.fingers.size() != 2)
    throw Error(file, "fingers", "contacts: pads needs exactly two fingers (the two pads), the hand has " + std::to_string(hand.fingers.size()),
                "use contacts: fingertips or links for this hand, or list its two pad fingers");
  PadModel m;
  m.q_open = hand.q_rest;
  for (const Finger& F : hand.fingers)
    for (int j : F.joints)
      if (j != F.abduction && std::find(m.closing.begin(), m.closing.end(), j) == m.closing.end()) m.closing.push_back(j);
  std::sort(m.closing.begin(), m.closing.end());
  farLimits(hand, m.closing, hand.q_rest, m.q_closed);
  HandData data = makeHandData(hand);
  forwardKinematics(hand, data, hand.q_rest);
  const Vec3 c0 = fingertipCentre(hand, data, 0), c1 = fingertipCentre(hand, data, 1);
  const VecX dq = m.q_closed - m.q_open;
  const Vec3 v0 = tipVelocity(hand, data, 0, dq), v1 = tipVelocity(hand, data, 1, dq);
  const Vec3 gap = c1 - c0;
  // both fingertips move, toward each other along about one line (within 45 deg)
  const bool opposing = v0.norm() > 1e-9 && v1.norm() > 1e-9 && gap.norm() > 1e-6 &&
                        v0.normalized().dot(gap.normalized()) > kPadCone && v1.normalized().dot(-gap.normalized()) > kPadCone;
  if (!opposing)
    throw Error(file, "fingers", "contacts: pads needs two fingers whose fingertips close toward each other from the rest pose (" +
                                     hand.fingers[0].name + " and " + hand.fingers[1].name + " do not)",
                "set an open 'rest' (e.g. the finger joints at their open limit) and put each tip_offset on its pad");
  HandGraspAxis& a = m.axis;
  a.thumb_P = c0;
  a.fingers_P = c1;
  a.thumb_push_P = v0.normalized();
  a.fingers_push_P = v1.normalized();
  a.axis_P = (a.thumb_push_P - a.fingers_push_P).normalized();
  a.centre_P = 0.5 * (c0 + c1);
  Vec3 u = a.centre_P - a.centre_P.dot(a.axis_P) * a.axis_P;
  if (u.norm() < 1e-6) u = a.axis_P.unitOrthogonal();
  a.approach_P = u.normalized();
  a.opening = a.max_opening = gap.norm();
  a.thumb_tip_P = {c0};  // frames for pads put the centre, not a thumb, at the chord
  // link pairs that overlap at rest are seams of the model, not collisions
  HandCollisionData cd = makeHandCollisionData(hand);
  poseHand(hand, data, Pose::Identity(), cd);
  const size_t links = hand.links.size();
  m.rest_overlap.assign(links, std::vector<bool>(links, false));
  for (size_t i = 0; i < links; ++i)
    for (size_t k = 0; k < links; ++k) m.rest_overlap[i][k] = i != k && linksCollide(hand, cd, int(i), int(k));
  const Vec3 faces[2] = {gap.normalized(), -gap.normalized()};  // the pads face each other
  for (int f = 0; f < 2; ++f) {
    const Finger& F = hand.fingers[size_t(f)];
    const Vec3 c = f == 0 ? c0 : c1;
    double face = -std::numeric_limits<double>::infinity();
    for (const LinkShape& s : hand.links[size_t(F.tip_link)].shapes)
      for (const Vec3& v : s.mesh.vertices) face = std::max(face, (data.X_PL[size_t(F.tip_link)] * (s.X_LS * v) - c).dot(faces[f]));
    m.face_depth.push_back(std::clamp(face, 0.0, F.tip_radius));
  }
  for (const Pose& X : data.X_PL) m.retreat_max = std::max(m.retreat_max, X.translation().norm());
  m.retreat_max += 0.05;
  return m;
}

HandGraspAxis padGraspAxis(const HandModel& hand) { return makePadModel(hand).axis; }


namespace {

enum class Sweep { Open, Touched, Blocked };

bool padLinkHitsObject(const PlannerModel& m, PlannerData& d, int l) {
  const Pose X_OL = d.X_OP * d.hand.X_PL[l];
  const auto& shapes = d.collision.objects[l];
  for (size_t i = 0; i < shapes.size(); ++i) {
    const auto& [c_L, r] = m.link_balls[l][i];
    const Vec3 c_O = X_OL * c_L;
    // a shape whose bounding ball clears the surface is wholly in or out, as the ball's centre is;
    // else its witness point (a point of the shape: verify's buried test) tells
    if (m.object.surface().distanceBeyond(c_O, r + kMargin, &d.nearest_triangle[l][i]) > r + kMargin) {
      if (m.object.surface().inside(c_O)) return true;
      continue;
    }
    const LinkShape& shape = m.hand.links[l].shapes[i];
    if (m.object.surface().inside(X_OL * shape.X_LS * shape.p_S_witness)) return true;
    if (!shapes[i]->getAABB().overlap(m.object_collision.aabb())) continue;
    fcl::CollisionResultd res;
    m.object_collision.collide(*shapes[i], fcl::CollisionRequestd(), res);
    if (res.isCollision()) return true;
  }
  return false;
}

bool padLinksTouch(const PlannerModel& m, PlannerData& d, int a, int b) {
  if (m.hand.collisionAllowed(a, b) || m.pads->rest_overlap[a][b]) return false;
  for (size_t i = 0; i < m.link_balls[a].size(); ++i)
    for (size_t k = 0; k < m.link_balls[b].size(); ++k) {
      const auto& [ca, ra] = m.link_balls[a][i];
      const auto& [cb, rb] = m.link_balls[b][k];
      if ((d.hand.X_PL[a] * ca - d.hand.X_PL[b] * cb).norm() > ra + rb + kMargin) continue;
      const auto &A = *d.collision.objects[a][i], &B = *d.collision.objects[b][k];
      if (!A.getAABB().overlap(B.getAABB())) continue;
      fcl::CollisionResultd res;
      fcl::collide(&A, &B, fcl::CollisionRequestd(), res);
      if (res.isCollision()) return true;
    }
  return false;
}

bool padHandHitsObject(const PlannerModel& m, PlannerData& d) {
  for (size_t l = 0; l < m.hand.links.size(); ++l)
    if (padLinkHitsObject(m, d, int(l))) return true;
  return false;
}

bool padRetreat(const PlannerModel& m, PlannerData& d) {
  StageTimer timer(d.outcome.counts.t_collision);
  const Vec3 back_O = -(d.pad.X_start.linear() * m.pads->axis.approach_P);
  const Pose X0 = d.pad.X_start;
  auto at_offset = [&](double s) {
    d.X_OP = X0;
    d.X_OP.translation() += s * back_O;
    poseHand(m.hand, d.hand, d.X_OP, d.collision);
  };
  at_offset(0.0);
  if (!padHandHitsObject(m, d)) return true;  // free: the frame's stand-off stands
  // 5 mm steps back, then bisection to 0.16 mm of the first free offset
  constexpr double kRetreatStep = 0.005;
  double lo = 0, hi = -1;
  for (double s = kRetreatStep; s <= m.pads->retreat_max + 1e-12; s += kRetreatStep) {
    at_offset(s);
    if (!padHandHitsObject(m, d)) { hi = s; break; }
    lo = s;
  }
  if (hi < 0) return false;
  for (int it = 0; it < 5; ++it) {
    const double mid = 0.5 * (lo + hi);
    at_offset(mid);
    (padHandHitsObject(m, d) ? lo : hi) = mid;
  }
  at_offset(hi + kBackoff);
  return !padHandHitsObject(m, d);
}

void padsAt(const PlannerModel& m, PlannerData& d, double t) {
  for (int j : d.pad.moving) d.q[j] = d.pad.q0[j] + t * (d.pad.q1[j] - d.pad.q0[j]);
  forwardKinematics(m.hand, d.hand, d.q);
  d.X_OP = d.pad.X_start;
  if (d.pad.anchor >= 0) d.X_OP.translation() -= d.pad.X_start.linear() * (fingertipCentre(m.hand, d.hand, d.pad.anchor) - d.pad.anchor_tip_P);
  poseHand(m.hand, d.hand, d.X_OP, d.collision);
}

bool padTouches(const PlannerModel& m, PlannerData& d, int f) {
  for (int l : m.hand.fingers[f].links)
    if (padLinkHitsObject(m, d, l)) return true;
  return false;
}

bool padBlocked(const PlannerModel& m, PlannerData& d) {
  // while the palm shifts, every link that is not a free pad's must stay off the object
  if (d.pad.anchor >= 0)
    for (size_t l = 0; l < m.hand.links.size(); ++l) {
      const int f = m.hand.links[l].finger;
      if ((f < 0 || !d.pad.free[f]) && padLinkHitsObject(m, d, int(l))) {
        if (f < 0) d.pad.palm_hit = true;  // the frame's outcome (counted after the filters)
        else ++d.outcome.counts.finger_object_collisions;
        return true;
      }
    }
  // a moving link against every other link (the pads closing on each other: nothing between them)
  for (int f = 0; f < 2; ++f) {
    bool moves = false;
    for (int j : d.pad.moving) moves |= std::find(m.hand.fingers[f].joints.begin(), m.hand.fingers[f].joints.end(), j) != m.hand.fingers[f].joints.end();
    if (!moves) continue;
    for (int l : m.hand.fingers[f].links)
      for (size_t k = 0; k < m.hand.links.size(); ++k)
        if (m.hand.links[k].finger != f && padLinksTouch(m, d, l, int(k))) {
          ++d.outcome.counts.finger_finger_collisions;
          return true;
        }
  }
  return false;
}

Sweep padSweep(const PlannerModel& m, PlannerData& d) {
  StageTimer timer(d.outcome.counts.t_collision);
  ++d.outcome.counts.closing_sweeps;
  // travel: the farthest a pad moves relative to the object (twice its own when the palm follows)
  padsAt(m, d, 0.0);
  const VecX dq = d.pad.q1 - d.pad.q0;
  d.pad.travel = 0;
  for (int f = 0; f < 2; ++f) {
    VecX dq_moving = VecX::Zero(dq.size());
    for (int j : d.pad.moving) dq_moving[j] = dq[j];
    d.pad.travel = std::max(d.pad.travel, tipVelocity(m.hand, d.hand, f, dq_moving).norm() * (d.pad.anchor >= 0 ? 2.0 : 1.0));
  }
  const int n = std::clamp(int(std::ceil(d.pad.travel / kStep)), 1, 1000);
  auto anyFreeTouches = [&]() { return (d.pad.free[0] && padTouches(m, d, 0)) || (d.pad.free[1] && padTouches(m, d, 1)); };
  double lo = 0;
  int k = 1;
  bool touched = false;
  for (; k <= n; ++k) {
    padsAt(m, d, double(k) / n);
    if (anyFreeTouches()) { touched = true; break; }
    if (padBlocked(m, d)) return Sweep::Blocked;
    lo = double(k) / n;
  }
  if (!touched) return Sweep::Open;
  double hi = double(k) / n;
  for (int it = 0; it < kBisections; ++it) {
    const double mid = 0.5 * (lo + hi);
    padsAt(m, d, mid);
    (anyFreeTouches() ? hi : lo) = mid;
  }
  d.pad.t_hit = hi;
  d.pad.t_free = std::max(0.0, lo - kBackoff / std::max(d.pad.travel, 1e-9));
  padsAt(m, d, d.pad.t_free);
  if (padBlocked(m, d)) return Sweep::Blocked;
  return Sweep::Touched;
}

double distanceToLink(PlannerData& d, int link, const Vec3& p_O) {
  d.pad.probe->setTransform(fcl::Transform3d(Eigen::Translation3d(p_O)));
  d.pad.probe->computeAABB();
  double dist = std::numeric_limits<double>::infinity();
  for (const auto& co : d.collision.objects[link]) {
    fcl::DistanceResultd res;
    fcl::distance(co.get(), d.pad.probe.get(), fcl::DistanceRequestd(), res);
    dist = std::min(dist, res.min_distance);
  }
  return dist;
}

bool padContact(const PlannerModel& m, PlannerData& d, int f, PadTouch& out) {
  const Finger& F = m.hand.fingers[f];
  // where the pad meets the object (it overlaps by the last bisection step): its touch point
  // (linkTouchPoint: the patch's middle on a face or a line for a primitive pad), snapped onto the mesh
  Vec3 touch;
  if (!linkTouchPoint(m.hand, d.collision, F.tip_link, m.object_collision, m.object.mesh, touch)) return false;
  Vec3 p;
  int tri = -1;
  m.object.surface().surfaceDistance(touch, &p, &tri);
  if (tri < 0 || distanceToLink(d, F.tip_link, p) > m.options.contact_tolerance) return false;
  // on the pad's face: as far ahead of the fingertip centre as the face (PadModel::face_depth; its
  // side faces and the rest of the finger are not), toward the other pad (a four-bar's pads move
  // forward as well as inward: their closing direction is not their face's normal), the surface
  // facing the pad
  const Vec3 n = m.object.mesh.faceNormal(tri);
  const Vec3 tip_O = d.X_OP * fingertipCentre(m.hand, d.hand, f);
  const Vec3 dir = (d.X_OP * fingertipCentre(m.hand, d.hand, 1 - f) - tip_O).normalized();
  if ((p - tip_O).dot(dir) < m.pads->face_depth[size_t(f)] - m.options.contact_tolerance || -n.dot(dir) < kPadCone) return false;
  out.placed = true;
  out.p = p;
  out.n = n;
  out.triangle = tri;
  double sharp = 0;
  surfaceProperties(m.object, p, tri, m.options.sharp_edge_distance, out.curvature_score, sharp);
  out.passes = sharp >= m.options.sharp_edge_distance;
  return true;
}

bool padFinalCheck(const PlannerModel& m, PlannerData& d) {
  StageTimer timer(d.outcome.counts.t_collision);
  for (size_t l = 0; l < m.hand.links.size(); ++l)
    if (padLinkHitsObject(m, d, int(l))) { ++d.outcome.counts.finger_object_collisions; return false; }
  for (size_t a = 0; a < m.hand.links.size(); ++a)
    for (size_t b = a + 1; b < m.hand.links.size(); ++b)
      if (linksCollide(m.hand, d.collision, int(a), int(b))) { ++d.outcome.counts.finger_finger_collisions; return false; }
  for (int f = 0; f < 2; ++f) {
    const Vec3 tip_O = d.X_OP * fingertipCentre(m.hand, d.hand, f);
    if (m.object.surface().inside(tip_O) || m.object.surface().surfaceDistance(tip_O) < m.pads->face_depth[size_t(f)] - m.options.contact_tolerance) {
      ++d.outcome.counts.buried_links;
      return false;
    }
  }
  return true;
}

// closes until a pad touches; then the joints that moved it stop: the other pad's own joints go
// on alone, or, when the joints it shares are all that is left, the palm follows the touching
// pad. False when the frame is lost (a sweep blocked or open, a touch off the pad's face)
bool closePads(const PlannerModel& m, PlannerData& d) {
  PadScratch& p = d.pad;
  p.X_start = d.X_OP;
  p.free[0] = p.free[1] = true;
  p.palm_hit = false;
  p.touch[0] = p.touch[1] = PadTouch();
  p.moving = m.pads->closing;
  p.anchor = -1;
  p.q0 = d.q;
  p.q1 = m.pads->q_closed;
  while ((p.free[0] || p.free[1]) && !p.moving.empty()) {
    if (padSweep(m, d) != Sweep::Touched) return false;
    const double t_free = p.t_free;
    padsAt(m, d, p.t_hit);
    int touching = -1;
    bool lost = false;
    for (int fi = 0; fi < 2; ++fi)
      if (p.free[fi] && padTouches(m, d, fi)) {
        p.free[fi] = false;
        touching = fi;
        if (!padContact(m, d, fi, p.touch[fi])) { ++d.outcome.counts.finger_object_collisions; lost = true; }
      }
    if (lost) return false;
    padsAt(m, d, t_free);
    if (!p.free[0] && !p.free[1]) break;
    const int other = 1 - touching;
    const auto& stopped = m.hand.fingers[touching].joints;
    std::vector<int> rest;
    for (int j : p.moving)
      if (std::find(stopped.begin(), stopped.end(), j) == stopped.end()) rest.push_back(j);
    p.X_start = d.X_OP;
    p.q0 = d.q;
    if (!rest.empty()) {
      p.moving = rest;
      continue;
    }
    // centring: the shared joints close the other pad while the touching one stays put
    const auto& shared = m.hand.fingers[other].joints;
    std::vector<int> centring;
    for (int j : p.moving)
      if (std::find(shared.begin(), shared.end(), j) != shared.end()) centring.push_back(j);
    if (p.anchor >= 0 || centring.empty()) return false;
    p.moving = centring;
    p.anchor = touching;
    p.anchor_tip_P = fingertipCentre(m.hand, d.hand, touching);
  }
  return true;
}

}  // namespace

bool PadContacts::placePalm(const PlannerModel& m, PlannerData& d) const {
  d.outcome.sizeFingers(2);
  d.pad.X_start = d.X_OP;
  startAtRest(m, d);
  return padRetreat(m, d) || d.outcome.end(FrameStage::PlacePalm, &PlannerStats::palm_collisions);
}

bool PadContacts::placeFingers(const PlannerModel& m, PlannerData& d) const {
  const bool held = closePads(m, d);
  PlannerStats& st = d.outcome.counts;
  for (int fi = 0; fi < 2; ++fi) {
    const PadTouch& t = d.pad.touch[fi];
    FingerStats& fs = st.fingers[fi];
    ++fs.searched;
    ++(!t.placed ? fs.at_rest : t.passes ? fs.contact : fs.filtered);
    ++(t.placed ? st.fingers_placed : st.fingers_at_rest);
    st.filtered_sharp_edge += t.placed && !t.passes;
    d.placed += t.placed;
    if (t.placed && t.passes) d.contact_points.push_back({t.p, t.n});
  }
  // the frame is lost after the filters have counted it
  d.lost = d.pad.palm_hit ? &PlannerStats::palm_collisions : held ? nullptr : &PlannerStats::too_few_contacts;
  return true;
}

bool PadContacts::confirmPlacement(const PlannerModel& m, PlannerData& d) const { return padFinalCheck(m, d); }

void PadContacts::describeContacts(const PlannerModel& m, const PlannerData& d, Grasp& g) const {
  for (int fi = 0; fi < 2; ++fi) {
    const PadTouch& t = d.pad.touch[fi];
    FingerContact fc;
    fc.finger = m.hand.fingers[fi].name;
    fc.status = t.passes ? ContactStatus::Contact : ContactStatus::FilteredSharpEdge;
    fc.in_contact = t.passes;
    fc.link = m.hand.links[m.hand.fingers[fi].tip_link].name;
    fc.p_O = t.p;
    fc.n_O = t.n;
    fc.triangle = t.triangle;
    fc.curvature_score = t.curvature_score;
    g.fingers.push_back(fc);
  }
}

}  // namespace graspgen
