#include "graspgen/grasp/motion/approach.hpp"

#include <algorithm>
#include <cmath>

#include "graspgen/grasp/hand_object_tests.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/swept_clearance.hpp"
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {
namespace {

// how many touches of a grasp's swept closes its probes keep (MotionScratch::touched_at)
constexpr std::size_t kTouchesKept = 8;

}  // namespace

ApproachCandidates approachCandidates(const PlannerModel& m, const Grasp& g) {
  const Mat3 R = g.X_OP.linear();
  const Vec3 a = (R * m.motion->approach_P).normalized();
  Vec3 u = R * m.motion->axis_P;
  u = (u - u.dot(a) * a).normalized();
  const Vec3 v = a.cross(u);
  std::vector<Vec3> out;
  auto add = [&](const Vec3& c) {
    if (!(c.norm() > 0.5)) return;
    for (const Vec3& o : out)
      if (o.dot(c) > std::cos(10 * M_PI / 180)) return;
    out.push_back(c.normalized());
  };
  add(a);
  Vec3 centroid = Vec3::Zero();
  int n = 0;
  for (const auto* list : {&g.fingers, &g.link_contacts})
    for (const FingerContact& c : *list)
      if (c.status != ContactStatus::Rest) { centroid += c.p_O; ++n; }
  if (n > 0 && (centroid / n - g.X_OP.translation()).norm() > 1e-6) add((centroid / n - g.X_OP.translation()).normalized());
  auto tilted = [&](double deg, const Vec3& w) { add(std::cos(deg * M_PI / 180) * a + std::sin(deg * M_PI / 180) * w); };
  for (const Vec3& w : {u, Vec3(-u), v, Vec3(-v)}) tilted(30, w);
  const std::size_t side_begin = out.size();
  // steeper, toward the side openings between the thumb and the fingers only (across u a hand
  // comes in through its own fingers): the way in of an object wider than the open fingers' cage
  for (const double deg : kSideTilts)
    for (const Vec3& w : {v, Vec3(-v)}) tilted(deg, w);
  return {out, side_begin};
}

Pose palmBackedOff(const Pose& X_grasp, const Vec3& a_O, double back) {
  Pose X = X_grasp;
  X.translation() -= back * a_O;
  return X;
}

namespace {

// the closing as a sweep (closingFree), and each link's speed relative to the palm
struct ClosingSweep {
  HandSweep sweep;
  std::vector<double> joint_speed;
};

ClosingSweep closingSweep(const PlannerModel& m, PlannerData& d, const Vec3& a_O, double backoff) {
  MotionScratch& s = d.motion;
  const int links = int(m.hand.links.size());
  const double c = m.options.motion.clearance;
  ClosingSweep cs;
  HandSweep& sweep = cs.sweep;
  sweep.pose = [&m, &d, a_O, backoff](double t) {
    MotionScratch& ms = d.motion;
    ms.q = ms.q_pre + t * (ms.q_grasp - ms.q_pre);
    poseMotionHand(m, d, ms.q, palmBackedOff(ms.X_grasp, a_O, (1 - t) * backoff));
  };
  cs.joint_speed.assign(links, 0.0);
  for (int l = 0; l < links; ++l)
    for (int j = 0; j < m.hand.nq(); ++j) cs.joint_speed[l] += std::abs(s.q_grasp[j] - s.q_pre[j]) * m.motion->reach[j][l];
  sweep.speed = cs.joint_speed;
  for (double& v : sweep.speed) v += backoff;
  sweep.until.assign(links, 1.0);
  for (int l = 0; l < links; ++l)
    if (s.contact[l]) sweep.until[l] = sweep.speed[l] > c ? 1 - c / sweep.speed[l] : -1.0;
  return cs;
}

// no link checked at t touches the object with the hand posed at t of the sweep
bool poseFree(const PlannerModel& m, PlannerData& d, const HandSweep& sweep, double t) {
  sweep.pose(t);
  for (int l = 0; l < int(m.hand.links.size()); ++l)
    if (sweep.until[l] >= t) {
      poseLinkShapes(m, d, l);
      if (linkTouchesObject(m, d, l)) return false;
    }
  return true;
}

bool probesFree(const PlannerModel& m, PlannerData& d, const HandSweep& sweep) {
  // where this grasp's earlier closes touched first: the closes of one grasp, backed off by
  // other lengths or along other directions, are mostly blocked where an earlier one was
  for (const double t : d.motion.touched_at)
    if (!poseFree(m, d, sweep, t)) return false;
  // a blocked close is most often blocked half way (a finger swept through the object), else as
  // the palm of a long backoff comes near (the Barrett on glmark2's asteroid-high: 97 % of the
  // closes that passed the first three poses touched first at t in [0.75, 0.9]): poses tested
  // first end it without the sweep's many steps up to there
  for (const double t : {0.5, 0.25, 0.75, 0.8, 0.85, 0.9})
    if (!poseFree(m, d, sweep, t)) return false;
  return true;
}

}  // namespace

bool closingProbesFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, double backoff) {
  return probesFree(m, d, closingSweep(m, d, a_O, backoff).sweep);
}

bool closingSweptFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, double backoff) {
  const ClosingSweep cs = closingSweep(m, d, a_O, backoff);
  // the self-collision test before the object's sweep: a tenth of its cost, and it blocks a
  // fifth of the Allegro's closes on glmark2's cat that pass the probes (fingers crossing)
  if (!sweepSelfFree(m, d, cs.sweep, cs.joint_speed, m.options.motion.clearance)) return false;
  double t = 0;
  if (sweepFree(m, d, cs.sweep, m.options.contact_tolerance, &t)) return true;
  std::vector<double>& touched = d.motion.touched_at;
  if (touched.size() < kTouchesKept && std::find(touched.begin(), touched.end(), t) == touched.end()) touched.push_back(t);
  return false;
}

bool closingFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, double backoff) {
  return closingProbesFree(m, d, a_O, backoff) && closingSweptFree(m, d, a_O, backoff);
}

bool approachFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, double backoff) {
  return approachFree(m, d, a_O, palmBackedOff(d.motion.X_grasp, a_O, backoff));
}

bool approachFree(const PlannerModel& m, PlannerData& d, const Vec3& a_O, const Pose& X_pre) {
  const double D = m.options.motion.approach_distance;
  forwardKinematics(m.hand, d.hand, d.motion.q_pre);
  HandSweep sweep;
  sweep.pose = [&](double t) { movePalm(d, palmBackedOff(X_pre, a_O, (1 - t) * D)); };
  sweep.speed.assign(m.hand.links.size(), D);
  sweep.until.assign(m.hand.links.size(), 1.0);
  return sweepFree(m, d, sweep, m.options.contact_tolerance);
}

}  // namespace graspgen
