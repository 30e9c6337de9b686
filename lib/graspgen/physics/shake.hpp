#pragma once
// The shake test: does a planned grasp hold the object when the hand closes on it and
// the object is pulled in each of six directions?
// Protocol, per grasp and per direction +x, -x, +y, -y, +z, -z of the palm frame, each in a fresh
// world (shake_world.hpp):
//   1. squeeze (run once: it carries no load, so it is the same for every direction; each
//      trial starts from its end state in a fresh world): the hand stands at the grasp joints.
//      Every finger that touches the object (status "contact" or "filtered") adds a constant joint torque J^T f: f are the balanced
//      internal forces (zero net force and torque on the object) closest to squeeze_force along
//      each inward contact normal. Every joint is also held at its grasp value by a spring: a
//      Bullet position motor whose torque is bounded by stiffness x |q_grasp - q|, never above
//      max_torque (recomputed every step). No load for squeeze_time (or until at rest).
//   2. load: an acceleration of the object (gravity-like, on the object only) along the
//      direction, ramped from 0 to `acceleration` over ramp_time, then held to the end of
//      load_time.
//   3. verdict: the drift of the object from its planned pose at the end (centre-of-mass
//      displacement, rotation angle); the trial passes when both are below the thresholds. A
//      trial stops early once the drift exceeds 3 x a threshold (the object has left the hand).
// A grasp with a planned motion first replays it (stand-off, approach, close, squeeze to its squeeze
// posture by position control; shake_replay.cpp) and its trials start from that end instead.
// The grasp passes when all six trials pass; it stops at its first failed trial (the verdict is
// known) unless all_directions asks for every trial. Fixed time step, no clock, no randomness: the same
// grasp gives the same result in any thread and order.
#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "graspgen/io/grasp_list.hpp"
#include "graspgen/physics/shake_options.hpp"
#include "graspgen/physics/shake_result.hpp"
#include "graspgen/physics/shake_world.hpp"

namespace graspgen {

// throws Error (bad input) naming the option when a value is out of range
void checkShakeOptions(const ShakeOptions& o, const std::string& file = {});
// the options as written in the summary and the list header (name, value); replay: some grasp is
// replayed from its motion (the replay's options are written too)
std::vector<std::pair<std::string, std::string>> shakeOptionList(const ShakeOptions& o, bool replay = false);
// does a shake with o replay a motion of these grasps (one has motion.planned, o.from_grasp unset)?
bool replaysMotions(const std::vector<Grasp>& grasps, const ShakeOptions& o);

// the order of the six trials of the fast protocol (kShakeDirections indices; R_load: the load
// directions into the palm frame): weakest first, the direction whose load the inward normals of
// the touching contacts oppose least; a failing grasp stops at its first failed trial
std::array<int, 6> shakeTrialOrder(const Grasp& grasp, const Mat3& R_load);
// one grasp, six trials (scratch: the calling thread's); a grasp with motion.planned (and
// o.from_grasp unset) first replays its motion: stand-off, approach, close, squeeze
// (shake_replay.cpp), the squeeze by position control to its squeeze posture; the outcome records
// how far the object was pushed on the way in
ShakeOutcome shakeGrasp(const ShakeModel& model, ShakeScratch& scratch, const Grasp& grasp, const ShakeOptions& o);
// every grasp, in parallel over grasps (o.threads); outcome i belongs to grasps[i]
std::vector<ShakeOutcome> shakeGrasps(const ShakeModel& model, const std::vector<Grasp>& grasps, const ShakeOptions& o);

// writes the outcomes into the grasps (holding.shaken, ...): outcome i belongs to grasp i, grasps
// beyond the outcomes stay unshaken; keep: drop the grasps that failed and the unshaken; holding_first: the grasps
// that hold first, then the unshaken ones, then those that failed (each in its order); ranks are
// renumbered 1..n when keep or holding_first; returns the counts (written = grasps left)
ShakeSummary applyShake(GraspList& list, const std::vector<ShakeOutcome>& outcomes, bool keep,
                        bool holding_first = false);

// the friction recorded in a list header ("friction" parameter), else fallback
double listFriction(const GraspList& list, double fallback);
// its soft-finger torsional friction ("torsional_friction", m), else 0 (point contacts)
double listTorsionalFriction(const GraspList& list);

}  // namespace graspgen
