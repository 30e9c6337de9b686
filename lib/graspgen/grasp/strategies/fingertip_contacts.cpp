// contacts: fingertips, Alg. 2 of the paper: fingers placed one by one, thumb first, each on the
// surface points its workspace spheres hold (the contact point tree), by finger IK, the contact
// filters and collision tests; fingers with fewer than 3 free joints close instead.
#include "graspgen/grasp/strategies/fingertip_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "graspgen/grasp/closing_joints.hpp"
#include "graspgen/grasp/contact_filters.hpp"
#include "graspgen/grasp/contact_surface.hpp"
#include "graspgen/grasp/hand_object_tests.hpp"
#include "graspgen/grasp/palm_placement.hpp"
#include "graspgen/grasp/planner_stages.hpp"
#include "graspgen/grasp/stage_timer.hpp"
#include "graspgen/hand/finger_ik.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

namespace graspgen {

ContactStatus filterVerdict(const PlannerModel& m, PlannerData& d, int finger, const SurfaceContact& sm) {
  const Finger& F = m.hand.fingers[finger];
  const auto col = std::find(F.joints.begin(), F.joints.end(), F.abduction) - F.joints.begin();
  const Eigen::Matrix3Xd J = withoutColumn(fingertipJacobian(m.hand, d.hand, finger), F.abduction >= 0 ? int(col) : -1);
  if (forceEllipsoidAngle(J, d.X_PO.linear() * sm.n) > m.options.force_ellipsoid_angle) return ContactStatus::FilteredForceEllipsoid;
  if (sm.sharp_edge_distance < m.options.sharp_edge_distance) return ContactStatus::FilteredSharpEdge;
  return ContactStatus::Contact;
}

void restoreFinger(const PlannerModel& m, PlannerData& d, int finger) {
  d.q = d.q_saved;
  fingerForwardKinematics(m.hand, d.hand, d.q, finger);
  poseFinger(m.hand, d.hand, d.X_OP, finger, d.collision);
}

Candidate tryContact(const PlannerModel& m, PlannerData& d, int finger, int s, bool want_fallback) {
  const Finger& F = m.hand.fingers[finger];
  const SurfaceSample& sample = m.object.samples[s];
  const Vec3 target_P = d.X_PO * (sample.p + F.tip_radius * sample.n);
  d.q_saved = d.q;
  SurfaceContact contact{sample.p, sample.n, sample.triangle, sample.curvature_score, sample.sharp_edge_distance};
  {
    StageTimer timer(d.outcome.counts.t_ik);
    FingerIKRequest req;
    req.locked = &d.locked;
    const FingerIKResult ik = solveFingerIK(m.hand, d.hand, finger, target_P, d.q, req);
    if (!ik.reached) {
      ++d.outcome.counts.ik_failures;
      d.q = d.q_saved;
      return Candidate::Rejected;
    }
    // d.hand holds the finger's kinematics at d.q (solveFingerIK leaves its scratch there)
  }
  return judgeCandidate(m, d, finger, contact, want_fallback);
}

Candidate judgeCandidate(const PlannerModel& m, PlannerData& d, int finger, SurfaceContact contact, bool want_fallback) {
  {
    StageTimer timer(d.outcome.counts.t_filters);
    contact.verdict = filterVerdict(m, d, finger, contact);
  }
  const bool passes = contact.verdict == ContactStatus::Contact;
  if (!passes && !want_fallback) {
    d.q = d.q_saved;  // poses are refreshed by whoever uses this finger next
    return Candidate::Rejected;
  }
  poseFinger(m.hand, d.hand, d.X_OP, finger, d.collision);
  if (fingerCollides(m, d, finger)) {
    restoreFinger(m, d, finger);
    return Candidate::Rejected;
  }
  if (passes) {
    d.tips[finger] = contact;
    return Candidate::Accepted;
  }
  d.fallback_q = d.q;
  d.fallback_contact = contact;
  restoreFinger(m, d, finger);
  return Candidate::Filtered;
}

Placement takeFallback(const PlannerModel& m, PlannerData& d, int finger, bool have_fallback) {
  // no candidate survives the filters: the first reachable, collision-free one is taken, as in the
  // paper (its finger configuration is kept, the contact is then filtered out)
  if (!have_fallback) return Placement::AtRest;
  d.q = d.fallback_q;
  d.tips[finger] = d.fallback_contact;
  ++(d.fallback_contact.verdict == ContactStatus::FilteredForceEllipsoid ? d.outcome.counts.filtered_force_ellipsoid : d.outcome.counts.filtered_sharp_edge);
  fingerForwardKinematics(m.hand, d.hand, d.q, finger);
  poseFinger(m.hand, d.hand, d.X_OP, finger, d.collision);
  return Placement::Filtered;
}

bool workspaceHoldsSample(const PlannerModel& m, PlannerData& d, int finger) {
  const double r = m.hand.fingers[finger].tip_radius;
  for (const WorkspaceSphere& s : m.workspace.fingers[finger].spheres)
    if (m.object.tree().anyInSphere(d.X_OP * s.centre_P, s.radius + r)) return true;
  return false;
}

double tipGap(const PlannerModel& m, PlannerData& d, int finger, Vec3& closest, int& triangle) {
  const Finger& F = m.hand.fingers[finger];
  const Vec3 tip_O = d.X_OP * fingertipCentre(m.hand, d.hand, finger);
  triangle = -1;
  // every surface point lies within about one step of a sample: no sample that near, no touch
  // (and, the sweep moving the tip less than its radius a step, it cannot have sunk deep unseen)
  const double reach = F.tip_radius + 1.5 * m.object.options.sample_step;
  if (!m.object.tree().anyInSphere(tip_O, reach)) return reach - F.tip_radius;
  const double dist = m.object.surface().surfaceDistance(tip_O, &closest, &triangle);
  return m.object.surface().inside(tip_O) ? -dist - F.tip_radius : dist - F.tip_radius;
}

SurfaceContact touchingContact(const PlannerModel& m, PlannerData& d, int finger, const Vec3& closest, int tri) {
  const Vec3 tip_O = d.X_OP * fingertipCentre(m.hand, d.hand, finger);
  SurfaceContact c;
  c.p = closest;
  // the sphere touches where the surface is nearest its centre: the normal points back at it
  c.n = (tip_O - closest).normalized();
  c.triangle = tri;
  surfaceProperties(m, closest, tri, c.curvature_score, c.sharp_edge_distance);
  return c;
}
Candidate sweepClosed(const PlannerModel& m, PlannerData& d, int finger, const std::vector<int>& closing, bool want_fallback) {
  const Finger& F = m.hand.fingers[finger];
  ++d.outcome.counts.closing_sweeps;
  d.q_saved = d.q;
  const VecX& q0 = d.q_saved;
  VecX& q1 = d.q_close;
  farLimits(m.hand, closing, q0, q1);
  auto at = [&](double t) {
    for (int j : closing) d.q[j] = q0[j] + t * (q1[j] - q0[j]);
    fingerForwardKinematics(m.hand, d.hand, d.q, finger);
  };
  auto give_up = [&]() {
    d.q = d.q_saved;  // poses are refreshed by whoever uses this finger next
    return Candidate::Rejected;
  };
  // steps small enough that the fingertip centre moves less than its radius: the sphere cannot
  // jump over a wall (revolute joints move it by at most |dq| times the finger's reach)
  at(0.0);
  const Vec3 tip0 = fingertipCentre(m.hand, d.hand, finger);
  const double reach = (tip0 - d.hand.X_PL[F.links.front()].translation()).norm() + F.tip_radius;
  double travel = 0;
  for (int j : closing)  // a prismatic joint moves the tip by |dq| itself
    travel += std::abs(q1[j] - q0[j]) * (m.prismatic_q[j] ? 1.0 : reach);
  const int n = std::clamp(int(std::ceil(travel / F.tip_radius)), 1, 1000);
  Vec3 closest;
  int tri = -1;
  double lo = 0, g = 0;
  {
    StageTimer timer(d.outcome.counts.t_search);
    if (tipGap(m, d, finger, closest, tri) < -m.options.contact_tolerance) return give_up();  // starts sunk
    int k = 1;
    for (; k <= n; ++k) {
      at(double(k) / n);
      g = tipGap(m, d, finger, closest, tri);
      if (g <= 0.25 * m.options.contact_tolerance) break;
      lo = double(k) / n;
    }
    if (k > n) return give_up();  // closes without touching
    // bisect between the last free step and the first touching one to the touching configuration
    double hi = double(k) / n;
    for (int it = 0; it < 40 && std::abs(g) > 0.25 * m.options.contact_tolerance; ++it) {
      const double mid = 0.5 * (lo + hi);
      at(mid);
      g = tipGap(m, d, finger, closest, tri);
      (g > 0 ? lo : hi) = mid;
    }
    if (std::abs(g) > 0.25 * m.options.contact_tolerance || tri < 0) return give_up();
  }
  // another link (or the rest of the tip link) in the way before the fingertip touched: the
  // collision check rejects it, the finger would have stopped there without a fingertip contact
  return judgeCandidate(m, d, finger, touchingContact(m, d, finger, closest, tri), want_fallback);
}

Placement closeFinger(const PlannerModel& m, PlannerData& d, int finger) {
  const Finger& F = m.hand.fingers[finger];
  closingJoints(m.hand, d.locked, finger, d.closing);
  if (d.closing.empty()) return Placement::AtRest;
  // the hierarchy still prunes: no surface point within the finger's workspace, nothing to touch
  if (m.options.use_hierarchy) {
    StageTimer timer(d.outcome.counts.t_search);
    if (!workspaceHoldsSample(m, d, finger)) return Placement::AtRest;
  }
  // a free abduction: its current (rest) value, then kSpreads interior values evenly spaced
  constexpr int kSpreads = 4;
  const bool spread_free = F.abduction >= 0 && !d.locked[F.abduction];
  const double a0 = spread_free ? d.q[F.abduction] : 0.0;
  const double lo = spread_free ? m.hand.q_lower[F.abduction] : 0.0, hi = spread_free ? m.hand.q_upper[F.abduction] : 0.0;
  d.q_start = d.q;
  bool have_fallback = false;
  for (int i = 0; i <= (spread_free ? kSpreads : 0); ++i) {
    d.q = d.q_start;
    if (spread_free) d.q[F.abduction] = i == 0 ? a0 : lo + (hi - lo) * i / (kSpreads + 1);
    ++d.outcome.counts.candidates;
    const Candidate c = sweepClosed(m, d, finger, d.closing, !have_fallback);
    if (c == Candidate::Accepted) return Placement::Accepted;
    have_fallback |= c == Candidate::Filtered;
  }
  d.q = d.q_start;
  fingerForwardKinematics(m.hand, d.hand, d.q, finger);
  poseFinger(m.hand, d.hand, d.X_OP, finger, d.collision);
  return takeFallback(m, d, finger, have_fallback);
}

bool opposesThumb(const PlannerModel& m, PlannerData& d, int finger, const Vec3& n_O) {
  // a finger pushing the same way as the thumb can only add to a grasp that other fingers hold;
  // contact sets whose forces do not oppose through the object almost never reach force closure
  if (finger == 0 || !m.options.require_opposition || d.tips[0].triangle < 0 || d.tips[0].verdict != ContactStatus::Contact) return true;
  return n_O.dot(d.tips[0].n) <= 0.0;
}

namespace {

// the candidates in d.ordered (sorted, nearest first) in turn: true on the first Accepted one;
// have_fallback is set once a Filtered one is kept
bool tryOrdered(const PlannerModel& m, PlannerData& d, int finger, bool& have_fallback) {
  for (const auto& [d2, s] : d.ordered) {
    d.visited[s] = d.stamp;
    ++d.outcome.counts.candidates;
    const Candidate c = tryContact(m, d, finger, s, !have_fallback);
    if (c == Candidate::Accepted) return true;
    have_fallback |= c == Candidate::Filtered;
  }
  return false;
}

// the baseline without the hierarchy: every surface point, nearest the first sphere first
void orderAllSamples(const PlannerModel& m, PlannerData& d, int finger) {
  const Finger& F = m.hand.fingers[finger];
  const Vec3 c_O = d.X_OP * m.workspace.fingers[finger].spheres.front().centre_P;
  d.ordered.clear();
  for (size_t s = 0; s < m.object.samples.size(); ++s) {
    const auto& sm = m.object.samples[s];
    d.ordered.emplace_back((sm.p + F.tip_radius * sm.n - c_O).squaredNorm(), int(s));
  }
  std::sort(d.ordered.begin(), d.ordered.end());
}

// a frame built from a chord (p, q): the thumb was put to touch p and the fingers to touch q.
// Candidates in the finger's spheres are tried nearest that point first, at most
// thumb_candidates / finger_candidates of them: the search order of the spheres tries the
// far candidates first, and a frame whose finger touches nowhere near its point is a frame
// the chord did not fit (the rest of it is rarely worth the IK and collision tests)
void orderNearTarget(const PlannerModel& m, PlannerData& d, int finger) {
  const Finger& F = m.hand.fingers[finger];
  const Vec3& target = finger == 0 ? d.targets[0] : d.targets[1];
  const int cap = finger == 0 ? m.options.thumb_candidates : m.options.finger_candidates;
  StageTimer timer(d.outcome.counts.t_search);
  // one tree query over the sphere set's bounding ball, then membership in the spheres' union
  const auto& [b_P, b_r] = m.sphere_bounds[finger];
  const SphereUnion& spheres = m.sphere_unions[finger];
  d.query.clear();
  m.object.tree().querySphere(d.X_OP * b_P, b_r + F.tip_radius, d.query);
  d.ordered.clear();
  for (int s : d.query) {
    const auto& sm = m.object.samples[s];
    if (!opposesThumb(m, d, finger, sm.n) || !spheres.contains(d.X_PO * (sm.p + F.tip_radius * sm.n))) continue;
    d.ordered.emplace_back((sm.p - target).squaredNorm(), s);
  }
  // the nearest cap of them, nearest first ((d2, index) pairs are distinct: a whole sort's order)
  if (cap > 0 && d.ordered.size() > size_t(cap)) {
    std::nth_element(d.ordered.begin(), d.ordered.begin() + cap, d.ordered.end());
    d.ordered.resize(size_t(cap));
  }
  std::sort(d.ordered.begin(), d.ordered.end());
}

// the candidates of one workspace sphere not tried in an earlier sphere, nearest its centre first
void orderInSphere(const PlannerModel& m, PlannerData& d, int finger, const WorkspaceSphere& sphere) {
  const Finger& F = m.hand.fingers[finger];
  const Vec3 c_O = d.X_OP * sphere.centre_P;
  {
    StageTimer timer(d.outcome.counts.t_search);
    d.query.clear();
    // a surface point p is a candidate when the fingertip centre p + r n lies in the sphere,
    // so p itself lies within radius + r of the centre
    m.object.tree().querySphere(c_O, sphere.radius + F.tip_radius, d.query);
    d.ordered.clear();
    const double r2 = sphere.radius * sphere.radius;
    for (int s : d.query) {
      if (d.visited[s] == d.stamp) continue;
      const auto& sm = m.object.samples[s];
      if (!opposesThumb(m, d, finger, sm.n)) continue;
      const double d2 = (sm.p + F.tip_radius * sm.n - c_O).squaredNorm();
      if (d2 <= r2) d.ordered.emplace_back(d2, s);
    }
  }
  std::sort(d.ordered.begin(), d.ordered.end());
}

}  // namespace

Placement placeFinger(const PlannerModel& m, PlannerData& d, int finger) {
  d.tips[finger].triangle = -1;
  const Finger& F = m.hand.fingers[finger];
  int free_joints = 0;
  for (int j : F.joints) free_joints += !d.locked[j];
  if (free_joints < 3) return closeFinger(m, d, finger);
  if (++d.stamp == 0) {  // wrapped: clear the stamps once every 2^32 searches
    std::fill(d.visited.begin(), d.visited.end(), 0);
    d.stamp = 1;
  }
  bool have_fallback = false;
  if (!m.options.use_hierarchy || d.targets) {
    if (!m.options.use_hierarchy) orderAllSamples(m, d, finger);
    else orderNearTarget(m, d, finger);
    return tryOrdered(m, d, finger, have_fallback) ? Placement::Accepted : takeFallback(m, d, finger, have_fallback);
  }
  for (const WorkspaceSphere& sphere : m.workspace.fingers[finger].spheres) {
    orderInSphere(m, d, finger, sphere);
    if (tryOrdered(m, d, finger, have_fallback)) return Placement::Accepted;
  }
  return takeFallback(m, d, finger, have_fallback);
}

bool FingertipContacts::frameCanHoldGrasp(const PlannerModel& m, PlannerData& d) const {
  // 3.2: no thumb, no stable grasp; drop the frame before any IK when the thumb reaches nothing
  if (!m.options.use_hierarchy) return true;
  StageTimer timer(d.outcome.counts.t_rejection);
  return workspaceHoldsSample(m, d, 0) || d.outcome.end(FrameStage::SampleFrame, &PlannerStats::rejected_early);
}

bool FingertipContacts::placePalm(const PlannerModel& m, PlannerData& d) const {
  startAtRest(m, d);
  return !palmCollides(m, d) || d.outcome.end(FrameStage::PlacePalm, &PlannerStats::palm_collisions);
}

bool FingertipContacts::placeFingers(const PlannerModel& m, PlannerData& d) const {
  PlannerStats& st = d.outcome.counts;
  const int nf = int(m.hand.fingers.size());
  int good = 0;  // fingers placed on a contact that passes the filters
  d.outcome.sizeFingers(size_t(nf));
  for (int fi = 0; fi < nf; ++fi) {
    FingerStats& fs = st.fingers[fi];
    ++fs.searched;
    const Placement placed = placeFinger(m, d, fi);
    if (placed != Placement::AtRest) {
      ++st.fingers_placed;
      good += placed == Placement::Accepted;
      ++(placed == Placement::Accepted ? fs.contact : fs.filtered);
    } else {
      ++fs.at_rest;
      // no contact: the finger stays stretched, and must then be free of collision itself
      ++st.fingers_at_rest;
      fingerForwardKinematics(m.hand, d.hand, d.q, fi);  // the IK may have left scratch poses
      poseFinger(m.hand, d.hand, d.X_OP, fi, d.collision);
      if (fingerCollides(m, d, fi)) return d.outcome.end(FrameStage::PlaceFingers, &PlannerStats::rest_finger_collisions);
    }
    for (int j : m.hand.fingers[fi].joints) d.locked[j] = true;
    // the contacts that will survive the filters cannot reach min_contacts any more: the frame is
    // lost whatever the remaining fingers do, so stop here (same list, much less work)
    // 3.5: "we start from the thumb as no stable grasp can be obtained without it"
    if (good + (nf - fi - 1) < m.options.min_contacts || (fi == 0 && placed != Placement::Accepted && m.options.require_thumb))
      return d.outcome.end(FrameStage::PlaceFingers, &PlannerStats::too_few_contacts);
  }
  // the contacts that passed the filters (3.6.1), in finger order
  for (const SurfaceContact& c : d.tips) {
    if (c.triangle < 0) continue;
    ++d.placed;
    if (c.verdict == ContactStatus::Contact) d.contact_points.push_back({c.p, c.n});
  }
  return true;
}

void FingertipContacts::describeContacts(const PlannerModel& m, const PlannerData& d, Grasp& g) const {
  for (size_t fi = 0; fi < m.hand.fingers.size(); ++fi) {
    FingerContact fc;
    fc.finger = m.hand.fingers[fi].name;
    fc.status = ContactStatus::Rest;
    const SurfaceContact& sm = d.tips[fi];
    if (sm.triangle >= 0) {
      fc.p_O = sm.p;
      fc.n_O = sm.n;
      fc.triangle = sm.triangle;
      fc.curvature_score = sm.curvature_score;
      fc.status = sm.verdict;
      fc.in_contact = sm.verdict == ContactStatus::Contact;
    }
    g.fingers.push_back(fc);
  }
}

}  // namespace graspgen
