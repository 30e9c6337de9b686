#pragma once
// A planning thread's mutable state (Pinocchio's Data beside the PlannerModel): the frame being
// planned, the hand's kinematics and collision objects, the search scratch and the clearance
// certificates. Every stage is a free function (const PlannerModel&, PlannerData&, ...); nothing
// else changes while a frame is planned. Allocated once per thread (makePlannerData).
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/grasp/frame_outcome.hpp"
#include "graspgen/grasp/grasp_wrench.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/io/contact_status.hpp"

namespace fcl {
template <typename S> class CollisionObject;
}

namespace graspgen {

// a fingertip contact: a surface sample, or where a closing finger touched the surface
struct SurfaceContact {
  Vec3 p = Vec3::Zero(), n = Vec3::Zero();  // point and outward normal, object frame
  int triangle = -1;                        // -1: no contact
  double curvature_score = 0, sharp_edge_distance = 0;
  ContactStatus verdict = ContactStatus::Contact;  // the filter that drops it, Contact if none
};

// a link touching the object (contacts: links, and the palm after its retreat)
struct LinkTouch {
  int finger = -1, link = -1;               // finger -1: the palm (or a link no finger moves)
  Vec3 p = Vec3::Zero(), n = Vec3::Zero();  // object frame, outward normal
  int triangle = -1;
  double curvature_score = 0;
  bool passes = true;                       // false: near a sharp edge (3.6.1), not counted
};

// a pad's contact (contacts: pads), object frame
struct PadTouch {
  bool placed = false, passes = false;      // passes: not near a sharp edge (3.6.1)
  Vec3 p = Vec3::Zero(), n = Vec3::Zero();
  int triangle = -1;
  double curvature_score = 0;
};

// the pad strategy's sweep state
struct PadScratch {
  std::shared_ptr<fcl::CollisionObject<double>> probe;  // a point, for distances to a link
  VecX q0, q1;                  // the sweep's start and far configurations
  Pose X_start = Pose::Identity();  // the palm pose where the sweep started
  std::vector<int> moving;      // the sweep's joints
  int anchor = -1;              // the finger the palm keeps in place (-1: the palm stays)
  Vec3 anchor_tip_P = Vec3::Zero();
  bool free[2] = {true, true};  // the finger has not touched yet
  bool palm_hit = false;        // centring drove the palm (or a link no finger moves) into the object
  double t_hit = 0, t_free = 0;
  double travel = 0;            // most any pad moves over the sweep (m)
  PadTouch touch[2];
};

struct PlannerData {
  // ---- this frame: set by sampleFrame, read and advanced by the stages
  FrameOutcome outcome;                  // verdict, the stage that ended it, its counts
  Pose X_OP = Pose::Identity(), X_PO = Pose::Identity();  // the palm pose and its inverse
  const Vec3* targets = nullptr;         // the frame's chord ends [p, q] (object frame) or null
  VecX q;                                // the hand's joints, finger by finger as they are placed
  std::vector<bool> locked;              // [nq] actuated joints already set by placed fingers
  HandData hand;                         // forward kinematics of q
  HandCollisionData collision;           // the links' collision objects, posed at hand
  std::vector<SurfaceContact> tips;      // fingertips: [fingers] chosen contact (triangle -1: none)
  std::vector<LinkTouch> touches;        // links: the frame's link contacts, in finger order
  bool thumb_misses = false;             // links: the retreat found the thumb's sweep cannot touch
  // what the placement leaves for the filters and stability: the contacts passing the filters (in
  // the order force closure reads them) and how many fingers (or links) were placed
  std::vector<ContactPoint> contact_points;
  int placed = 0;
  // pads: the placement lost the frame after touching (the counter it ends with), null otherwise
  std::uint64_t PlannerStats::*lost = nullptr;

  // ---- one finger's search (placeFinger, closeFinger, tryContact)
  VecX q_saved;                          // q before the candidate under test
  std::vector<std::uint32_t> visited;    // [samples] stamp of the last finger search that tried it
  std::uint32_t stamp = 0;
  std::vector<int> query;                // tree query output
  std::vector<std::pair<double, int>> ordered;  // candidates (squared distance, sample), nearest first
  std::vector<int> core_hit;             // [fingers] the link whose core ray test last found it in the object, -1
  SurfaceContact fallback_contact;       // first collision-free filtered candidate of the search
  VecX fallback_q;                       // ... and its configuration

  // ---- closing sweeps (closeFinger, sweepClosed, closeFingerLinks)
  std::vector<int> closing;              // the joints that close
  VecX q_start, q_close;                 // start, and the far limits

  // ---- clearance certificates of the retreat and the link sweeps (link_certificates.hpp)
  std::vector<double> free_lo, free_hi;  // [links] parameter interval where the link is certified free
  std::vector<double> hit_lo, hit_hi;    // [links] ... certified buried
  std::vector<double> link_speed;        // [links] this sweep's linkSpeed of the finger's links
  double sweep_step = 0;                 // this sweep's grid step (a certificate ending sooner is renewed)
  int last_hit_link = -1;                // the link handHitsObject found touching last
  // [links][shapes] the object triangle nearest each shape's ball centre at its last distance
  // query: the next query from nearby starts from it (a search hint: answers do not depend on it)
  std::vector<std::vector<int>> nearest_triangle;

  PadScratch pad;                        // contacts: pads
  MotionScratch motion;                  // the motion stage (grasp/motion/plan_motion.hpp)
};

// a thread's data for the model (which must outlive it). Builds FCL collision objects: call it
// before the threads start (planner_model.hpp)
PlannerData makePlannerData(const PlannerModel& model);

}  // namespace graspgen
