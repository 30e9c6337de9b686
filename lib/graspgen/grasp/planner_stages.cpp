#include "graspgen/grasp/planner_stages.hpp"

#include <algorithm>

#include "graspgen/grasp/contact_strategy.hpp"
#include "graspgen/grasp/motion/plan_motion.hpp"
#include "graspgen/grasp/stage_timer.hpp"
#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

void sampleFrame(const PlannerModel& m, PlannerData& d, const Pose& X_OP, const Vec3* targets_O) {
  d.outcome.begin();
  d.targets = m.options.use_hierarchy ? targets_O : nullptr;
  d.X_OP = X_OP;
  d.X_PO = X_OP.inverse();
  d.touches.clear();
  d.contact_points.clear();
  d.placed = 0;
  d.lost = nullptr;
  d.thumb_misses = false;
}

void startAtRest(const PlannerModel& m, PlannerData& d) {
  d.q = m.hand.q_rest;
  forwardKinematics(m.hand, d.hand, d.q);
  poseHand(m.hand, d.hand, d.X_OP, d.collision);
  d.locked.assign(m.hand.nq(), false);
}

bool filterContacts(const PlannerModel& m, PlannerData& d) {
  PlannerStats& st = d.outcome.counts;
  ++st.placed_histogram[std::min<size_t>(size_t(d.placed), 5)];
  ++st.contact_histogram[std::min<size_t>(d.contact_points.size(), 5)];
  if (d.lost) return d.outcome.end(FrameStage::PlaceFingers, d.lost);
  if (int(d.contact_points.size()) < m.options.min_contacts || !m.strategy->confirmPlacement(m, d))
    return d.outcome.end(FrameStage::ContactFilters, &PlannerStats::too_few_contacts);
  ++st.with_min_contacts;
  return true;
}

bool evaluateStability(const PlannerModel& m, PlannerData& d, GraspQuality& quality) {
  {
    StageTimer timer(d.outcome.counts.t_stability);
    quality = evaluateGrasp(d.contact_points, plannerWrenchOptions(m));
  }
  if (!quality.force_closure) return d.outcome.end(FrameStage::Stability, &PlannerStats::not_force_closure);
  return true;
}

Grasp makePlannedGrasp(const PlannerModel& m, const PlannerData& d, std::uint64_t f, const GraspQuality& quality) {
  Grasp g;
  g.frame_index = f;
  g.X_OP = d.X_OP;
  g.contact_count = int(d.contact_points.size());
  g.epsilon = quality.epsilon;
  m.strategy->describeContacts(m, d, g);
  // the smallest curvature score among the contacts that count
  g.curvature_quality = 1.0;
  for (const auto* list : {&g.fingers, &g.link_contacts})
    for (const FingerContact& fc : *list)
      if (fc.in_contact) g.curvature_quality = std::min(g.curvature_quality, fc.curvature_score);
  g.joints = m.hand.namedJointValues(d.q);
  return g;
}

const FrameOutcome& planFrame(const PlannerModel& m, PlannerData& d, std::uint64_t f, const Pose& X_OP, Grasp& g,
                              const Vec3* targets_O) {
  const ContactStrategy& strategy = *m.strategy;
  sampleFrame(m, d, X_OP, targets_O);
  GraspQuality quality;
  if (!strategy.frameCanHoldGrasp(m, d) || !strategy.placePalm(m, d) || !strategy.placeFingers(m, d) ||
      !filterContacts(m, d) || !evaluateStability(m, d, quality))
    return d.outcome;
  g = makePlannedGrasp(m, d, f, quality);
  if (!m.motion) {
    d.outcome.accept();
    return d.outcome;
  }
  if (planGraspMotion(m, d, g)) d.outcome.accept(FrameStage::Motion);
  return d.outcome;
}

}  // namespace graspgen
