#pragma once
// contacts: pads — parallel grippers. Two fingers whose tip links (the pads) close toward each
// other, through one shared joint (a <mimic> coupling: the Franka hand, the Robotiq 2F-85) or
// each through its own. From the open rest the gripper closes until a pad touches; when the
// joints that moved that pad also move the other one, the palm then follows along the closing
// axis so that the first pad stays where it touched while the second closes (a compliant gripper
// centres itself on the object); joints that move only the other pad go on closing alone. Each
// pad is a soft-finger contact (friction and a moment about its normal: grasp_wrench.hpp), so
// two opposing pads can be force closure.
#include <vector>

#include "graspgen/grasp/contact_strategy.hpp"
#include "graspgen/grasp/frame_sampler.hpp"

namespace graspgen {

// what the pad closing reads off the hand once (palm frame, at the open rest): shared by threads
struct PadModel {
  // axis_P: finger 0's pad -> finger 1's (the mean of their closing directions); centre_P: the
  // midpoint of the two fingertip centres; approach_P: palm origin -> centre, across the axis;
  // opening: the fingertip centres' distance at rest
  HandGraspAxis axis;
  std::vector<int> closing;  // the actuated joints that close the pads (the fingers' joints, no abduction)
  VecX q_open, q_closed;     // the rest, and every closing joint at its limit farther from it
  std::vector<std::vector<bool>> rest_overlap;  // [links][links] the pair overlaps at rest (a joint's seam)
  double retreat_max = 0;    // how far the palm may move back (m): the hand's length + 5 cm
  // [fingers] how far the pad's face lies ahead of its fingertip centre toward the other pad (m),
  // at most tip_radius: the radius of the fingertip ball inside the pad. A sphere that holds a
  // mesh fingertip (hand-init's) reaches past the face; the pad touches with its face.
  std::vector<double> face_depth;
};

// throws Error naming the hand.yaml when the hand is not two pads closing toward each other
// (two fingers, each moved by a closing joint, whose fingertips approach each other)
PadModel makePadModel(const HandModel& hand);
// the closing axis as a grasp axis for the frame samplers (PadModel::axis)
HandGraspAxis padGraspAxis(const HandModel& hand);

class PadContacts final : public ContactStrategy {
 public:
  ContactKind kind() const override { return ContactKind::Pads; }
  // the open hand at rest, retreated along its approach until free
  bool placePalm(const PlannerModel& m, PlannerData& d) const override;
  // the pads close (and centre) until both touch; every frame ends in one of palm_collisions (the
  // hand cannot be freed, or centring drives it into the object), too_few_contacts,
  // not_force_closure or force_closure
  bool placeFingers(const PlannerModel& m, PlannerData& d) const override;
  // the final configuration passes what verify asks: no link in or buried in the object, no link
  // pair colliding, fingertip spheres outside
  bool confirmPlacement(const PlannerModel& m, PlannerData& d) const override;
  void describeContacts(const PlannerModel& m, const PlannerData& d, Grasp& g) const override;
};

}  // namespace graspgen
