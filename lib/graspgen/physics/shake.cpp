#include "graspgen/physics/shake.hpp"
#include "graspgen/physics/shake_internal.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "graspgen/core/error.hpp"
#include "graspgen/core/parallel.hpp"
#include "graspgen/statics/squeeze_forces.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/io/number_format.hpp"

namespace graspgen {
namespace {

// The squeeze: one force per touching finger, balanced about the centre of mass so the squeeze
// alone does not push the object away (statics/squeeze_forces.hpp).
// Returns the feed-forward torque of every joint of the hand (URDF joint index), palm frame.
std::vector<double> squeezeTorques(const HandModel& hand, const Grasp& g, const VecX& q, const Vec3& com_P,
                                   double force, double mu) {
  std::vector<double> tau(hand.joints.size(), 0.0);
  HandData data = makeHandData(hand);
  forwardKinematics(hand, data, q);
  const Mat3 R_PO = g.X_OP.linear().transpose();
  const Pose X_PO = g.X_OP.inverse();
  std::vector<int> fingers;
  std::vector<Vec3> p, f0;
  for (size_t f = 0; f < hand.fingers.size() && f < g.fingers.size(); ++f) {
    const FingerContact& c = g.fingers[f];
    if (c.status == ContactStatus::Rest) continue;
    fingers.push_back(int(f));
    p.push_back(X_PO * c.p_O);
    f0.push_back(-force * (R_PO * c.n_O).normalized());
  }
  const Eigen::Index k = Eigen::Index(fingers.size());
  if (k == 0 || !(force > 0)) return tau;
  std::vector<Vec3> n_in;
  for (const Vec3& f : f0) n_in.push_back(f.normalized());
  const VecX x = balancedSqueezeForces(p, n_in, com_P, force, mu).f;
  for (Eigen::Index i = 0; i < k; ++i) {
    const Finger& F = hand.fingers[size_t(fingers[size_t(i)])];
    const Vec3 tip = fingertipCentre(hand, data, fingers[size_t(i)]);
    const Vec3 fi = x.segment<3>(3 * i);
    for (int j : F.chain) {
      const HandJoint& J = hand.joints[size_t(j)];
      if (!J.movable() || !J.dependsOnQ()) continue;
      const Vec3 axis = data.X_PJ[size_t(j)].linear() * J.axis;
      const Vec3 o = data.X_PJ[size_t(j)].translation();
      const Vec3 v = J.type == JointType::Prismatic ? axis : Vec3(axis.cross(tip - o));
      tau[size_t(j)] += v.dot(fi);
    }
  }
  return tau;
}

}  // namespace

void checkShakeOptions(const ShakeOptions& o, const std::string& file) {
  auto need = [&](bool ok, const char* key, const std::string& fix) {
    if (!ok) throw Error(file, key, std::string("value of '") + key + "' out of range", fix);
  };
  need(o.mass > 0 && o.mass < 1e3, "mass", "give the object mass in kg, e.g. 0.2");
  need(o.friction >= 0 && o.friction <= 10, "friction", "use a Coulomb coefficient in [0, 10]");
  need(o.torsional_friction >= 0 && o.torsional_friction <= 0.1, "torsional_friction", "use metres in [0, 0.1] (0: point contacts)");
  need(o.acceleration >= 0 && o.acceleration <= 1000, "acceleration", "use m/s^2, e.g. 9.81");
  need(o.squeeze_force >= 0 && o.squeeze_force <= 1000, "squeeze_force", "use N, e.g. 5");
  need(o.stiffness > 0 && o.stiffness <= 1e4, "stiffness", "use N m/rad, e.g. 10");
  need(o.stiffness_linear > 0 && o.stiffness_linear <= 1e6, "stiffness_linear", "use N/m, e.g. 1000");
  need(o.max_torque > 0 && o.max_torque <= 100, "max_torque", "use N m, e.g. 1");
  need(o.max_force > 0 && o.max_force <= 10000, "max_force", "use N, e.g. 20");
  need(o.squeeze_time >= 0 && o.squeeze_time <= 10, "squeeze_time", "use seconds, e.g. 0.2");
  need(o.load_time > 0 && o.load_time <= 10, "load_time", "use seconds, e.g. 0.5");
  need(o.ramp_time >= 0 && o.ramp_time <= o.load_time, "ramp_time", "use a ramp shorter than load_time");
  need(o.time_step >= 1e-5 && o.time_step <= 0.02, "time_step", "use e.g. 0.002");
  need(o.solver_iterations >= 1 && o.solver_iterations <= 1000, "solver_iterations", "use e.g. 30");
  need(o.max_drift_mm > 0, "max_drift_mm", "use e.g. 20");
  need(o.max_drift_deg > 0, "max_drift_deg", "use e.g. 15");
  need(o.link_mass > 0 && o.link_mass < 100, "link_mass", "use e.g. 0.03 (kg)");
  need(o.settle_speed_mm_s >= 0, "settle_speed_mm_s", "use e.g. 2 (mm/s)");
  need(o.settle_spin_deg_s >= 0, "settle_spin_deg_s", "use e.g. 2 (deg/s)");
  need(o.settle_checks >= 0 && o.settle_checks <= 1000, "settle_checks", "use e.g. 4, or 0 to run every trial to its end");
  need(o.threads >= 0 && o.threads <= 1024, "threads", "use 0 (all cores) or a count");
  need(o.approach_speed > 0 && o.approach_speed <= 10, "approach_speed", "use m/s, e.g. 0.25");
  need(o.close_time >= 0 && o.close_time <= 10, "close_time", "use seconds, e.g. 0.1");
  need(o.squeeze_ramp_time >= 0 && o.squeeze_ramp_time <= 10, "squeeze_ramp_time", "use seconds, e.g. 0.1");
  need(o.pushed_limit_mm > 0, "pushed_limit_mm", "use e.g. 10 (mm)");
  need(o.max_penetration_mm >= 0, "max_penetration_mm", "use e.g. 10 (mm), or 0 not to check");
}

std::vector<std::pair<std::string, std::string>> shakeOptionList(const ShakeOptions& o, bool replay) {
  auto f = [](double v) { return formatDouble(v); };
  std::vector<std::pair<std::string, std::string>> l{{"mass", f(o.mass)}, {"friction", f(o.friction)}};
  if (o.torsional_friction > 0) l.emplace_back("torsional_friction", f(o.torsional_friction));  // soft contacts only
  const std::vector<std::pair<std::string, std::string>> rest{
          {"acceleration", f(o.acceleration)},
          {"squeeze_force", f(o.squeeze_force)},
          {"stiffness", f(o.stiffness)},
          {"stiffness_linear", f(o.stiffness_linear)},
          {"max_torque", f(o.max_torque)},
          {"max_force", f(o.max_force)},
          {"squeeze_time", f(o.squeeze_time)},
          {"ramp_time", f(o.ramp_time)},
          {"load_time", f(o.load_time)},
          {"time_step", f(o.time_step)},
          {"solver_iterations", std::to_string(o.solver_iterations)},
          {"max_drift_mm", f(o.max_drift_mm)},
          {"max_drift_deg", f(o.max_drift_deg)},
          {"link_mass", f(o.link_mass)},
          {"settle_speed_mm_s", f(o.settle_speed_mm_s)},
          {"settle_spin_deg_s", f(o.settle_spin_deg_s)},
          {"settle_checks", std::to_string(o.settle_checks)}};
  l.insert(l.end(), rest.begin(), rest.end());
  // the protocol's newer values: only where they shape the result (a list shaken as before keeps
  // its header and summary)
  if (o.preset != "graspgen") l.emplace_back("preset", o.preset);
  if (o.load_frame == LoadFrame::Object) l.emplace_back("load_frame", "object");
  if (o.from_grasp) l.emplace_back("from_grasp", "true");
  if (o.fast) l.emplace_back("fast", "true");
  if (replay) {
    const std::vector<std::pair<std::string, std::string>> motion{
            {"approach_speed", f(o.approach_speed)},
            {"close_time", f(o.close_time)},
            {"squeeze_ramp_time", f(o.squeeze_ramp_time)},
            {"replay_approach", o.replay_approach ? "true" : "false"},
            {"max_penetration_mm", f(o.max_penetration_mm)},
            {"pushed_limit_mm", f(o.pushed_limit_mm)}};
    l.insert(l.end(), motion.begin(), motion.end());
  }
  return l;
}

namespace shake_detail {

namespace {

// replay: the grasp's motion is run before the load (its squeeze posture, when it has one,
// replaces the feed-forward squeeze: position control only, as DexGraspBench does)
ShakeRun makeShakeRun(const ShakeModel& model, ShakeScratch& scratch, const Grasp& g, const ShakeOptions& o, bool replay) {
  const HandModel& hand = *model.hand;
  const VecX q = namedJointValues(hand, hand.q_rest, g.joints);
  const Pose X_PO = g.X_OP.inverse();
  const Vec3 com_P = X_PO * model.mass.com_O;
  const bool posture = replay && !g.motion.squeeze.empty();
  ShakeRun r{model, scratch, o, q, X_PO, com_P,
             posture ? std::vector<double>{} : squeezeTorques(hand, g, q, com_P, o.squeeze_force, o.friction),
             worldOptions(o), int(std::lround(o.squeeze_time / o.time_step)),
             int(std::lround(o.load_time / o.time_step)), int(std::lround(o.ramp_time / o.time_step)),
             posture ? namedJointValues(hand, q, g.motion.squeeze) : q, {}};
  r.tau_hold = r.tau;
  if (o.load_frame == LoadFrame::Object) r.R_load = X_PO.linear();
  return r;
}

}  // namespace

// the drift of the object in world w from its planned pose into t; true once it has left the hand
bool measureDrift(const ShakeRun& r, const ShakeWorld& w, ShakeTrial& t) {
  const ShakeOptions& o = r.o;
  const Pose X = w.objectPose();
  t.drift_mm = 1000.0 * (X * r.model.mass.com_O - r.com_P).norm();
  t.drift_deg = rotationDeg(X.linear() * r.X_PO.linear().transpose());
  return t.drift_mm > 3 * o.max_drift_mm || t.drift_deg > 3 * o.max_drift_deg;
}

void settle(const ShakeRun& r, ShakeWorld& world, int steps, const Pose& start, Squeezed& out) {
  const ShakeOptions& o = r.o;
  RestCheck rest{start, r.model.mass.com_O, kRestCheckSteps * o.time_step};
  int calm = 0;
  bool gripped = false;
  for (int s = 0; s < steps && !out.left && !gripped; ++s) {
    world.step();
    if (s % 10 == 9) out.left = measureDrift(r, world, out.trial);  // checked every 10th step
    if (s % kRestCheckSteps == kRestCheckSteps - 1) {
      rest.measure(world.objectPose());
      const bool still = rest.below(o.settle_speed_mm_s, o.settle_spin_deg_s) &&
                         world.maxJointSpeed() < o.settle_spin_deg_s * M_PI / 180.0;
      calm = still ? calm + 1 : 0;
      gripped = o.settle_checks > 0 && calm >= o.settle_checks;
    }
  }
  if (!out.left) measureDrift(r, world, out.trial);
  out.trial.contacts = world.contactCount();
  out.pose = world.objectPose();
  out.trial.speed_mm_s = 1000.0 * world.objectVelocity().norm();
  out.trial.spin_deg_s = world.objectSpin().norm() * 180.0 / M_PI;
  out.state = world.state();
}

namespace {

// the squeeze has no load, so it is the same for the six directions: it runs once, until
// squeeze_time or until hand and object are at rest (the grip is made)
Squeezed squeeze(const ShakeRun& r) {
  Squeezed out;
  ShakeWorld world(r.model, r.scratch, r.wo, r.q, r.tau, r.X_PO);
  settle(r, world, r.squeeze_steps, r.X_PO, out);
  return out;
}

// whether the drift stays on its side of each threshold if the object kept its speed for the
// left_s seconds still to run
bool verdictKept(const ShakeTrial& t, const RestCheck& rest, double left_s, const ShakeOptions& o) {
  const auto side = [](double x, double limit) { return x < limit; };
  return side(t.drift_mm, o.max_drift_mm) == side(t.drift_mm + rest.speed_mm_s * left_s, o.max_drift_mm) &&
         side(t.drift_deg, o.max_drift_deg) == side(t.drift_deg + rest.spin_deg_s * left_s, o.max_drift_deg);
}

// one trial: the squeezed grasp under the load ramped up along dir, in a world of its own; t
// starts as the squeeze's and gets the trial's drift, speeds and verdict
void loadTrial(const ShakeRun& r, const Squeezed& sq, const Vec3& dir, ShakeTrial& t) {
  const ShakeOptions& o = r.o;
  ShakeWorld world(r.model, r.scratch, r.wo, r.q_hold, r.tau_hold, r.X_PO);
  world.restore(sq.state);
  RestCheck rest{sq.pose, r.model.mass.com_O, kRestCheckSteps * o.time_step};
  bool gone = false;
  int calm = 0;
  const int checks = o.fast ? std::min(o.settle_checks, 1) : o.settle_checks;  // 0 stays: run to the end
  for (int s = 0; s < r.load_steps && !gone && !t.settled; ++s) {
    const double ramp = r.ramp_steps > 0 ? std::min(1.0, double(s + 1) / r.ramp_steps) : 1.0;
    world.setGravity(o.acceleration * ramp * dir);
    world.step();
    if (s % kRestCheckSteps != kRestCheckSteps - 1) continue;
    rest.measure(world.objectPose());
    // past a threshold and still moving under the load: it will not come back, the trial fails
    const bool moving = !rest.below(o.settle_speed_mm_s, o.settle_spin_deg_s);
    if (measureDrift(r, world, t) || (moving && (t.drift_mm >= o.max_drift_mm || t.drift_deg >= o.max_drift_deg))) {
      gone = true;
      continue;
    }
    if (s + 1 < r.ramp_steps) continue;  // at rest only counts under the full load
    // settled: at rest, and the verdict could not change if the object kept its speed to the end
    calm = !moving && verdictKept(t, rest, (r.load_steps - 1 - s) * o.time_step, o) ? calm + 1 : 0;
    t.settled = checks > 0 && calm >= checks;
  }
  measureDrift(r, world, t);
  // at the end: the instantaneous speeds, reported
  t.speed_mm_s = 1000.0 * world.objectVelocity().norm();
  t.spin_deg_s = world.objectSpin().norm() * 180.0 / M_PI;
  t.left = gone;
  t.pass = !gone && t.drift_mm < o.max_drift_mm && t.drift_deg < o.max_drift_deg;
}

}  // namespace
}  // namespace shake_detail

std::array<int, 6> shakeTrialOrder(const Grasp& g, const Mat3& R_load) {
  // per direction the share of the touching contacts' inward normals that faces against its load
  // (the part of each unit push that resists it without friction): least first, ties by index
  std::array<double, 6> opposed{};
  const Mat3 R_OP = g.X_OP.linear();  // (a transposed block copy here made GCC's sanitizer build warn)
  for (size_t d = 0; d < opposed.size(); ++d) {
    Vec3 dir = Vec3::Zero();
    dir[int(d / 2)] = d % 2 == 0 ? 1.0 : -1.0;
    const Vec3 load = R_load * dir;
    for (const FingerContact& c : g.fingers)
      if (c.status != ContactStatus::Rest) opposed[d] += std::max(0.0, (R_OP.transpose() * c.n_O).normalized().dot(load));
    opposed[d] = std::round(opposed[d] * 1e9);  // rounding noise (a normal at 90 deg: 6e-17) is a tie
  }
  std::array<int, 6> order{0, 1, 2, 3, 4, 5};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return opposed[size_t(a)] < opposed[size_t(b)]; });
  return order;
}

ShakeOutcome shakeGrasp(const ShakeModel& model, ShakeScratch& scratch, const Grasp& g, const ShakeOptions& o) {
  using namespace shake_detail;
  const bool replay = g.motion.planned && !o.from_grasp;
  const ShakeRun r = makeShakeRun(model, scratch, g, o, replay);
  ShakeOutcome out;
  const Squeezed sq = replay ? replaySqueeze(r, g, out) : squeeze(r);
  out.pass = true;
  const std::array<int, 6> order = o.fast ? shakeTrialOrder(g, r.R_load) : std::array<int, 6>{0, 1, 2, 3, 4, 5};
  for (size_t k = 0; k < order.size() && (out.pass || o.all_directions); ++k) {
    const size_t d = size_t(order[k]);
    ShakeTrial& t = out.trials[d];
    t = sq.trial;
    t.run = true;
    if (sq.left) {  // the object left the hand before any load: every direction fails alike
      t.left = true;
      t.pass = false;
    } else {
      Vec3 dir = Vec3::Zero();
      dir[int(d / 2)] = d % 2 == 0 ? 1.0 : -1.0;
      loadTrial(r, sq, r.R_load * dir, t);
    }
    out.pass = out.pass && t.pass;
    out.drift_mm = std::max(out.drift_mm, t.drift_mm);
    out.drift_deg = std::max(out.drift_deg, t.drift_deg);
  }
  return out;
}

bool replaysMotions(const std::vector<Grasp>& grasps, const ShakeOptions& o) {
  if (o.from_grasp) return false;
  for (const Grasp& g : grasps)
    if (g.motion.planned) return true;
  return false;
}

std::vector<ShakeOutcome> shakeGrasps(const ShakeModel& model, const std::vector<Grasp>& grasps, const ShakeOptions& o) {
  std::vector<ShakeOutcome> out(grasps.size());
  parallelFor(grasps.size(), o.threads, o.cancel, [&] { return makeShakeScratch(model); },
              [&](ShakeScratch& scratch, size_t i) { out[i] = shakeGrasp(model, scratch, grasps[i], o); });
  return out;
}

ShakeSummary applyShake(GraspList& list, const std::vector<ShakeOutcome>& outcomes, bool keep, bool holding_first) {
  ensure(outcomes.size() <= list.grasps.size(), "at most one shake outcome per grasp");
  ShakeSummary s = summarizeShake(outcomes);
  // the shaken grasps are the list's first ones: held (all shaken ones unless holding_first),
  // then the unshaken, then the failed; keep writes only grasps known to hold
  std::vector<Grasp> held, failed;
  for (size_t i = 0; i < list.grasps.size(); ++i) {
    Grasp& g = list.grasps[i];
    if (i >= outcomes.size()) {
      if (!keep) held.push_back(std::move(g));
      continue;
    }
    g.holding.shaken = true;
    g.holding.shake_pass = outcomes[i].pass;
    g.holding.shake_drift_mm = outcomes[i].drift_mm;
    g.holding.shake_drift_deg = outcomes[i].drift_deg;
    if (g.holding.shake_pass || (!holding_first && !keep)) held.push_back(std::move(g));
    else if (!keep) failed.push_back(std::move(g));
  }
  for (Grasp& g : failed) held.push_back(std::move(g));
  list.grasps.swap(held);
  if (keep || holding_first)
    for (size_t i = 0; i < list.grasps.size(); ++i) list.grasps[i].rank = int(i + 1);
  s.written = list.grasps.size();
  return s;
}

namespace {
double listNumber(const GraspList& list, const std::string& key, double fallback) {
  for (const auto& [k, v] : list.header.parameters)
    if (k == key) {
      try {
        return std::stod(v);
      } catch (const std::exception&) {
        return fallback;
      }
    }
  return fallback;
}
}  // namespace

double listFriction(const GraspList& list, double fallback) { return listNumber(list, "friction", fallback); }

double listTorsionalFriction(const GraspList& list) { return listNumber(list, "torsional_friction", 0.0); }

}  // namespace graspgen
