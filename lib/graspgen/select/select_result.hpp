#pragma once
// What a selection returns (selector.hpp, select_run.hpp): the solutions (base pose, arm and hand
// joints by name, world poses, clearance) and the summary of what was tried and why candidates
// failed. Plain data, installed for users of runSelection; the search itself is private.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/select/base_ring.hpp"

namespace graspgen {

struct SelectSolution {
  int base_index = 0;
  BasePose base;
  Pose X_WM = Pose::Identity();  // mobile base frame in the world
  Pose X_WA = Pose::Identity();  // arm base_link in the world
  int grasp_index = 0;           // position in the list (0 = best)
  int grasp_rank = 0;
  std::uint64_t frame_index = 0;
  int branch = 0;                // IK branch index
  Pose X_WP = Pose::Identity();  // palm in the world
  Pose X_WF = Pose::Identity();  // flange in the world
  VecX q_arm;                    // [arm nq]
  VecX q_hand;                   // [hand nq] actuated
  std::vector<std::pair<std::string, double>> arm_joints;   // by URDF name
  std::vector<std::pair<std::string, double>> hand_joints;  // every movable hand joint by name
  double clearance = 0;          // m, smallest gap (robotClearance) and the pair that has it
  std::string clearance_between;
  double limit_margin = 0;       // normalised joint-limit margin of q_arm (jointLimitMargin)
  bool ipopt_refined = false;    // ik: ipopt moved the DLS solution away from the limits
  // the way in (grasps with a motion, approach_step > 0): the arm at the stand-off, reached from
  // q_arm by the straight approach walked backwards in steps
  bool approach_checked = false;
  Pose X_WP_standoff = Pose::Identity();  // palm at the stand-off
  Pose X_WF_standoff = Pose::Identity();  // flange at the stand-off
  VecX q_arm_standoff;                    // [arm nq]
  std::vector<std::pair<std::string, double>> arm_joints_standoff;  // by URDF name
  std::vector<std::pair<std::string, double>> hand_joints_standoff; // the pre-grasp, every movable hand joint
  double seconds = 0;            // when it was found, since the start of the search (wall clock)
  double cpu_seconds = 0;        // ... in process CPU time (user + sys, every thread)
};

// what was tried and why candidates failed
struct SelectSummary {
  long bases_sampled = 0;       // bases examined (in merge order up to the last one needed)
  long bases_in_collision = 0;  // mobile base hits the scene or the object
  long grasps_in_list = 0, grasps_tried = 0;
  long grasps_hand_in_collision = 0;  // hand at the grasp hits the scene or the object (base-independent)
  long candidates = 0;          // (base, grasp) pairs tried
  long unreachable = 0;         // no IK branch at all
  long hand_vs_mobile_base = 0;
  long ik_branches = 0;         // IK solutions before limits
  long joint_limits = 0;        // branches outside the limits
  long configurations = 0;      // in-limit configurations checked for collision
  long clearance = 0;           // collision-free configurations closer than the clearance
  long valid = 0;               // collision-free configurations found (before the solutions cut)
  long ipopt_refined = 0;       // valid configurations improved by the Ipopt refinement
  long ipopt_no_gain = 0;       // Ipopt found no solution with a lower limit cost: DLS kept
  long ipopt_blocked = 0;       // the refined configuration collided or came too close: DLS kept
  long grasps_without_motion = 0;  // grasps whose way in is not known (list /2): checked at the grasp only
  long grasps_approach_blocked = 0;  // the hand on its way in hits the scene (or the object before the close)
  long approach_unreachable = 0;  // valid configurations whose arm cannot follow the approach (IK, joint jump)
  long approach_collision = 0;    // ... or collides on the way (arm, hand vs mobile base)
  std::map<std::string, long> reasons;    // failure reason -> count
  std::map<std::string, long> obstacles;  // obstacle name ("object", "mobile_base" too) -> collisions
  std::map<std::string, long> links;      // robot link or link pair -> collisions
  int threads = 1;
  double seconds_total = 0, seconds_to_first = -1;  // timing (not part of the deterministic output)
  // the same in process CPU time (user + sys, every thread): the figure on a loaded machine
  double cpu_seconds_total = 0, cpu_seconds_to_first = -1;
};

struct SelectResult {
  std::vector<SelectSolution> solutions;  // merge order, at most options.solutions
  SelectSummary summary;
};

}  // namespace graspgen
