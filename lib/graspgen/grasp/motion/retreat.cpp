#include "graspgen/grasp/motion/retreat.hpp"

#include "graspgen/grasp/motion/approach.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/swept_clearance.hpp"
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

namespace {

// the retreat along r_O: the palm moves straight from the grasp by retreat_distance (the hand
// at the grasp's joints: forwardKinematics first), every link that does not touch there checked
HandSweep retreatSweep(const PlannerModel& m, PlannerData& d, const Vec3& r_O) {
  const double D = m.options.motion.retreat_distance;
  const int links = int(m.hand.links.size());
  HandSweep sweep;
  sweep.pose = [&d, r_O, D](double t) { movePalm(d, palmBackedOff(d.motion.X_grasp, r_O, -t * D)); };
  sweep.speed.assign(links, D);
  sweep.until.assign(links, 1.0);
  for (int l = 0; l < links; ++l)
    if (d.motion.contact[l]) sweep.until[l] = -1;
  return sweep;
}

}  // namespace

bool retreatFree(const PlannerModel& m, PlannerData& d, const Vec3& r_O) {
  forwardKinematics(m.hand, d.hand, d.motion.q_grasp);
  return sweepFree(m, d, retreatSweep(m, d, r_O), m.options.contact_tolerance);
}

bool WayOut::free(const Vec3& r_O) {
  forwardKinematics(m_.hand, d_.hand, d_.motion.q_grasp);
  HandSweep sweep = retreatSweep(m_, d_, r_O);
  // every retreat leaves the grasp: the links' bounds there found once
  if (start_.empty()) start_ = sweepStart(m_, d_, sweep, m_.options.contact_tolerance);
  sweep.start = start_;
  return sweepFree(m_, d_, sweep, m_.options.contact_tolerance);
}

WayOut::WayOut(const PlannerModel& m, PlannerData& d, const std::vector<Vec3>& dirs)
    : m_(m), d_(d), dirs_(dirs), back_(dirs.size(), -1) {}

bool WayOut::upFree() {
  if (up_ < 0) up_ = free(Vec3::UnitZ());
  return up_ != 0;
}

bool WayOut::after(std::size_t k) {
  if (back_[k] < 0 && up_ == 1) return true;  // which of the two: retreat(k)'s to sweep
  if (back_[k] < 0) back_[k] = free(-dirs_[k]);
  return back_[k] != 0 || upFree();
}

Vec3 WayOut::retreat(std::size_t k) {
  if (back_[k] < 0) back_[k] = free(-dirs_[k]);
  return back_[k] ? Vec3(-dirs_[k]) : Vec3(Vec3::UnitZ());
}

bool WayOut::any() {
  for (std::size_t k = 0; k < dirs_.size(); ++k)
    if (after(k)) return true;
  return false;
}

}  // namespace graspgen
