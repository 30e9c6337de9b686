#pragma once
// What the phases of one grasp's shake share (shake.cpp: squeeze and load trials; shake_replay.cpp:
// the replay of a planned motion before the load). Not part of the library's interface.
#include <cmath>
#include <vector>

#include "graspgen/io/grasp_list.hpp"
#include "graspgen/physics/shake_options.hpp"
#include "graspgen/physics/shake_result.hpp"
#include "graspgen/physics/shake_world.hpp"

namespace graspgen::shake_detail {

constexpr int kRestCheckSteps = 5;  // steps between two rest checks

inline double rotationDeg(const Mat3& R) { return Eigen::AngleAxisd(R).angle() * 180.0 / M_PI; }

// the object's mean speed and spin since the previous check: the mean over the interval, not the
// instantaneous velocity, since a body held by stiff contacts jitters about a pose it keeps
struct RestCheck {
  Pose last;             // object pose at the previous check
  Vec3 com_O;            // its centre of mass
  double interval;       // s between checks
  double speed_mm_s = 0, spin_deg_s = 0;  // over the last interval
  void measure(const Pose& X) {
    speed_mm_s = 1000.0 * (X * com_O - last * com_O).norm() / interval;
    spin_deg_s = rotationDeg(X.linear() * last.linear().transpose()) / interval;
    last = X;
  }
  bool below(double mm_s, double deg_s) const { return speed_mm_s < mm_s && spin_deg_s < deg_s; }
};

// what every phase of one grasp's shake reads
struct ShakeRun {
  const ShakeModel& model;
  ShakeScratch& scratch;
  const ShakeOptions& o;
  VecX q;                   // the grasp's joints
  Pose X_PO;                // the planned object pose in the palm frame
  Vec3 com_P;               // its centre of mass there
  std::vector<double> tau;  // the squeeze's feed-forward torques
  WorldOptions wo;
  int squeeze_steps, load_steps, ramp_steps;
  VecX q_hold;                    // the joint targets under the load: q, or a replay's squeeze posture
  std::vector<double> tau_hold;   // the feed-forward torques under the load (none for a squeeze posture)
  Mat3 R_load = Mat3::Identity(); // load directions (LoadFrame) into the palm frame
};

// the end of the squeeze: what every load trial starts from
struct Squeezed {
  ShakeTrial trial;
  ShakeWorld::State state;
  Pose pose;          // the object's
  bool left = false;  // it left the hand before any load
};

// the drift of the object in world w from its planned pose into t; true once it has left the hand
bool measureDrift(const ShakeRun& r, const ShakeWorld& w, ShakeTrial& t);
// the squeeze's end in world: at most `steps` steps, ended once hand and object are at rest
// (from the object pose `start`); fills out from the world's state at the end
void settle(const ShakeRun& r, ShakeWorld& world, int steps, const Pose& start, Squeezed& out);

// the replay of g's planned motion (shake_replay.cpp): stand-off, approach, close, squeeze, in one
// world; records in out how far the object was pushed on the way in
Squeezed replaySqueeze(const ShakeRun& r, const Grasp& g, ShakeOutcome& out);

}  // namespace graspgen::shake_detail
