// The planner's stages called one at a time on a PlannerData (planner_stages.hpp), each against an
// oracle of its own: the geometry of a sphere or a rod, the options, the stage's definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include "../test_temp.hpp"
#include "graspgen/grasp/contact_strategy.hpp"
#include "graspgen/grasp/grasp_planner.hpp"
#include "graspgen/grasp/palm_placement.hpp"
#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_stages.hpp"
#include "graspgen/grasp/strategies/fingertip_contacts.hpp"
#include "graspgen/grasp/strategies/link_contacts.hpp"
#include "graspgen/grasp/strategies/pad_contacts.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "motion_fixtures.hpp"

using namespace graspgen;
using namespace graspgen::motion_test;

namespace {

// the SAH hand and a 4 cm sphere (20 * 16 faces), coarse samples: for the stages that read neither
std::unique_ptr<Setup> sahAndSmallSphere(const PlannerOptions& options = {}) {
  return setup(makeIcosphere(0.04, 2), shipped("sah"), 0.02, options);
}

Pose palmAt(const Vec3& p) {
  Pose X = Pose::Identity();
  X.translation() = p;
  return X;
}

// the Barrett palm across a 16 mm rod along the object's z axis, 19 cm above the wrist: every
// finger closes round it (test_planner.cpp's frame)
Pose barrettOverRod() {
  Mat3 R_OP;
  R_OP.col(0) = Vec3::UnitZ();
  R_OP.col(1) = Vec3::UnitX();
  R_OP.col(2) = Vec3::UnitY();
  Pose X_OP = Pose::Identity();
  X_OP.linear() = R_OP;
  X_OP.translation() = -(R_OP * Vec3(0, 0, 0.19));
  return X_OP;
}

}  // namespace

TEST(PlannerStages, TheStrategyIsTheOneTheOptionsName) {
  PlannerOptions o;
  for (ContactKind k : {ContactKind::Fingertips, ContactKind::Links}) {
    o.contacts = k;
    const auto s = sahAndSmallSphere(o);
    const ContactStrategy* strategy = s->model->strategy.get();
    ASSERT_NE(strategy, nullptr);
    EXPECT_EQ(strategy->kind(), k) << contactKindName(k);
    if (k == ContactKind::Fingertips) {
      EXPECT_NE(dynamic_cast<const FingertipContacts*>(strategy), nullptr);
    } else {
      EXPECT_NE(dynamic_cast<const LinkContacts*>(strategy), nullptr);
    }
  }
  o.contacts = ContactKind::Pads;
  const auto franka = setup(makeIcosphere(0.02, 2), shipped("franka_hand"), 0.01, o);
  EXPECT_NE(dynamic_cast<const PadContacts*>(franka->model->strategy.get()), nullptr);
}

TEST(PlannerStages, SampleFrameStartsAFrameAtItsPose) {
  PlannerOptions o;
  o.use_hierarchy = false;
  const auto s = sahAndSmallSphere(o);
  PlannerData& d = *s->data;
  d.outcome.counts.candidates = 7;  // a previous frame's counts
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Vec3(0.1, -0.2, 0.3);
  const Vec3 targets[2] = {Vec3::Zero(), Vec3::UnitX()};
  sampleFrame(*s->model, d, X, targets);
  EXPECT_EQ(d.outcome.counts.frames, 1u);
  EXPECT_EQ(d.outcome.counts.candidates, 0u);
  EXPECT_TRUE((d.X_PO * d.X_OP).isApprox(Pose::Identity(), 1e-12));
  EXPECT_EQ(d.targets, nullptr) << "without the hierarchy the chord targets are not used";
}

TEST(PlannerStages, EarlyRejectionEndsAFrameWhoseThumbReachesNoSurface) {
  // oracle: the palm so far from a 4 cm sphere that the ball round the thumb's workspace spheres
  // (planner model, palm frame) stays clear of it
  const auto s = sahAndSmallSphere();
  const PlannerModel& pm = *s->model;
  const auto& [c_P, r] = pm.sphere_bounds[0];
  const Vec3 far = Vec3(1, 0, 0) * (c_P.norm() + r + 0.04 + s->hand->fingers[0].tip_radius + 0.05);
  PlannerData& d = *s->data;
  Grasp g;
  const FrameOutcome& out = planFrame(pm, d, 0, palmAt(far), g);
  EXPECT_FALSE(out.grasp);
  EXPECT_EQ(out.stage, FrameStage::SampleFrame) << frameStageName(out.stage);
  EXPECT_EQ(out.counts.rejected_early, 1u);
  EXPECT_EQ(out.counts.frames, 1u);
}

TEST(PlannerStages, PlacePalmAgreesWithTheGeometryOfASphere) {
  // a 30 cm sphere and the SAH palm moved along a line through it: where every bounding ball of
  // the links no finger moves lies outside the sphere, the palm must stand free; where one ball
  // lies wholly inside the inscribed polyhedron's ball, it is buried and the stage ends the frame
  const double R = 0.3;
  const auto s = setup(makeIcosphere(R, 3), shipped("sah"), 0.05);
  const PlannerModel& pm = *s->model;
  const FingertipContacts strategy;
  PlannerData& d = *s->data;
  HandData rest = makeHandData(*s->hand);
  forwardKinematics(*s->hand, rest, s->hand->q_rest);
  const Vec3 centre = s->object->bounds.centre();
  int free = 0, buried = 0;
  for (double t = -0.6; t <= 0.6; t += 0.01) {
    const Pose X_OP = palmAt(Vec3(t, 0.3 * t, -0.2 * t));
    bool all_out = true, one_in = false;
    for (size_t l = 0; l < s->hand->links.size(); ++l) {
      if (pm.link_finger_order[l] >= 0) continue;
      for (const auto& [c_L, r] : pm.link_balls[l]) {
        const double dist = (X_OP * (rest.X_PL[l] * c_L) - centre).norm();
        all_out &= dist - r > R;
        one_in |= dist + r < 0.95 * R;  // an icosphere of 1280 faces holds the ball of 0.99 R
      }
    }
    if (!all_out && !one_in) continue;  // the boundary: no oracle there
    sampleFrame(pm, d, X_OP);
    const bool placed = strategy.placePalm(pm, d);
    if (all_out) {
      ++free;
      EXPECT_TRUE(placed) << "offset " << t;
      EXPECT_EQ(d.outcome.counts.palm_collisions, 0u);
    } else {
      ++buried;
      EXPECT_FALSE(placed) << "offset " << t;
      EXPECT_EQ(d.outcome.stage, FrameStage::PlacePalm);
      EXPECT_EQ(d.outcome.counts.palm_collisions, 1u);
    }
  }
  EXPECT_GT(free, 10);
  EXPECT_GT(buried, 5);
}

TEST(PlannerStages, BarrettFingertipsStopOnTheRodSurface) {
  // oracle: the rod's geometry. Each closing finger's tip sphere (radius r) ends touching the
  // rod (radius 8 mm, 48 sides): its centre r + 8 mm from the axis (within the tolerance the sweep
  // bisects to, and the polygon's sagitta), the contact on the surface below it, the normal radial
  const double rod = 0.008;
  PlannerOptions o;
  o.frames = FrameKind::Grid;
  const auto s = setup(makeCylinder(rod, 0.2, 48), shipped("barrett"), 0.0065, o);
  const PlannerModel& pm = *s->model;
  const HandModel& hand = *s->hand;
  PlannerData& d = *s->data;
  sampleFrame(pm, d, barrettOverRod());
  ASSERT_TRUE(pm.strategy->frameCanHoldGrasp(pm, d));
  ASSERT_TRUE(pm.strategy->placePalm(pm, d));
  ASSERT_TRUE(pm.strategy->placeFingers(pm, d)) << frameStageName(d.outcome.stage);
  const double sagitta = rod * (1 - std::cos(M_PI / 48));
  ASSERT_EQ(d.placed, 3);
  ASSERT_EQ(d.contact_points.size(), 3u);
  for (int f = 0; f < 3; ++f) {
    const SurfaceContact& c = d.tips[size_t(f)];
    ASSERT_GE(c.triangle, 0) << f;
    const double r = hand.fingers[size_t(f)].tip_radius;
    const Vec3 tip = d.X_OP * fingertipCentre(hand, d.hand, f);
    const Vec3 radial = Vec3(tip.x(), tip.y(), 0).normalized();
    EXPECT_NEAR(Vec3(tip.x(), tip.y(), 0).norm(), rod + r, 0.25 * o.contact_tolerance + sagitta) << "finger " << f;
    EXPECT_LT((c.p - (rod * radial + Vec3(0, 0, tip.z()))).norm(), 1e-3) << "finger " << f;
    EXPECT_GT(c.n.dot(radial), 0.99) << "finger " << f;
    for (int j : hand.fingers[size_t(f)].joints) {
      EXPECT_GE(d.q[j], hand.q_lower[j] - 1e-12);
      EXPECT_LE(d.q[j], hand.q_upper[j] + 1e-12);
    }
  }
}

TEST(PlannerStages, ContactFiltersCountTheContactsLeft) {
  // oracle: the stage's definition (min_contacts, the histograms, a loss found by the placement)
  PlannerOptions o;
  o.min_contacts = 3;
  const auto s = sahAndSmallSphere(o);
  PlannerData& d = *s->data;
  const PlannerModel& pm = *s->model;
  sampleFrame(pm, d, Pose::Identity());
  const ContactPoint c{Vec3::UnitX(), Vec3::UnitX()};
  d.placed = 4;
  d.contact_points.assign(2, c);
  EXPECT_FALSE(filterContacts(pm, d));
  EXPECT_EQ(d.outcome.stage, FrameStage::ContactFilters);
  EXPECT_EQ(d.outcome.counts.too_few_contacts, 1u);
  EXPECT_EQ(d.outcome.counts.placed_histogram[4], 1u);
  EXPECT_EQ(d.outcome.counts.contact_histogram[2], 1u);
  sampleFrame(pm, d, Pose::Identity());
  d.placed = 7;
  d.contact_points.assign(3, c);
  EXPECT_TRUE(filterContacts(pm, d));
  EXPECT_EQ(d.outcome.counts.with_min_contacts, 1u);
  EXPECT_EQ(d.outcome.counts.placed_histogram[5], 1u) << "7 placed: the last bin (5 or more)";
  sampleFrame(pm, d, Pose::Identity());
  d.contact_points.assign(3, c);
  d.lost = &PlannerStats::palm_collisions;
  EXPECT_FALSE(filterContacts(pm, d));
  EXPECT_EQ(d.outcome.stage, FrameStage::PlaceFingers) << "a loss the placement found ends it there";
  EXPECT_EQ(d.outcome.counts.palm_collisions, 1u);
  EXPECT_EQ(d.outcome.counts.with_min_contacts, 0u);
}

TEST(PlannerStages, StabilityHoldsThreeEquatorContactsButNotTwoAntipodalOnes) {
  // oracle: a sphere's contacts with point friction. Two antipodal contacts cannot resist a
  // moment about the line through them; three 120 deg apart on the equator (mu 0.5) can
  PlannerOptions o;
  o.torsional_friction = 0;
  const auto s = sahAndSmallSphere(o);
  const PlannerModel& pm = *s->model;
  PlannerData& d = *s->data;
  const Vec3 c = s->object->bounds.centre();
  sampleFrame(pm, d, Pose::Identity());
  d.contact_points = {{c + 0.04 * Vec3::UnitX(), Vec3::UnitX()}, {c - 0.04 * Vec3::UnitX(), -Vec3::UnitX()}};
  GraspQuality q;
  EXPECT_FALSE(evaluateStability(pm, d, q));
  EXPECT_EQ(d.outcome.stage, FrameStage::Stability);
  EXPECT_EQ(d.outcome.counts.not_force_closure, 1u);
  sampleFrame(pm, d, Pose::Identity());
  d.contact_points.clear();
  for (int k = 0; k < 3; ++k) {
    const Vec3 n(std::cos(2 * M_PI * k / 3), std::sin(2 * M_PI * k / 3), 0);
    d.contact_points.push_back({c + 0.04 * n, n});
  }
  EXPECT_TRUE(evaluateStability(pm, d, q));
  EXPECT_GT(q.epsilon, 0.0);
  EXPECT_EQ(d.outcome.counts.not_force_closure, 0u);
}

TEST(PlannerStages, EveryFrameEndsOnceAtTheStageItsCounterBelongsTo) {
  // oracle: the counters' definitions (grasp_planner.hpp): a frame ends exactly once, in one of
  // rejected_early (sample frame), palm_collisions (place palm; pads: also the centring),
  // rest_finger_collisions (place fingers), too_few_contacts (place fingers or the filters),
  // not_force_closure (stability), no_way_in (motion) or force_closure (stability, or motion when
  // motions are planned), and gives a grasp exactly when force_closure
  using Counter = std::uint64_t PlannerStats::*;
  const std::vector<std::pair<Counter, std::vector<FrameStage>>> ends = {
      {&PlannerStats::rejected_early, {FrameStage::SampleFrame}},
      {&PlannerStats::palm_collisions, {FrameStage::PlacePalm, FrameStage::PlaceFingers}},
      {&PlannerStats::rest_finger_collisions, {FrameStage::PlaceFingers}},
      {&PlannerStats::too_few_contacts, {FrameStage::PlaceFingers, FrameStage::ContactFilters}},
      {&PlannerStats::not_force_closure, {FrameStage::Stability}},
      {&PlannerStats::no_way_in, {FrameStage::Motion}},
      {&PlannerStats::force_closure, {FrameStage::Stability, FrameStage::Motion}}};
  struct Case {
    std::string hand;
    ContactKind contacts;
  };
  for (const Case& k : {Case{"sah", ContactKind::Fingertips}, Case{"barrett", ContactKind::Links},
                        Case{"franka_hand", ContactKind::Pads}}) {
    PlannerOptions o;
    o.contacts = k.contacts;
    o.frames = FrameKind::Grid;
    o.positions = 2;
    o.orientations = 24;
    if (k.contacts == ContactKind::Pads) {
      o.min_contacts = 2;
      o.torsional_friction = 0.01;
    }
    const auto s = setup(makeCylinder(k.contacts == ContactKind::Pads ? 0.02 : 0.03, 0.12, 32), shipped(k.hand), 0.0065, o);
    const auto frames = makeFrameSampler(*s->object, *s->hand, *s->workspace, o);
    std::map<FrameStage, int> seen;
    for (std::uint64_t f = 0; f < frames->size(); ++f) {
      Grasp g;
      const FrameOutcome& out = planFrame(*s->model, *s->data, f, frames->palmPose(f), g);
      ASSERT_EQ(out.counts.frames, 1u);
      int ended = 0;
      for (const auto& [counter, stages] : ends) {
        if (out.counts.*counter == 0) continue;
        ++ended;
        EXPECT_EQ(out.counts.*counter, 1u) << k.hand << " frame " << f;
        EXPECT_NE(std::find(stages.begin(), stages.end(), out.stage), stages.end())
            << k.hand << " frame " << f << " ended at " << frameStageName(out.stage);
      }
      EXPECT_EQ(ended, 1) << k.hand << " frame " << f << " at " << frameStageName(out.stage);
      EXPECT_EQ(out.grasp, out.counts.force_closure == 1u) << k.hand << " frame " << f;
      ++seen[out.stage];
    }
    EXPECT_GE(seen.size(), 2u) << k.hand << ": the frames end in more than one stage";
  }
}
