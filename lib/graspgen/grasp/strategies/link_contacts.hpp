#pragma once
// contacts: links, power grasps (GraspIt!'s auto-grasp, in graspgen's frames and checks). The
// palm retreats along its approach until the pre-shape (rest) is free; then each finger closes
// from the pre-shape: its closing joints move together toward their far limits; when a link
// touches the object, the joints that move that link stop and the ones beyond it go on (so a
// proximal contact lets the distal phalanges wrap), until every joint has stopped or reached its
// limit. Every touching link is a point contact with friction; force closure over them all.
#include <string>

#include "graspgen/grasp/contact_strategy.hpp"

namespace graspgen {

class LinkContacts final : public ContactStrategy {
 public:
  ContactKind kind() const override { return ContactKind::Links; }
  // the hand at rest, retreated along its approach until free (retreatUntilFree)
  bool placePalm(const PlannerModel& m, PlannerData& d) const override;
  // closeFingerLinks for each finger, thumb first (no thumb contact: the frame ends, 3.5)
  bool placeFingers(const PlannerModel& m, PlannerData& d) const override;
  void describeContacts(const PlannerModel& m, const PlannerData& d, Grasp& g) const override;
};

// closes finger from d.q (its closing joints move together to their far limits); a joint stops
// when a link it moves touches the object; d.q ends at the last free configuration, the
// contacts found in d.touches
void closeFingerLinks(const PlannerModel& m, PlannerData& d, int finger);
// the list entry of a link contact (finger: the finger's name, or "palm")
FingerContact linkFingerContact(const PlannerModel& m, const LinkTouch& t, const std::string& finger);

}  // namespace graspgen
