#pragma once
// What the motion stage (plan_motion.hpp) reads off the hand once per run, shared by the planning
// threads, and its scratch in each thread's PlannerData.
#include <memory>
#include <utility>
#include <vector>

#include "graspgen/core/types.hpp"

namespace fcl {
template <typename S> class CollisionGeometry;
template <typename S> class CollisionObject;
}

namespace graspgen {

struct PlannerModel;

struct MotionModel {
  // the hand's approach axis (palm origin -> where its fingers reach together, across the
  // thumb-to-fingers axis: HandGraspAxis::approach_P, the pads' for a gripper), unit, palm frame;
  // the first candidate way in. axis_P: that thumb-to-fingers axis (the other candidates tilt about it)
  Vec3 approach_P = Vec3::UnitZ(), axis_P = Vec3::UnitX();
  // how far the palm may back off for a pre-grasp: the hand's length at rest (a hand whose open
  // fingers reach past the object, as the straight Barrett's do round a can, clears it so)
  double max_backoff = 0.1;
  std::vector<bool> opens;  // [nq] the pre-grasp opens the joint toward the rest (abduction joints keep the grasp's value)
  // [nq][links] how far the link's points move at most per unit of the joint (revolute: their
  // largest distance from its axis, any configuration; prismatic: 1), couplings folded in
  std::vector<std::vector<double>> reach;
  std::vector<std::vector<int>> chain;  // [links] the joints from the palm to the link, base first
  // link pairs (a < b) the closing checks for self-collision: not allowed (hand.yaml, SRDF, parent
  // and child) and apart at the open rest, at least one of them moved by a joint
  std::vector<std::pair<int, int>> self_pairs;
  // [links][shapes][k] a box shape grown by levels[k] on every side (empty for other shapes): a
  // box clear of the object when grown by d is at least d from it, and FCL's boolean test of a
  // box costs far less than its distance
  std::vector<double> levels;  // clearance, clearance / 2, ... down to contact_tolerance
  std::vector<std::vector<std::vector<std::shared_ptr<fcl::CollisionGeometry<double>>>>> grown_boxes;
  // [links][shapes] a cylinder shape grown by the clearance (radius and both ends; null for other
  // shapes): it holds every point within the clearance of the cylinder, so one clear of the object
  // shows the cylinder clear by it, at the cost of a boolean test
  std::vector<std::vector<std::shared_ptr<fcl::CollisionGeometry<double>>>> grown_cylinders;
};

// needs the model's link balls and (pads, links) its grasp axis: call it last in makePlannerModel
MotionModel makeMotionModel(const PlannerModel& m);

// a link's state in a sweep (sweepFree, swept_clearance.cpp)
struct LinkMarch {
  double t0 = 0, D0 = 0, rate = 0;  // free on [0, t0]; D0 a lower bound of its distance at t0; dD/dt
  double next = 0;                  // where it is evaluated next
  bool aimed = false;               // next is a two-sided step's far end
  bool done = false;                // free up to its until
};

// a thread's scratch of the motion stage
struct MotionScratch {
  VecX q_grasp, q_pre, q;               // the grasp's joints, the pre-grasp's, a sweep's current
  Pose X_grasp = Pose::Identity();      // the grasp's palm pose
  std::vector<char> contact;            // [links] the link touches the object at the grasp
  int last_blocker = -1;                // the link that kept the last pre-grasp test from clearing (-1: none, or one inside)
  std::vector<LinkMarch> march;         // [links] a sweep's state (swept_clearance.cpp)
  // a close's self-collision samples (sweepSelfFree): [self_pairs] touched on the way, apart up
  // to that t; [links] posed at the current sample
  std::vector<char> pair_touched, link_posed;
  std::vector<double> pair_apart_until;
  // where the grasp's closes swept so far were found touching the object (t of the close), tried
  // first by the later closes' probes (closingProbesFree); a new grasp clears it (findWayIn)
  std::vector<double> touched_at;
  // [links][shapes][k] collision objects of MotionModel::grown_boxes (built before the threads start)
  std::vector<std::vector<std::vector<std::shared_ptr<fcl::CollisionObject<double>>>>> grown_boxes;
  std::vector<std::vector<std::shared_ptr<fcl::CollisionObject<double>>>> grown_cylinders;  // of MotionModel's (null: none)
  std::vector<std::vector<int>> box_level;  // [links][shapes] the level of the last grown box found clear (swept_clearance.cpp)
};

// a thread's scratch for the model (makePlannerData calls it, before the threads start)
MotionScratch makeMotionScratch(const MotionModel& mm);

}  // namespace graspgen
