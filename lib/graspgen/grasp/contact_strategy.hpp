#pragma once
// How the fingers reach the object: the planner's one point of variation (OMPL's planner
// interface: stateless objects, the state in PlannerData). The planner (planner_stages.hpp) runs
// every frame through the same stages and asks the strategy for the ones that differ. A stage
// returns false when it ends the frame, after recording why in d.outcome (FrameOutcome::end).
//
// To add a strategy: a class here under strategies/, a ContactKind (planner_options.hpp), a line
// in makeContactStrategy; what it derives once goes in PlannerModel, its scratch in PlannerData.
#include <memory>

#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

class ContactStrategy {
 public:
  virtual ~ContactStrategy() = default;
  virtual ContactKind kind() const = 0;
  // sample frame (3.2): whether the frame can hold a grasp at all, tested before any IK
  virtual bool frameCanHoldGrasp(const PlannerModel&, PlannerData&) const { return true; }
  // place palm: the hand at its rest pose (startAtRest) with the palm and every link no finger
  // moves free of the object; a strategy may move the palm (retreat along its approach)
  virtual bool placePalm(const PlannerModel& m, PlannerData& d) const = 0;
  // place fingers: d.contact_points holds the contacts that pass the filters (3.6.1) in the order
  // force closure reads them, d.placed the fingers (links) placed, d.lost a loss found after touching
  virtual bool placeFingers(const PlannerModel& m, PlannerData& d) const = 0;
  // the placement's last check, once enough contacts passed the filters (pads: the final
  // configuration passes verify's tests); false ends the frame at the filters
  virtual bool confirmPlacement(const PlannerModel&, PlannerData&) const { return true; }
  // the kept grasp's contact entries (Grasp::fingers, link_contacts), read off d
  virtual void describeContacts(const PlannerModel& m, const PlannerData& d, Grasp& g) const = 0;
};

// the strategy of PlannerOptions::contacts (makePlannerModel calls it once)
std::shared_ptr<const ContactStrategy> makeContactStrategy(ContactKind kind);

}  // namespace graspgen
