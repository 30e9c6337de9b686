#pragma once
// One grasp frame through Alg. 2 and the filters: the per-thread worker of the planner. Holds the
// thread's scratch (hand data, collision objects, query buffers), allocated once.
#include <memory>
#include <vector>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/grasp/grasp_planner.hpp"
#include "graspgen/hand/kinematics.hpp"

namespace fcl {
template <typename S> class CollisionObject;
}

namespace graspgen {

class FramePlanner {
 public:
  FramePlanner(const ObjectModel& object, const HandModel& hand, const HandWorkspace& workspace,
               const PlannerOptions& options);
  ~FramePlanner();
  // plans frame f with palm pose X_OP; true and g filled when it yields a force-closure grasp
  bool plan(std::uint64_t f, const Pose& X_OP, Grasp& g, PlannerStats& stats);

 private:
  // Alg. 2 for one finger: the first candidate (largest sphere first, nearest its centre first)
  // that the finger reaches without collision; -1 when none
  int placeFinger(int finger, PlannerStats& stats);
  // IK + collision for fingertip contact at sample s; q_ is updated only on success
  bool tryContact(int finger, int s, PlannerStats& stats);
  // the finger's links (posed) against the object, the fingers before it and the palm
  bool fingerCollides(int finger, PlannerStats& stats);
  bool tipLinkCollides(int finger);
  bool linkBuried(int link) const;

  const ObjectModel& object_;
  const HandModel& hand_;
  const HandWorkspace& workspace_;
  const PlannerOptions& options_;
  HandData data_;
  HandCollisionData collision_;
  std::unique_ptr<fcl::CollisionObject<double>> object_co_;
  Pose X_OP_, X_PO_;
  double torque_scale_ = 1e-9;         // lambda of the wrench space
  VecX q_, q_saved_;
  std::vector<bool> locked_;            // [nq] actuated joints already set by placed fingers
  std::vector<std::uint32_t> visited_;  // [samples] stamp of the last finger search that tried it
  std::uint32_t stamp_ = 0;
  std::vector<int> query_;              // tree query output
  std::vector<std::pair<double, int>> ordered_;
  std::vector<int> contact_sample_;     // [fingers] chosen sample or -1
  std::vector<int> link_finger_order_;  // [links] planning position of the finger moving it (-1 palm)
};

}  // namespace graspgen
