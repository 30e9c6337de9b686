// The replay of a grasp's planned motion before the load (GraspMotion, io/grasp_list.hpp):
// stand-off -> approach -> close -> squeeze, in one world.
// The world stays the palm frame (the palm is the multibody's fixed base): the palm moves in the
// object's world along a straight line without turning, so in its frame the resting object moves
// the other way. A palm at constant velocity is an inertial frame: the object, dynamic and free,
// is given the opposite velocity and the physics is that of a palm moving through a resting
// object; where the palm's velocity changes (approach -> close -> stop) the object's changes by
// the opposite, which is exact for the free object (the hand's links are carried along, as by a
// robot's stiff wrist). No gravity before the load, as in DexGraspBench.
#include <algorithm>
#include <cmath>

#include "graspgen/hand/hand_model.hpp"
#include "graspgen/physics/shake_internal.hpp"

namespace graspgen::shake_detail {
namespace {

// the palm's way in, counted in steps of the world: n steps at speed u (m/s) along a_P (palm frame)
struct Leg {
  int steps = 0;
  double speed = 0;
};

// n steps covering distance d at no more than speed v (exactly d after n steps)
Leg leg(double d, double v, double min_time, double dt) {
  Leg l;
  const double t = std::max(min_time, v > 0 ? d / v : 0.0);
  l.steps = d > 0 || min_time > 0 ? std::max(1, int(std::ceil(t / dt - 1e-9))) : 0;
  l.speed = l.steps > 0 ? d / (l.steps * dt) : 0.0;
  return l;
}

}  // namespace

Squeezed replaySqueeze(const ShakeRun& r, const Grasp& g, ShakeOutcome& out) {
  const ShakeOptions& o = r.o;
  const HandModel& hand = *r.model.hand;
  const GraspMotion& m = g.motion;
  const double dt = o.time_step;
  const VecX q_pre = namedJointValues(hand, r.q, m.pregrasp);
  const Vec3 a_P = (r.X_PO.linear() * m.approach_O).normalized();  // the palm's way in, palm frame
  const Vec3 c_P = (r.X_PO.linear() * m.close_O).normalized();     // its way during the close
  const Leg approach = leg(o.replay_approach ? m.approach_distance : 0.0, o.approach_speed, 0.0, dt);
  const Leg close = leg(m.pregrasp_backoff, o.approach_speed, o.close_time, dt);
  // the palm's offset still to go to the grasp pose; the resting object is there in the palm frame
  Vec3 to_go = approach.speed * approach.steps * dt * a_P + m.pregrasp_backoff * c_P;
  const auto expected = [&] { return Vec3(r.com_P + to_go); };
  Pose X_start = r.X_PO;
  X_start.translation() += to_go;
  out.replayed = true;
  Squeezed sq;
  ShakeWorld world(r.model, r.scratch, r.wo, q_pre, {}, X_start);
  if (o.max_penetration_mm > 0 && 1000 * world.penetration() > o.max_penetration_mm) {
    out.penetrating = true;  // fails before any motion, as the benchmark's initial check: nothing
    sq.left = true;          // moved, no drift or push to report
    sq.state = world.state();
    sq.pose = world.objectPose();
    return sq;
  }
  const Vec3 com_O = r.model.mass.com_O;
  const auto track = [&] {
    out.pushed_mm = std::max(out.pushed_mm, 1000.0 * (world.objectPose() * com_O - expected()).norm());
  };
  const Vec3 v_approach = approach.steps > 0 ? Vec3(approach.speed * a_P) : Vec3::Zero();  // the palm's velocity
  world.setObjectVelocity(-v_approach);
  for (int s = 0; s < approach.steps; ++s) {
    world.step();
    to_go -= v_approach * dt;
    track();
  }
  // close: the palm on by the backoff along the close direction, the joints linearly pregrasp -> grasp
  const Vec3 v_close = close.speed * c_P;
  world.setObjectVelocity(world.objectVelocity() - (v_close - v_approach));
  const VecX dq = r.q - q_pre;
  const VecX qdot = dq / (close.steps * dt), at_rest;  // the close's joint rates, fed forward; none at its end
  VecX target(dq.size());
  for (int s = 0; s < close.steps; ++s) {
    target = q_pre + dq * (double(s + 1) / close.steps);
    world.setDriveTargets(target, s + 1 < close.steps ? qdot : at_rest);
    world.step();
    to_go -= v_close * dt;
    track();
  }
  world.setObjectVelocity(world.objectVelocity() + v_close);  // the palm stops at the grasp pose
  to_go.setZero();
  track();
  out.pushed = out.pushed_mm > o.pushed_limit_mm;
  // squeeze: the targets from the grasp to the squeeze posture, then held until at rest
  const int ramp = int(std::lround(o.squeeze_ramp_time / dt));
  for (int s = 0; s < ramp; ++s) {
    world.setDriveTargets(r.q + (r.q_hold - r.q) * (double(s + 1) / ramp));
    world.step();
  }
  world.setDriveTargets(r.q_hold);
  world.setFeedTorques(r.tau_hold);  // a motion without a squeeze posture: today's squeeze
  settle(r, world, r.squeeze_steps, world.objectPose(), sq);
  return sq;
}

}  // namespace graspgen::shake_detail
