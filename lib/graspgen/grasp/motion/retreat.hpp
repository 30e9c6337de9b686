#pragma once
// The way out: the palm moves straight from the grasp pose by retreat_distance, the joints at the
// grasp. The object leaves with the contact links; every other link must stay free of the object
// where it was grasped (so the way out is free even when the object stays behind).
#include <cstddef>
#include <vector>

#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"

namespace graspgen {

// the retreat along r_O (object frame, unit) is free for the links that do not touch at the grasp
bool retreatFree(const PlannerModel& m, PlannerData& d, const Vec3& r_O);

// The way out after coming in along each of a grasp's approach candidates dirs (object frame):
// the reverse of the approach, else +z of the object frame (up, off a table in the object's
// frame). Each retreat is swept once, when first needed: once up is known free, a candidate's
// own reverse only for the way in taken (retreat).
class WayOut {
 public:
  WayOut(const PlannerModel& m, PlannerData& d, const std::vector<Vec3>& dirs);
  // a free way out after the approach along dirs[k]
  bool after(std::size_t k);
  // its direction, the reverse of dirs[k] where free (after(k) true)
  Vec3 retreat(std::size_t k);
  // a free way out after one of the candidates at least
  bool any();

 private:
  bool upFree();
  bool free(const Vec3& r_O);  // retreatFree, from the bounds at the grasp found once
  const PlannerModel& m_;
  PlannerData& d_;
  const std::vector<Vec3>& dirs_;
  signed char up_ = -1;            // -1 untested, else the retreat up is free
  std::vector<signed char> back_;  // [dirs] the same for the reverse of dirs[k]
  std::vector<double> start_;      // [links] the retreats' bounds at the grasp (HandSweep::start)
};

}  // namespace graspgen
