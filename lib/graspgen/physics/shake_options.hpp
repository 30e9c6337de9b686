#pragma once
// The options of the shake test (shake.hpp): plain values, so that the job (job/job_options.hpp) and
// `graspgen shake` take their defaults from here.
#include <atomic>

#include "graspgen/core/finger_drives.hpp"
#include <string>
#include <vector>

namespace graspgen {

// the frame of the six load directions: the palm's (graspgen's protocol) or the object's, the
// world the object rests in (DexGraspBench pulls along its world axes)
enum class LoadFrame { Palm, Object };

// how a shake's world steps and how the fingers are driven (ShakeWorld, shake_world.hpp): the
// part of the shake's options a world reads, so that a world is built from them as they are
struct WorldOptions {
  double friction = 0.5;              // hand-object Coulomb friction (the list's friction by default)
  // soft-finger contacts (the list's torsional_friction, m): each contact point of a hand link also
  // resists a moment about its normal up to this x its normal force (Bullet's spinning friction),
  // the patch torsion that a few manifold points do not carry; 0: point contacts
  double torsional_friction = 0.0;
  double time_step = 1.0 / 240;       // s
  int solver_iterations = 40;         // fewer do not converge: at 10, 1 of 20 sphere grasps held, at 40 and 80 all
  // finger drives: a position servo at the grasp joints whose torque is bounded by
  // stiffness x |q_grasp - q| (a spring) and never more than max_torque (max_force)
  double max_torque = 1.0;            // N m limit of a revolute joint's holding spring
  double max_force = FingerDrives::max_force;  // N limit of a prismatic joint's (a gripper's fingers)
  double stiffness = FingerDrives::stiffness;            // N m/rad: joint spring of every revolute finger joint
  double stiffness_linear = FingerDrives::stiffness_linear;   // N/m: the same for a prismatic joint
  double motor_gain = 0.1;            // share of the position error a motor removes per step
};

struct ShakeOptions : WorldOptions {
  double mass = 0.2;                  // object mass (kg)
  double acceleration = 9.81;         // load (m/s^2), one g
  double squeeze_force = FingerDrives::squeeze_force;         // N per touching finger (before balancing)
  double squeeze_time = 0.15;         // s
  double ramp_time = 0.1;             // s
  double load_time = 0.35;            // s, ramp included
  double max_drift_mm = 20.0;         // pass thresholds
  double max_drift_deg = 15.0;
  double link_mass = 0.03;            // kg per hand link
  // at rest: the object's mean speed and spin over the 5 steps since the previous check below
  // both settle speeds. The squeeze ends once the object and the joints (below the settle spin)
  // have been at rest at settle_checks checks in a row; a trial under its full load ends so too,
  // when moreover its verdict would not change were the object to keep that speed to the end of
  // load_time (0 checks = run both phases to their end). 10 mm/s over 5 steps: the jitter of a
  // held body in the stiff contacts averages out (5 mm/s let a quarter of holding trials run to
  // the end)
  double settle_speed_mm_s = 10.0;
  double settle_spin_deg_s = 10.0;
  int settle_checks = 2;
  // a grasp with a planned motion (GraspMotion, io/grasp_list.hpp) is replayed before the load:
  // stand-off -> approach -> close -> squeeze (physics/shake_replay.hpp)
  double approach_speed = 0.25;       // m/s, the palm along its approach (a fast robot: few steps)
  // s, joints pregrasp -> grasp (and no faster than approach_speed for the palm): the 0.4 s of
  // DexGraspBench's stage (10 x 10 steps of 4 ms). Closed in 0.1-0.24 s the fingers knocked the
  // object: the LEAP Hand's capsule, first 30, held 9, closed in 0.4 s 14 (from the grasp 15)
  double close_time = 0.4;
  double squeeze_ramp_time = 0.1;     // s, joint targets grasp -> squeeze; then squeeze_time at most to settle
  bool replay_approach = true;        // false: start at the pre-grasp pose, no stand-off (DexGraspBench)
  bool from_grasp = false;            // start every grasp at its grasp posture, motions or not (today's shake)
  double pushed_limit_mm = 10.0;      // a replay that pushes the object further on the way in is counted
  double max_penetration_mm = 0.0;    // a replay starting deeper in the object fails at once (0: unchecked)
  LoadFrame load_frame = LoadFrame::Palm;
  std::string preset = "graspgen";    // the protocol these values came from (shakePreset)
  bool preset_friction = false;       // friction and torsional friction are the preset's, not the list's
  bool all_directions = false;        // run all six trials even after one failed (--details)
  // the fast protocol (issue 23): the six trials weakest first (the load the touching contacts'
  // normals oppose least, shakeTrialOrder) so that a failing grasp stops sooner, and a trial under
  // its full load ends at its first calm check, not its settle_checks-th. Each trial is its own
  // world from the same squeeze, so the order alone changes no verdict; the one check gave the
  // verdicts of the full protocol on the lists of scripts/shake_agreement.sh (docs/physics-check.md)
  bool fast = false;
  int threads = 1;                    // 0 = all cores
  const std::atomic<bool>* cancel = nullptr;  // set: shakeGrasps throws Cancelled within a grasp (core/error.hpp)
};

// the named load protocols: "graspgen" (the values above) and "dexgraspbench" (that benchmark's
// published numbers, docs/physics-check.md); throws Error naming `where` for another name
ShakeOptions shakePreset(const std::string& name, const std::string& where = "command line");
std::vector<std::string> shakePresetNames();
// the preset's protocol values into o (threads, cancel and all_directions kept)
void applyShakePreset(ShakeOptions& o, const std::string& name, const std::string& where = "command line");

}  // namespace graspgen
