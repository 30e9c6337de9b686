#pragma once
// The way out: the palm moves straight from the grasp pose by retreat_distance, the joints at the
// grasp. The object leaves with the contact links; every other link must stay free of the object
// where it was grasped (so the way out is free even when the object stays behind).
#include <cstddef>
#include <vector>

#include "graspgen/grasp/motion/swept_clearance.hpp"
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"

namespace graspgen {

// The way out after coming in along each of a grasp's approach candidates dirs (object frame):
// the reverse of the approach, else +z of the object frame (up, off a table in the object's
// frame). Each retreat is swept once, when first needed: once up is known free, a candidate's
// own reverse only for the way in taken (retreat). A retreat is free when the links that do not
// touch at the grasp stay clear of the object along it.
class WayOut {
 public:
  WayOut(const PlannerModel& m, PlannerData& d, const std::vector<Vec3>& dirs);
  WayOut(const WayOut&) = delete;  // the sweep's pose reads this one's direction
  WayOut& operator=(const WayOut&) = delete;
  // a free way out after the approach along dirs[k]
  bool after(std::size_t k);
  // its direction, the reverse of dirs[k] where free (after(k) true)
  Vec3 retreat(std::size_t k);
  // a free way out after one of the candidates at least
  bool any();

 private:
  bool upFree();
  bool backFree(std::size_t k);  // the reverse of dirs[k]
  bool free(const Vec3& r_O);    // the retreat along r_O swept
  const PlannerModel& m_;
  PlannerData& d_;
  const std::vector<Vec3>& dirs_;
  signed char up_ = -1;            // -1 untested, else the retreat up is free
  std::vector<signed char> back_;  // [dirs] the same for the reverse of dirs[k]
  Vec3 r_O_ = Vec3::Zero();        // the direction sweep_ moves along
  HandSweep sweep_;                // every retreat's: the speeds, the links checked, the bounds at the grasp (start)
};

}  // namespace graspgen
