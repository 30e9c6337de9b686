// The motion stage's distance bounds and sweeps (grasp/motion/swept_clearance.hpp) against
// brute force: FCL's own distance and collide of every link shape with a BVH of its own of the
// mesh, the open Barrett (cylinder, box and sphere links) at seeded poses round the can; and
// the slide hand's fingertip driven at a thin plate, whose geometry says where it touches.
#include <gtest/gtest.h>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "../slide_hand.hpp"
#include "../test_temp.hpp"
#include "graspgen/grasp/hand_object_tests.hpp"
#include "graspgen/grasp/motion/approach.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/swept_clearance.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/surface_query.hpp"
#include "motion_fixtures.hpp"

using namespace graspgen;
using namespace graspgen::motion_test;

TEST(Motion, HandClearByNeverPassesAHandNearerThanTheClearanceOnTheBarrettsCylinders) {
  // brute force against the fast path: the open Barrett (cylinder, box and sphere links) at 400
  // seeded palm poses round the can, 3 to 20 cm from its axis; oracle: FCL's distance from each
  // link shape to a BVH of its own of the mesh. Clear (handClearBy) must mean the oracle's least
  // distance is at least the clearance; poses a cylinder alone keeps within it must be found
  OpenBarrettRoundTheCan f;
  const PlannerModel& m = *f.s->model;
  PlannerData& d = *f.s->data;
  const HandModel& hand = *f.s->hand;
  const fcl::CollisionObjectd& object = f.object;
  HandData& data = f.data;
  HandCollisionData& cd = f.cd;
  const double c = m.options.motion.clearance;
  std::mt19937 rng(7);
  int clear = 0, cylinder_within = 0, cylinder_within_refused = 0;
  for (int k = 0; k < 400; ++k) {
    const Pose X = palmRoundTheCan(rng);
    poseMotionHand(m, d, hand.q_rest, X);
    const bool fast = handClearBy(m, d, c);
    poseHand(hand, data, X, cd);
    double least = 1e9, least_other = 1e9;
    for (size_t l = 0; l < cd.objects.size(); ++l)
      for (size_t i = 0; i < cd.objects[l].size(); ++i) {
        fcl::DistanceResultd res;
        const double dist = fcl::distance(&object, cd.objects[l][i].get(), fcl::DistanceRequestd(), res);
        least = std::min(least, dist);
        if (hand.links[l].shapes[i].geometry->getNodeType() != fcl::GEOM_CYLINDER) least_other = std::min(least_other, dist);
      }
    if (fast) {
      ++clear;
      EXPECT_GE(least, c - 1e-6) << "pose " << k << ": clear, but a link is " << least << " m from the can";
    }
    if (least > 0 && least < c && least_other >= c) {
      ++cylinder_within;
      cylinder_within_refused += !fast;
    }
  }
  EXPECT_GT(clear, 20);
  EXPECT_GT(cylinder_within, 5) << "no pose where a cylinder alone is within the clearance: the test checks nothing";
  EXPECT_EQ(cylinder_within_refused, cylinder_within);
}

TEST(Motion, LinkClearanceIsALowerBoundOfEachLinksDistanceOnTheBarrettsCylinders) {
  // brute force against the fast path: the open Barrett at 400 seeded palm poses round the can;
  // oracle: FCL's distance from each link shape to a BVH of its own of the mesh. linkClearance's
  // value past its floor bounds the link's least distance from below (the sweeps' steps are that
  // long); cylinder links between floor and ceiling (the capsule distance) must be met
  OpenBarrettRoundTheCan f;
  const PlannerModel& m = *f.s->model;
  PlannerData& d = *f.s->data;
  const HandModel& hand = *f.s->hand;
  const fcl::CollisionObjectd& object = f.object;
  HandData& data = f.data;
  HandCollisionData& cd = f.cd;
  const double floor = 1e-4, ceiling = m.options.motion.clearance;
  std::mt19937 rng(8);
  int bounded = 0, cylinders_between = 0;
  for (int k = 0; k < 400; ++k) {
    const Pose X = palmRoundTheCan(rng);
    poseMotionHand(m, d, hand.q_rest, X);
    poseHand(hand, data, X, cd);
    for (size_t l = 0; l < cd.objects.size(); ++l) {
      double least = 1e9;
      bool cylinder = false;
      for (size_t i = 0; i < cd.objects[l].size(); ++i) {
        fcl::DistanceResultd res;
        least = std::min(least, fcl::distance(&object, cd.objects[l][i].get(), fcl::DistanceRequestd(), res));
        cylinder |= hand.links[l].shapes[i].geometry->getNodeType() == fcl::GEOM_CYLINDER;
      }
      const double fast = linkClearance(m, d, int(l), floor, ceiling);
      if (fast <= floor) continue;
      ++bounded;
      ASSERT_LE(fast, least + 1e-6) << "pose " << k << ", " << hand.links[l].name << ": " << fast << " m clear, but " << least << " m from the can";
      cylinders_between += cylinder && hand.links[l].shapes.size() == 1 && fast < ceiling && least < ceiling;
    }
  }
  EXPECT_GT(bounded, 1000);
  EXPECT_GT(cylinders_between, 20) << "no cylinder link between floor and ceiling: the capsule distance is not checked";
}

TEST(Motion, ASpheresCappedVerdictIsItsExactOneAndLinkTouchesObjectIsFclsAnswer) {
  // brute force against the fast path: the open Barrett at 400 seeded palm poses round the can,
  // nearer than the clearance test's (the probes of a close meet links that touch). A sphere's
  // verdict with its distance searched only up to a cap (linkTouchesObject's yes/no test) is the
  // one searched to the end, its clear the least of that one's and the cap; linkTouchesObject is
  // FCL's collide of each shape with a BVH of its own of the mesh
  OpenBarrettRoundTheCan f;
  const PlannerModel& m = *f.s->model;
  PlannerData& d = *f.s->data;
  const HandModel& hand = *f.s->hand;
  HandData& data = f.data;
  HandCollisionData& cd = f.cd;
  std::vector<std::pair<int, size_t>> sphere_shapes;
  for (size_t l = 0; l < m.shape_bounds.size(); ++l)
    for (size_t i = 0; i < m.shape_bounds[l].size(); ++i)
      if (m.shape_bounds[l][i].kind == ShapeBounds::Kind::Sphere) sphere_shapes.push_back({int(l), i});
  ASSERT_FALSE(sphere_shapes.empty());
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  int spheres = 0, spheres_touching = 0, links_touching = 0, links = 0;
  for (int k = 0; k < 400; ++k) {
    // the palm moved so that one sphere's surface is within 2 mm of the can's, in or out
    Pose X = palmRoundTheCan(rng);
    poseMotionHand(m, d, hand.q_rest, X);
    const auto [sl, si] = sphere_shapes[size_t(k) % sphere_shapes.size()];
    const Vec3 c = d.X_OP * d.hand.X_PL[sl] * m.shape_bounds[sl][si].a;
    Vec3 near;
    m.object.surface().surfaceDistance(c, &near);
    const Vec3 out = (m.object.surface().inside(c) ? near - c : c - near).normalized();  // the outward normal there
    X.translation() += near + (m.shape_bounds[sl][si].r + 0.002 * u(rng)) * out - c;
    poseMotionHand(m, d, hand.q_rest, X);
    poseHand(hand, data, X, cd);
    for (size_t l = 0; l < cd.objects.size(); ++l) {
      const Pose X_OL = d.X_OP * d.hand.X_PL[l];
      bool oracle = false;
      for (size_t i = 0; i < cd.objects[l].size(); ++i) {
        fcl::CollisionResultd res;
        fcl::collide(&f.object, cd.objects[l][i].get(), fcl::CollisionRequestd(), res);
        oracle |= res.isCollision();
        if (m.shape_bounds[l][i].kind != ShapeBounds::Kind::Sphere) continue;
        ++spheres;
        for (const double cap : {0.0, 0.002, 0.02}) {
          double exact = 0, capped = 0;
          const ShapeVerdict full = shapeVerdict(m, d, int(l), i, X_OL, 1e-5, exact);
          ASSERT_EQ(shapeVerdict(m, d, int(l), i, X_OL, 1e-5, capped, cap), full) << "pose " << k << ", " << hand.links[l].name;
          spheres_touching += full == ShapeVerdict::Touches && cap == 0.0;
          if (full == ShapeVerdict::Free) {
            EXPECT_NEAR(capped, std::min(exact, cap), 1e-9) << "pose " << k << ", cap " << cap;
          }
        }
      }
      poseLinkShapes(m, d, int(l));
      ++links;
      links_touching += oracle;
      ASSERT_EQ(linkTouchesObject(m, d, int(l)), oracle) << "pose " << k << ", " << hand.links[l].name;
    }
  }
  EXPECT_GT(spheres_touching, 10) << "no sphere touching the can of " << spheres << ": the verdicts are not compared where it matters";
  EXPECT_GT(links_touching, 50) << "of " << links << " links";
  EXPECT_GT(links - links_touching, 50);
}

TEST(Motion, LinkClearanceOfABoxIsTheSameWhereverItsLevelSearchStarts) {
  // brute force against the fast path: the open Barrett (box palm and links) at 400 seeded palm
  // poses round the can, 1.5 to 10 cm from its axis. A box's grown-box level search starts
  // where that shape's last query ended (MotionScratch::box_level); its answer must be the one
  // of a search from the largest level (a fresh scratch) and from every other start
  OpenBarrettRoundTheCan f;
  const PlannerModel& m = *f.s->model;
  PlannerData& d = *f.s->data;
  PlannerData fresh = makePlannerData(m);
  const HandModel& hand = *f.s->hand;
  const double floor = m.options.contact_tolerance, ceiling = m.options.motion.clearance;
  std::mt19937 rng(10);
  int decided_by_a_level = 0;
  for (int k = 0; k < 400; ++k) {
    Pose X = palmRoundTheCan(rng);
    X.translation().head<2>() *= 0.5;
    poseMotionHand(m, d, hand.q_rest, X);
    for (size_t l = 0; l < hand.links.size(); ++l) {
      if (m.motion->grown_boxes[l].empty() || m.motion->grown_boxes[l][0].empty()) continue;
      const double warm = linkClearance(m, d, int(l), floor, ceiling);
      for (int start = 0; start < int(m.motion->levels.size()); ++start) {
        poseMotionHand(m, fresh, hand.q_rest, X);
        for (int& level : fresh.motion.box_level[l]) level = start;
        ASSERT_EQ(linkClearance(m, fresh, int(l), floor, ceiling), warm) << "pose " << k << ", " << hand.links[l].name << ", from level " << start;
      }
      for (const double level : m.motion->levels) decided_by_a_level += warm == level && level < ceiling;
    }
  }
  EXPECT_GT(decided_by_a_level, 20) << "no box bounded by a grown box below the clearance: the search is not checked";
}

TEST(Motion, SweepSelfFreeIsTheSampledTestOfEveryPair) {
  // brute force against the fast path: 200 seeded closes of the Barrett between random
  // configurations (the palm fixed); oracle: every self pair tested at every sample with
  // linksTouch (blocked when a pair touches on the way and not at the end). sweepSelfFree skips
  // a pair's samples while its capsules' gap shows it apart (linksGap); where linksGap is
  // positive linksTouch must be false
  OpenBarrettRoundTheCan f;
  const PlannerModel& m = *f.s->model;
  PlannerData& d = *f.s->data;
  const HandModel& hand = *f.s->hand;
  const double step = m.options.motion.clearance;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int blocked = 0, free = 0;
  for (int k = 0; k < 200; ++k) {
    VecX q0 = hand.q_rest, q1 = hand.q_rest;
    for (int j = 0; j < hand.nq(); ++j) {
      q0[j] = hand.q_lower[j] + u(rng) * (hand.q_upper[j] - hand.q_lower[j]);
      q1[j] = hand.q_lower[j] + u(rng) * (hand.q_upper[j] - hand.q_lower[j]);
    }
    HandSweep s;
    s.pose = [&](double t) { poseMotionHand(m, d, q0 + t * (q1 - q0), Pose::Identity()); };
    std::vector<double> joint_speed(hand.links.size(), 0.0);
    for (size_t l = 0; l < hand.links.size(); ++l)
      for (int j = 0; j < hand.nq(); ++j) joint_speed[l] += std::abs(q1[j] - q0[j]) * m.motion->reach[size_t(j)][l];
    double fastest = 0;
    for (double v : joint_speed) fastest = std::max(fastest, v);
    const int n = std::max(1, int(std::ceil(fastest / step)));
    std::vector<char> touched(m.motion->self_pairs.size(), 0);
    bool oracle = true;
    for (int i = 0; i <= n && oracle; ++i) {
      s.pose(double(i) / n);
      for (int l = 0; l < int(hand.links.size()); ++l) poseLinkShapes(m, d, l);
      for (size_t p = 0; p < touched.size(); ++p) {
        const auto [a, b] = m.motion->self_pairs[p];
        const bool hit = linksTouch(m, d, a, b);
        if (linksGap(m, d, a, b) > 0) {
          ASSERT_FALSE(hit) << "close " << k << ", pair " << a << " " << b;
        }
        if (i < n && hit) touched[p] = 1;
        if (i == n && touched[p] && !hit) oracle = false;
      }
    }
    ASSERT_EQ(sweepSelfFree(m, d, s, joint_speed, step), oracle) << "close " << k;
    (oracle ? free : blocked) += 1;
  }
  EXPECT_GT(blocked, 10);
  EXPECT_GT(free, 10);
}

namespace {

// brute force against the fast path: 300 seeded sweeps of the Barrett round the object, the palm
// sliding 8 cm in a random direction while the fingers close from the open rest by a random
// part of their range (the closing's kind of motion); oracle: FCL's collide of every link shape
// with a BVH of its own of the mesh at 400 poses along the sweep. A sweep sweepFree passes
// must touch at none of them; one it refuses must touch at some (to its resolution)
void sweepsAgainstTheOracle(const TriangleMesh& mesh, const PlannerOptions& options = {}) {
  OpenBarrettRoundTheCan f(mesh, options);
  const PlannerModel& m = *f.s->model;
  PlannerData& d = *f.s->data;
  const HandModel& hand = *f.s->hand;
  const double resolution = m.options.contact_tolerance;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  int passed = 0, refused = 0, refused_unseen = 0;
  for (int k = 0; k < 300; ++k) {
    const Pose X0 = palmRoundTheCan(rng);
    // a random direction, half of them leaning toward the can's axis (so that many touch)
    Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
    if (k % 2) dir = (dir - Vec3(X0.translation().x(), X0.translation().y(), 0).normalized()).normalized();
    const double D = 0.08;
    VecX q1 = hand.q_rest;
    for (int a = 0; a < hand.nq(); ++a) q1[a] += unit(rng) * 0.5 * (hand.q_upper[a] - hand.q_rest[a]);
    auto palmAt = [&](double t) { return palmBackedOff(X0, dir, -t * D); };
    auto qAt = [&](double t) -> VecX { return hand.q_rest + t * (q1 - hand.q_rest); };
    auto oracleTouches = [&](double t) {
      forwardKinematics(hand, f.data, qAt(t));
      poseHand(hand, f.data, palmAt(t), f.cd);
      for (const auto& shapes : f.cd.objects)
        for (const auto& o : shapes) {
          fcl::CollisionResultd res;
          if (fcl::collide(&f.object, o.get(), fcl::CollisionRequestd(), res) > 0) return true;
        }
      return false;
    };
    if (oracleTouches(0)) continue;  // a sweep must start outside the object
    HandSweep sweep;
    sweep.pose = [&](double t) { poseMotionHand(m, d, qAt(t), palmAt(t)); };
    sweep.speed.assign(hand.links.size(), D);
    for (size_t l = 0; l < hand.links.size(); ++l)
      for (int a = 0; a < hand.nq(); ++a) sweep.speed[l] += std::abs(q1[a] - hand.q_rest[a]) * m.motion->reach[a][l];
    sweep.until.assign(hand.links.size(), 1.0);
    const bool fast = sweepFree(m, d, sweep, resolution);
    bool touched = false;
    for (int i = 0; i <= 400 && !touched; ++i) touched = oracleTouches(i / 400.0);
    if (fast) {
      ++passed;
      EXPECT_FALSE(touched) << "sweep " << k << ": passed, but a link touches the can on the way";
    } else {
      ++refused;
      refused_unseen += !touched;
    }
  }
  std::printf("sweeps passed %d, refused %d (oracle free: %d)\n", passed, refused, refused_unseen);
  EXPECT_GT(passed, 30);
  EXPECT_GT(refused, 30) << "too few sweeps touch: the test checks little";
  EXPECT_LE(refused_unseen, refused / 10) << "refused sweeps the oracle sees free";
}

}  // namespace

TEST(Motion, SweepFreeNeverPassesASweepThatTouchesTheCanOnTheBarrett) { sweepsAgainstTheOracle(makeCylinder(0.035, 0.12, 32)); }

namespace {

// 12 seeded 2 mm plates, 4 cm wide, round the can's place, each turned at random
TriangleMesh thinPlates() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  TriangleMesh plates;
  for (int i = 0; i < 12; ++i) {
    Pose X = Pose::Identity();
    X.linear() = Quat(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    X.translation() = Vec3(0.08 * u(rng), 0.08 * u(rng), 0.06 * u(rng));
    plates.append(makeBox(Vec3(0.04, 0.04, 0.002)).transformed(X));
  }
  return plates;
}

}  // namespace

TEST(Motion, SweepFreeNeverPassesASweepThatCrossesThinPlatesOnTheBarrett) {
  // 12 seeded 2 mm plates, 4 cm wide, round the can's place, each turned at random: a step
  // certified too long jumps over one whole, and one link alone meets a plate. The clearance
  // (the bounds' ceiling) is 4 cm so that certified steps are longer than a link is thick: at
  // the default 1 cm a step twice too long still cannot carry a link past a plate
  const TriangleMesh plates = thinPlates();
  PlannerOptions options;
  options.motion.clearance = 0.04;
  sweepsAgainstTheOracle(plates, options);
}

namespace {

// the hand at q, its palm moved rigidly from X0 by D along dir over t in [0, 1], every link checked
HandSweep rigidSweep(const PlannerModel& m, PlannerData& d, const VecX& q, const Pose& X0, const Vec3& dir, double D) {
  HandSweep sweep;
  sweep.pose = [&m, &d, q, X0, dir, D](double t) { poseMotionHand(m, d, q, palmBackedOff(X0, dir, -t * D)); };
  sweep.speed.assign(m.hand.links.size(), D);
  sweep.until.assign(m.hand.links.size(), 1.0);
  return sweep;
}

// the slide hand (tests/slide_hand.hpp, written once into a scratch folder by the caller) and a
// 1 mm plate across y centred at (0.05, y, z), x 2-8 cm and 3 cm tall: in the path of the right
// fingertip (r 1 cm at x = 0.05, z = 0.1) of the open hand moved along +y; clearance 4 cm, so far
// from the plate the links' bounds and steps are long
std::unique_ptr<Setup> slideHandBeforeAPlate(const std::string& hand, double y, double z) {
  PlannerOptions options;
  options.motion.clearance = 0.04;
  Pose X = Pose::Identity();
  X.translation() = Vec3(0.05, y, z);
  return setup(makeBox(Vec3(0.06, 0.001, 0.03)).transformed(X), hand, 0.005, options);
}

}  // namespace

TEST(Motion, SweepFreeNeverJumpsAFingertipOverAThinPlate) {
  // the open slide hand (tests/slide_hand.hpp) slides 30 cm along +y; a 1 mm plate across y
  // stands in the right fingertip's path only (x 2-8 cm, z 8.5-11.5 cm: the palm passes 6.5 cm
  // below it, the left tip 6 cm aside), at 41 places 2 mm apart: whatever the phase of the
  // march, the tip's sphere (2 cm) meets it. Far from everything a link's bound is the
  // clearance (4 cm here), so the steps are long (up to 1.8 of it): a step certified when the
  // tip could have moved more than D0 + D1 carries it over the plate at some of the places.
  // Control: the same plate 5 mm above the tip's path lets every sweep pass
  const std::string hand = test::writeSlideHand(test::scratchDir("sweep_plate"), "slide");
  int refused = 0, passed_above = 0;
  const int places = 41;
  for (int i = 0; i < places; ++i) {
    const double y = 0.08 + 0.002 * i;
    for (double z : {0.1, 0.13}) {
      const auto s = slideHandBeforeAPlate(hand, y, z);
      const PlannerModel& m = *s->model;
      PlannerData& d = *s->data;
      const HandSweep sweep = rigidSweep(m, d, VecX::Zero(2), Pose::Identity(), Vec3::UnitY(), 0.3);
      sweep.pose(0.0);
      ASSERT_TRUE(handClearBy(m, d, 0.06)) << "the hand must start 6 cm clear of the plate";
      const bool free = sweepFree(m, d, sweep, m.options.contact_tolerance);
      if (z == 0.1) {
        refused += !free;
        EXPECT_FALSE(free) << "plate at y = " << y << ": the tip's sphere crosses it, but the sweep passes";
      } else {
        passed_above += free;
      }
    }
  }
  EXPECT_EQ(refused, places);
  EXPECT_EQ(passed_above, places) << "sweeps 5 mm clear of the plate refused: the test's geometry is off";
}

namespace {

// a grasp's retreats all leave its pose: sweepStart's bounds kept in HandSweep::start must not
// change a verdict. 60 seeded poses of the open Barrett round the can's place, each swept 20 cm
// rigidly in 8 seeded directions (every other one toward the can's axis), with the start kept
// and found afresh
void keptStartsAgainstFreshOnes(const TriangleMesh& mesh) {
  OpenBarrettRoundTheCan f(mesh);
  const PlannerModel& m = *f.s->model;
  PlannerData& d = *f.s->data;
  const HandModel& hand = *f.s->hand;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int free = 0, blocked = 0;
  for (int k = 0; k < 60; ++k) {
    const Pose X0 = palmRoundTheCan(rng);
    std::vector<double> start;
    for (int j = 0; j < 8; ++j) {
      Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
      if (j % 2) dir = (dir - Vec3(X0.translation().x(), X0.translation().y(), 0).normalized()).normalized();  // toward the can
      HandSweep sweep = rigidSweep(m, d, hand.q_rest, X0, dir, 0.2);
      sweep.until[0] = -1;  // one link left out, as a retreat leaves the contact links
      sweep.pose(0.0);
      if (!handClearBy(m, d, 0.0)) break;  // a sweep must start outside the object
      if (start.empty()) start = sweepStart(m, d, sweep, m.options.contact_tolerance);
      const bool fresh = sweepFree(m, d, sweep, m.options.contact_tolerance);
      sweep.start = start;
      EXPECT_EQ(sweepFree(m, d, sweep, m.options.contact_tolerance), fresh) << "pose " << k << ", direction " << j;
      (fresh ? free : blocked) += 1;
    }
  }
  EXPECT_GT(free, 50);
  EXPECT_GT(blocked, 30);
}

}  // namespace

TEST(Motion, SweepsFromOneKeptStartGiveTheVerdictsOfSweepsFromScratch) {
  keptStartsAgainstFreshOnes(makeCylinder(0.035, 0.12, 32));
  keptStartsAgainstFreshOnes(thinPlates());  // where a step one bound too long jumps a plate
}

TEST(Motion, KeptStartsDecideAsFreshOnesWhereABoundTooFarJumpsAPlate) {
  // the open slide hand's right tip (r 1 cm at x = 0.05, z = 0.1) 0.5-3.5 cm short of a 1 mm plate
  // across +y (x 2-8 cm, z 8.5-11.5 cm), clearance 4 cm: the first sweep leaves away from the
  // plate (-y), then toward it (+y, blocked) and aslant. Kept start bounds found anywhere but at
  // the start (e.g. 10 cm away, where they are the whole clearance) carry the tip over the plate
  const std::string hand = test::writeSlideHand(test::scratchDir("kept_start"), "slide");
  int blocked = 0;
  for (int i = 0; i < 16; ++i) {
    const double gap = 0.005 + 0.002 * i;
    const auto s = slideHandBeforeAPlate(hand, 0.01 + gap + 0.0005, 0.1);
    const PlannerModel& m = *s->model;
    PlannerData& d = *s->data;
    std::vector<double> start;
    for (const Vec3& dir : {Vec3(-Vec3::UnitY()), Vec3(Vec3::UnitY()), Vec3(0.3, 1, 0).normalized(), Vec3(-0.3, 1, 0.2).normalized()}) {
      HandSweep sweep = rigidSweep(m, d, VecX::Zero(2), Pose::Identity(), dir, 0.2);
      if (start.empty()) start = sweepStart(m, d, sweep, m.options.contact_tolerance);
      const bool fresh = sweepFree(m, d, sweep, m.options.contact_tolerance);
      sweep.start = start;
      EXPECT_EQ(sweepFree(m, d, sweep, m.options.contact_tolerance), fresh) << "gap " << gap << ", direction " << dir.transpose();
      blocked += !fresh;
    }
  }
  EXPECT_GE(blocked, 16) << "the sweeps toward the plate must be blocked";
}
