// Surface grasp frames, the hand's grasp axis and link contacts (power grasps), on analytic cases.
#include <gtest/gtest.h>

#include "../test_temp.hpp"
#include "graspgen/grasp/grasp_planner.hpp"
#include "graspgen/grasp/grasp_verify.hpp"
#include "graspgen/grasp/surface_frames.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/mesh_validation.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;

namespace {

struct Models {
  std::shared_ptr<const HandModel> hand;
  std::shared_ptr<const ObjectModel> object;
  std::shared_ptr<const HandWorkspace> workspace;
};

Models models(const TriangleMesh& mesh, const std::string& hand) {
  Models m;
  m.hand = loadHand(std::string(GRASPGEN_SOURCE_DIR) + "/hands/" + hand + "/hand.yaml");
  m.object = buildObjectModel(mesh, "test mesh", ObjectModelOptions{});
  WorkspaceOptions wo;
  wo.cache_dir = graspgen::test::scratchDir("cache").string();
  m.workspace = buildHandWorkspace(*m.hand, wo);
  return m;
}

}  // namespace

TEST(SurfaceFrames, ChordsOfASphereAreDiameters) {
  // on a sphere every inward ray leaves through the antipode: the chord is a diameter
  const double r = 0.04;
  const Models m = models(makeIcosphere(r, 3), "sah");
  SurfaceFrameOptions o;
  o.points = 50;
  o.rolls = 4;
  o.standoffs = {0.0, 0.02};
  const SurfaceFrameSampler s(*m.object, *m.hand, *m.workspace, o);
  ASSERT_EQ(s.chords().size(), 50u);
  EXPECT_EQ(s.size(), 50u * 4 * 2);
  for (const auto& c : s.chords()) {
    EXPECT_NEAR((c.q - c.p).norm(), 2 * r, 2e-3);  // a faceted sphere: within its sagitta
    EXPECT_NEAR(0.5 * (c.p + c.q).norm(), 0.0, 5e-3);  // face normals are a facet off the radius
  }
  // farthest-point order: the first chords are spread (no two of the first 8 share an end region)
  for (size_t i = 0; i < 8; ++i)
    for (size_t j = i + 1; j < 8; ++j) EXPECT_GT((s.chords()[i].p - s.chords()[j].p).norm(), 0.02);
}

TEST(SurfaceFrames, FramesPutTheHandAxisOnTheChordAndTheThumbAtItsTarget) {
  const Models m = models(makeBox(Vec3(0.05, 0.05, 0.08)), "sah");
  const HandGraspAxis a = handGraspAxis(*m.hand, *m.workspace);
  const double r = m.hand->fingers[0].tip_radius;  // every SAH fingertip: 13 mm
  for (bool thumb_at_surface : {true, false}) {
    SurfaceFrameOptions o;
    o.points = 20;
    o.rolls = 3;
    o.standoffs = {0.0, 0.015};
    o.thumb_at_surface = thumb_at_surface;
    const SurfaceFrameSampler s(*m.object, *m.hand, *m.workspace, o);
    for (std::uint64_t f = 0; f < s.size(); ++f) {
      const auto& c = s.chords()[f / (3 * 2)];
      const Pose X = s.palmPose(f);
      EXPECT_NEAR((X.linear() * a.axis_P - c.u).norm(), 0.0, 1e-12);  // axis along the chord
      const Vec3 back = o.standoffs[f % 2] * (X.linear() * a.approach_P);
      if (thumb_at_surface) {
        // the thumb's target for this thickness lands just outside p (stand-off aside)
        const Vec3 tip = X * a.thumbTip((c.q - c.p).norm() + 2 * r) + back;
        EXPECT_NEAR((tip - (c.p - r * c.u)).norm(), 0.0, 1e-12);
      } else {
        // the centre lands on the midpoint, moved back by the stand-off along the approach
        EXPECT_NEAR((X * a.centre_P + back - 0.5 * (c.p + c.q)).norm(), 0.0, 1e-12);
      }
    }
    // the same options give the same frames (seeded)
    const SurfaceFrameSampler t(*m.object, *m.hand, *m.workspace, o);
    for (std::uint64_t f = 0; f < s.size(); ++f) EXPECT_TRUE(s.palmPose(f).isApprox(t.palmPose(f), 0.0));
  }
  // the thumb target moves against the axis as the thickness grows (the fingers reach farther)
  EXPECT_LT((a.thumbTip(0.08) - a.thumbTip(0.02)).dot(a.axis_P), 0.0);
}

TEST(SurfaceFrames, HandAxisOpposesThumbToFingers) {
  // the SAH thumb pushes towards the palm (-x) and the fingers away from it: the axis runs from
  // the thumb's side to the fingers' and the two pushes oppose
  const Models m = models(makeBox(Vec3(0.05, 0.05, 0.05)), "sah");
  const HandGraspAxis a = handGraspAxis(*m.hand, *m.workspace);
  EXPECT_LT(a.thumb_push_P.dot(a.fingers_push_P), 0.0);
  EXPECT_GT(a.axis_P.dot(a.thumb_push_P), 0.5);
  EXPECT_NEAR(a.axis_P.norm(), 1.0, 1e-12);
  EXPECT_NEAR(a.approach_P.dot(a.axis_P), 0.0, 1e-12);
}

TEST(LinkContacts, BarrettWrapsACylinderAndEveryGraspVerifies) {
  const Models m = models(makeCylinder(0.03, 0.12, 48), "barrett");
  PlannerOptions o;
  o.frames = FrameKind::Surface;
  o.surface.points = 24;
  o.surface.rolls = 4;
  o.contacts = ContactKind::Links;
  o.motion.plan = false;  // these power grasps get no way in (docs/method.md, "The way in and out")
  const PlannerResult r = planGrasps(*m.object, *m.hand, *m.workspace, o);
  ASSERT_GT(r.grasps.size(), 0u) << "the Barrett found no power grasp on a 6 cm cylinder";
  VerifyOptions vo;
  int link_contacts = 0;
  for (const Grasp& g : r.grasps) {
    const GraspCheck c = verifyGrasp(*m.object, *m.hand, g, vo);
    EXPECT_TRUE(c.ok) << "frame " << g.frame_index << ": " << (c.problems.empty() ? "" : c.problems.front());
    EXPECT_GE(g.contact_count, 3);
    for (const FingerContact& fc : g.fingers) link_contacts += !fc.link.empty();
    for (const FingerContact& fc : g.link_contacts) {
      EXPECT_FALSE(fc.link.empty());
      // a contact lies on the cylinder's surface: on its side or a cap
      const double side = std::abs(Eigen::Vector2d(fc.p_O.x(), fc.p_O.y()).norm() - 0.03);
      const double cap = std::abs(std::abs(fc.p_O.z()) - 0.06);
      EXPECT_LT(std::min(side, cap), 1e-3);
    }
  }
  EXPECT_GT(link_contacts, 0);
}

TEST(SurfaceFrames, FingersTryTheCandidateNearestTheirChordEndFirst) {
  // with one candidate per finger, the candidate tried is the one a brute-force search finds: of
  // the samples whose fingertip centre lies in one of the finger's spheres (and, after the thumb,
  // whose normal faces away from the thumb's), the nearest the chord end (p thumb, q the others)
  const Models m = models(makeIcosphere(0.04, 3), "sah");
  PlannerOptions o;
  o.frames = FrameKind::Surface;
  o.surface.points = 40;
  o.surface.rolls = 4;
  o.thumb_candidates = 1;
  o.finger_candidates = 1;
  const PlannerResult r = planGrasps(*m.object, *m.hand, *m.workspace, o);
  ASSERT_GT(r.grasps.size(), 0u) << "no grasp on a sphere with one candidate per finger";
  // at most one candidate per finger and frame
  EXPECT_LE(r.stats.candidates, r.stats.frames * m.hand->fingers.size());
  const auto* s = dynamic_cast<const SurfaceFrameSampler*>(r.frames.get());
  ASSERT_NE(s, nullptr);
  for (const Grasp& g : r.grasps) {
    const auto& chord = s->chords()[g.frame_index / 4];
    const Pose X_PO = g.X_OP.inverse();
    const Vec3 n_thumb = g.fingers[0].n_O;
    for (size_t f = 0; f < g.fingers.size(); ++f) {
      if (g.fingers[f].triangle < 0) continue;
      const Vec3 target = f == 0 ? chord.p : chord.q;
      const double tip = m.hand->fingers[f].tip_radius;
      double best = 1e9;
      Vec3 best_p = Vec3::Zero();
      for (const SurfaceSample& sm : m.object->samples) {
        if (f > 0 && sm.n.dot(n_thumb) > 0) continue;
        const Vec3 c_P = X_PO * (sm.p + tip * sm.n);
        bool inside = false;
        for (const WorkspaceSphere& sp : m.workspace->fingers[f].spheres) inside |= (c_P - sp.centre_P).norm() <= sp.radius;
        if (inside && (sm.p - target).squaredNorm() < best) { best = (sm.p - target).squaredNorm(); best_p = sm.p; }
      }
      EXPECT_LT((g.fingers[f].p_O - best_p).norm(), 1e-12) << "frame " << g.frame_index << " finger " << f;
    }
  }
}

TEST(SurfaceFrames, ThumbTargetIsTheEntryOfTheNearestSeparation) {
  // frame_sampler.hpp: thumb_tip_P[i] is for L = i * separation_step; thumbTip(L) the nearest
  // entry, clamped to the table
  HandGraspAxis a;
  a.separation_step = 0.005;
  for (int i = 0; i < 4; ++i) a.thumb_tip_P.push_back(Vec3(i, 0, 0));
  const std::vector<std::pair<double, double>> want = {{0.0, 0}, {0.0024, 0}, {0.0026, 1}, {0.0049, 1}, {0.0074, 1},
                                                       {0.0076, 2}, {0.015, 3}, {0.5, 3}, {-0.01, 0}};
  for (const auto& [L, i] : want) EXPECT_EQ(a.thumbTip(L).x(), i) << "L = " << L;
}
