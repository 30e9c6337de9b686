#include "graspgen/physics/shake.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "graspgen/core/error.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/io/number_format.hpp"

namespace graspgen {
namespace {

// the grasp's joint values by name back into the actuated vector
VecX graspJoints(const HandModel& hand, const Grasp& g) {
  VecX q = hand.q_rest;
  for (const auto& [name, value] : g.joints)
    for (int i = 0; i < hand.nq(); ++i)
      if (hand.q_names[i] == name) q[i] = value;
  return q;
}

// q closed further: each touching finger moves along J^T (-n_P), its largest joint step = angle
// (distance for a prismatic joint)
VecX squeezeTarget(const HandModel& hand, const Grasp& g, const VecX& q, double angle, double distance) {
  std::vector<bool> prismatic(size_t(hand.nq()), false);
  for (const HandJoint& j : hand.joints)
    if (j.actuated >= 0) prismatic[size_t(j.actuated)] = j.type == JointType::Prismatic;
  HandData data = makeHandData(hand);
  forwardKinematics(hand, data, q);
  const Mat3 R_PO = g.X_OP.linear().transpose();
  VecX target = q;
  for (size_t f = 0; f < hand.fingers.size() && f < g.fingers.size(); ++f) {
    const FingerContact& c = g.fingers[f];
    if (c.status == "rest") continue;
    const Eigen::Matrix3Xd J = fingertipJacobian(hand, data, int(f));
    const Eigen::VectorXd dq = J.transpose() * (-(R_PO * c.n_O));
    const double m = dq.cwiseAbs().maxCoeff();
    if (!(m > 1e-12)) continue;
    const Finger& F = hand.fingers[f];
    for (size_t k = 0; k < F.joints.size(); ++k) {
      const int a = F.joints[k];
      const double step = prismatic[size_t(a)] ? distance : angle;
      target[a] = std::clamp(q[a] + step * dq[Eigen::Index(k)] / m, hand.q_lower[a], hand.q_upper[a]);
    }
  }
  return target;
}

double rotationDeg(const Mat3& R) {
  return Eigen::AngleAxisd(R).angle() * 180.0 / M_PI;
}

}  // namespace

void checkShakeOptions(const ShakeOptions& o, const std::string& file) {
  auto need = [&](bool ok, const char* key, const std::string& fix) {
    if (!ok) throw Error(file, key, std::string("value of '") + key + "' out of range", fix);
  };
  need(o.mass > 0 && o.mass < 1e3, "mass", "give the object mass in kg, e.g. 0.2");
  need(o.friction >= 0 && o.friction <= 10, "friction", "use a Coulomb coefficient in [0, 10]");
  need(o.acceleration >= 0 && o.acceleration <= 1000, "acceleration", "use m/s^2, e.g. 9.81");
  need(o.squeeze_angle >= 0 && o.squeeze_angle <= 1, "squeeze_angle_deg", "use a few degrees, e.g. 5.7");
  need(o.squeeze_distance >= 0 && o.squeeze_distance <= 0.1, "squeeze_distance", "use a few mm, e.g. 0.005");
  need(o.max_torque > 0 && o.max_torque <= 100, "max_torque", "use N m, e.g. 0.5");
  need(o.squeeze_time >= 0 && o.squeeze_time <= 10, "squeeze_time", "use seconds, e.g. 0.2");
  need(o.load_time > 0 && o.load_time <= 10, "load_time", "use seconds, e.g. 0.5");
  need(o.ramp_time >= 0 && o.ramp_time <= o.load_time, "ramp_time", "use a ramp shorter than load_time");
  need(o.time_step >= 1e-5 && o.time_step <= 0.02, "time_step", "use e.g. 0.002");
  need(o.solver_iterations >= 1 && o.solver_iterations <= 1000, "solver_iterations", "use e.g. 30");
  need(o.max_drift_mm > 0, "max_drift_mm", "use e.g. 20");
  need(o.max_drift_deg > 0, "max_drift_deg", "use e.g. 15");
  need(o.link_mass > 0 && o.link_mass < 100, "link_mass", "use e.g. 0.03 (kg)");
  need(o.threads >= 0 && o.threads <= 1024, "threads", "use 0 (all cores) or a count");
}

std::vector<std::pair<std::string, std::string>> shakeOptionList(const ShakeOptions& o) {
  auto f = [](double v) { return formatDouble(v); };
  return {{"mass", f(o.mass)},
          {"friction", f(o.friction)},
          {"acceleration", f(o.acceleration)},
          {"squeeze_angle_deg", f(std::round(o.squeeze_angle * 180 / M_PI * 1e9) / 1e9)},
          {"squeeze_distance", f(o.squeeze_distance)},
          {"max_torque", f(o.max_torque)},
          {"squeeze_time", f(o.squeeze_time)},
          {"ramp_time", f(o.ramp_time)},
          {"load_time", f(o.load_time)},
          {"time_step", f(o.time_step)},
          {"solver_iterations", std::to_string(o.solver_iterations)},
          {"max_drift_mm", f(o.max_drift_mm)},
          {"max_drift_deg", f(o.max_drift_deg)},
          {"link_mass", f(o.link_mass)}};
}

ShakeOutcome shakeGrasp(const ShakeModel& model, ShakeScratch& scratch, const Grasp& g, const ShakeOptions& o) {
  const HandModel& hand = *model.hand;
  const VecX q = graspJoints(hand, g);
  const VecX q_target = squeezeTarget(hand, g, q, o.squeeze_angle, o.squeeze_distance);
  const Pose X_PO = g.X_OP.inverse();
  const Vec3 com_P = X_PO * model.mass.com_O;
  WorldOptions wo;
  wo.friction = o.friction;
  wo.time_step = o.time_step;
  wo.solver_iterations = o.solver_iterations;
  wo.max_torque = o.max_torque;
  const int squeeze_steps = int(std::lround(o.squeeze_time / o.time_step));
  const int load_steps = int(std::lround(o.load_time / o.time_step));
  const int ramp_steps = int(std::lround(o.ramp_time / o.time_step));
  ShakeOutcome out;
  out.pass = true;
  for (size_t d = 0; d < kShakeDirections.size(); ++d) {
    Vec3 dir = Vec3::Zero();
    dir[int(d / 2)] = d % 2 == 0 ? 1.0 : -1.0;
    ShakeWorld world(model, scratch, wo, q, q_target, X_PO);
    ShakeTrial& t = out.trials[d];
    auto drift = [&] {
      const Pose X = world.objectPose();
      t.drift_mm = 1000.0 * (X * model.mass.com_O - com_P).norm();
      t.drift_deg = rotationDeg(X.linear() * X_PO.linear().transpose());
      return t.drift_mm > 3 * o.max_drift_mm || t.drift_deg > 3 * o.max_drift_deg;
    };
    bool left = false;
    for (int s = 0; s < squeeze_steps && !left; ++s) {
      world.step();
      if (s % 10 == 9) left = drift();
    }
    t.contacts = world.contactCount();
    for (int s = 0; s < load_steps && !left; ++s) {
      const double ramp = ramp_steps > 0 ? std::min(1.0, double(s + 1) / ramp_steps) : 1.0;
      world.setGravity(o.acceleration * ramp * dir);
      world.step();
      if (s % 10 == 9) left = drift();
    }
    drift();
    t.left = left;
    t.pass = !left && t.drift_mm < o.max_drift_mm && t.drift_deg < o.max_drift_deg;
    out.pass = out.pass && t.pass;
    out.drift_mm = std::max(out.drift_mm, t.drift_mm);
    out.drift_deg = std::max(out.drift_deg, t.drift_deg);
  }
  return out;
}

std::vector<ShakeOutcome> shakeGrasps(const ShakeModel& model, const std::vector<Grasp>& grasps, const ShakeOptions& o) {
  std::vector<ShakeOutcome> out(grasps.size());
  int threads = o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  threads = int(std::min<size_t>(size_t(threads), std::max<size_t>(1, grasps.size())));
  std::atomic<size_t> next{0};
  auto work = [&] {
    ShakeScratch scratch = makeShakeScratch(model);
    for (size_t i = next++; i < grasps.size(); i = next++) out[i] = shakeGrasp(model, scratch, grasps[i], o);
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  return out;
}

ShakeSummary applyShake(GraspList& list, const std::vector<ShakeOutcome>& outcomes, bool keep) {
  ensure(outcomes.size() == list.grasps.size(), "one shake outcome per grasp");
  ShakeSummary s = summarizeShake(outcomes);
  std::vector<Grasp> kept;
  for (size_t i = 0; i < list.grasps.size(); ++i) {
    Grasp& g = list.grasps[i];
    g.holding.shaken = true;
    g.holding.shake_pass = outcomes[i].pass;
    g.holding.shake_drift_mm = outcomes[i].drift_mm;
    g.holding.shake_drift_deg = outcomes[i].drift_deg;
    if (!keep || g.holding.shake_pass) kept.push_back(std::move(g));
  }
  list.grasps.swap(kept);
  if (keep)
    for (size_t i = 0; i < list.grasps.size(); ++i) list.grasps[i].rank = int(i + 1);
  s.written = list.grasps.size();
  return s;
}

double listFriction(const GraspList& list, double fallback) {
  for (const auto& [k, v] : list.header.parameters)
    if (k == "friction") {
      try {
        return std::stod(v);
      } catch (const std::exception&) {
        return fallback;
      }
    }
  return fallback;
}

}  // namespace graspgen
