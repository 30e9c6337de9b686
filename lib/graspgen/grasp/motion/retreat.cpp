#include "graspgen/grasp/motion/retreat.hpp"

#include "graspgen/grasp/motion/approach.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/swept_clearance.hpp"
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

WayOut::WayOut(const PlannerModel& m, PlannerData& d, const std::vector<Vec3>& dirs)
    : m_(m), d_(d), dirs_(dirs), back_(dirs.size(), -1) {
  const double D = m.options.motion.retreat_distance;
  const int links = int(m.hand.links.size());
  sweep_.pose = [this, D](double t) { movePalm(d_, palmBackedOff(d_.motion.X_grasp, r_O_, -t * D)); };
  sweep_.speed.assign(links, D);
  sweep_.until.assign(links, 1.0);
  for (int l = 0; l < links; ++l)
    if (d.motion.contact[l]) sweep_.until[l] = -1;
}

bool WayOut::free(const Vec3& r_O) {
  // the joints at the grasp: the way in's tests between two retreats pose the hand otherwise
  forwardKinematics(m_.hand, d_.hand, d_.motion.q_grasp);
  r_O_ = r_O;
  // every retreat leaves the grasp: the links' bounds there found once
  if (sweep_.start.empty()) sweep_.start = sweepStart(m_, d_, sweep_, m_.options.contact_tolerance);
  return sweepFree(m_, d_, sweep_, m_.options.contact_tolerance);
}

bool WayOut::upFree() {
  if (up_ < 0) up_ = free(Vec3::UnitZ());
  return up_ != 0;
}

bool WayOut::backFree(std::size_t k) {
  if (back_[k] < 0) back_[k] = free(-dirs_[k]);
  return back_[k] != 0;
}

bool WayOut::after(std::size_t k) {
  if (back_[k] < 0 && up_ == 1) return true;  // which of the two: retreat(k)'s to sweep
  return backFree(k) || upFree();
}

Vec3 WayOut::retreat(std::size_t k) { return backFree(k) ? Vec3(-dirs_[k]) : Vec3(Vec3::UnitZ()); }

bool WayOut::any() {
  for (std::size_t k = 0; k < dirs_.size(); ++k)
    if (after(k)) return true;
  return false;
}

}  // namespace graspgen
