#include "graspgen/grasp/planner_data.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>

#include "graspgen/grasp/link_certificates.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace graspgen {

PlannerData makePlannerData(const PlannerModel& model) {
  PlannerData d{};
  d.hand = makeHandData(model.hand);
  d.collision = makeHandCollisionData(model.hand);
  d.tips.resize(model.hand.fingers.size());
  d.visited.assign(model.object.samples.size(), 0);
  d.core_hit.assign(model.hand.fingers.size(), -1);
  const size_t links = model.hand.links.size();
  for (auto* v : {&d.free_lo, &d.free_hi, &d.hit_lo, &d.hit_hi, &d.link_speed}) v->assign(links, 0.0);
  d.nearest_triangle.resize(links);
  for (size_t l = 0; l < links; ++l) d.nearest_triangle[l].assign(model.hand.links[l].shapes.size(), -1);
  clearCertificates(d);
  if (model.motion) d.motion = makeMotionScratch(*model.motion);
  if (model.pads) d.pad.probe = std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(1e-9, 1e-9, 1e-9));
  return d;
}

}  // namespace graspgen
