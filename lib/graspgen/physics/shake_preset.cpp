// The named load protocols of the shake (shake_options.hpp). The dexgraspbench numbers are those of
// DexGraspBench's main branch (github.com/JYChen18/DexGraspBench, commit 1e7a5a6); docs/physics-check.md
// names the file of each.
#include "graspgen/core/error.hpp"
#include "graspgen/physics/shake_options.hpp"

namespace graspgen {
namespace {

ShakeOptions dexGraspBench() {
  ShakeOptions o;
  o.preset = "dexgraspbench";
  o.mass = 0.1;                  // config/task/eval.yaml obj_mass
  o.friction = 0.6;              // miu_coef[0], tangential
  o.torsional_friction = 0.02;   // miu_coef[1], MuJoCo's torsional coefficient (a length, m)
  o.preset_friction = true;      // the benchmark's friction, whatever the list was planned with
  o.acceleration = 10.0;         // fc_mocap.py: force 10 x obj_mass on the object
  o.ramp_time = 0.0;             // set at once
  o.load_time = 2.0;             // 10 x 50 steps of 4 ms ("Wait for 2 seconds")
  o.max_drift_mm = 50.0;         // simulation_metrics trans_thre 0.05 m
  o.max_drift_deg = 15.0;        // angle_thre
  o.max_penetration_mm = 10.0;   // max_pene 0.01 m at the pre-grasp
  o.stiffness = FingerDrives::dexgraspbench_stiffness;  // assets/hand README: kp 5 for every joint
  o.max_torque = 3.0;            // shadow/right_hand.xml forcerange -3 3
  o.close_time = 0.4;            // control_hand_with_interp: 10 x 10 steps of 4 ms, pregrasp -> grasp
  o.squeeze_ramp_time = 0.4;     // the same, grasp -> squeeze
  o.squeeze_time = 0.0;          // the load follows the squeeze at once
  o.replay_approach = false;     // the hand is reset at pregrasp_qpos: no stand-off
  o.load_frame = LoadFrame::Object;  // external_force_direction: world axes, the object's world
  return o;
}

}  // namespace

std::vector<std::string> shakePresetNames() { return {"graspgen", "dexgraspbench"}; }

ShakeOptions shakePreset(const std::string& name, const std::string& where) {
  if (name == "graspgen") return ShakeOptions{};
  if (name == "dexgraspbench") return dexGraspBench();
  throw Error(where, "preset", "unknown shake preset '" + name + "'", "use graspgen or dexgraspbench");
}

void applyShakePreset(ShakeOptions& o, const std::string& name, const std::string& where) {
  ShakeOptions p = shakePreset(name, where);
  p.threads = o.threads;
  p.cancel = o.cancel;
  p.all_directions = o.all_directions;
  o = p;
}

}  // namespace graspgen
