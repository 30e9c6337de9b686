#pragma once
// Load capacity: how much of the shake's load a grasp's contacts can resist within the hand's
// holding torques (issue 23). Per load direction d (the shake's six: +-x, +-y, +-z of the palm
// frame, a force mass x acceleration x d on the object's centre of mass), the LP
//   maximise alpha  s.t.  sum_c G_c lambda_c + alpha w_d = 0        (the contacts balance the load)
//                         lambda >= 0                                (friction cones, linearised)
//                         sum of lambda_c (its normal force) <= max_normal_force    (each contact)
//                         |tau_j| <= max_torque (max_force: prismatic) for every joint j that q moves (tau = J^T f)
// where G_c are contact c's cone generators (grasp_wrench.hpp: cone edges with a normal part of 1,
// plus the soft-finger moments when torsional_friction > 0) and tau_j the torque the joint must
// hold for the forces of every contact on a link it moves (fingertip contacts: the finger's chain;
// link contacts: the chain up to that link; a palm contact moves no joint). The load capacity is
// the smallest alpha over the directions, in units of the load: >= 1 means the contacts can hold
// one load with the torque limits. Cheap (six small LPs with a warm start) and deterministic.
#include <atomic>
#include <vector>

#include "graspgen/core/finger_drives.hpp"
#include "graspgen/core/types.hpp"
#include "graspgen/grasp/planner_options.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

struct HandModel;
struct ObjectModel;

struct LoadCapacityOptions {
  // contacts: the planner's friction (a job passes its own) in a cone of 16 edges, as epsilon_fine
  // (robust_quality.hpp): the same correlation with the shake as 8 edges, but a threshold that
  // loses 2 % of the holding grasps rejects 21 % of all instead of 15 % (scripts/quality_study.sh)
  double friction = PlannerOptions{}.friction;
  int cone_edges = 16;
  double torsional_friction = 0.0;  // m, soft-finger moment per newton (grasp_wrench.hpp); 0: point contacts
  // the load and the hand: the shake's defaults (physics/shake_options.hpp; grasp/ may not
  // include physics/, a test holds them equal); a job passes its shake keys
  double mass = 0.2;                // kg
  double acceleration = 9.81;       // m/s^2
  double max_torque = 1.0;          // N m per driven revolute joint
  double max_force = FingerDrives::max_force;  // N per driven prismatic joint
  double max_normal_force = 0.0;    // N per contact; 0: bounded by the torques alone
  double cap = 100.0;               // alpha is reported at most this (a grasp held by the palm alone is unbounded)
  // the centre of mass, object frame (the job passes the shake's, physics/mass_properties.hpp);
  // unset: the centre of the object's bounding box
  bool has_com = false;
  Vec3 com_O = Vec3::Zero();
  int threads = 1;                  // 0 = all cores
  const std::atomic<bool>* cancel = nullptr;  // set: Cancelled within a grasp (core/error.hpp)
};

// the load capacity of one grasp (0 when it has no contact or some direction cannot be resisted)
double loadCapacity(const HandModel& hand, const ObjectModel& object, const Grasp& g, const LoadCapacityOptions& o);

// sets g.holding.{has_load_capacity, load_capacity} of every grasp (in parallel, deterministic)
void computeLoadCapacity(const HandModel& hand, const ObjectModel& object, std::vector<Grasp>& grasps,
                         const LoadCapacityOptions& o);

// the `holding` order: a better than b: larger load capacity, then robustRankedBefore
// (robust_quality.hpp)
bool holdingRankedBefore(const Grasp& a, const Grasp& b);
// sorts best first by holdingRankedBefore and sets rank = 1..n
void rankGraspsHolding(std::vector<Grasp>& grasps);

}  // namespace graspgen
