// The robust-ranking measures on a box whose answers are known:
//   - four contacts at the centres of the four side faces (two opposed pairs, mu 0.5): sliding any
//     of them 3 mm keeps both pairs opposed, so every perturbation stays force closure;
//   - the 16-edge cone contains the 8-edge cone (every 8-edge direction is one of the 16), so the
//     fine epsilon is never below the 8-edge one;
//   - the same numbers for any thread count; the robust order puts the good grasp first.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "graspgen/grasp/force_closure.hpp"
#include "graspgen/grasp/grasp_quality.hpp"
#include "graspgen/grasp/robust_quality.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;

namespace {

Grasp graspOn(const std::vector<std::pair<Vec3, Vec3>>& contacts, std::uint64_t frame) {
  Grasp g;
  g.frame_index = frame;
  for (const auto& [p, n] : contacts) g.fingers.push_back({"f", true, ContactStatus::Contact, p, n, 0, 1.0, ""});
  g.contact_count = int(contacts.size());
  return g;
}

}  // namespace

TEST(RobustQuality, OpposedPairsOnABoxAreRobust) {
  const auto box = buildObjectModel(makeBox(Vec3(0.06, 0.06, 0.10)), "box", ObjectModelOptions{});
  Grasp good = graspOn({{Vec3(0.03, 0, 0), Vec3(1, 0, 0)}, {Vec3(-0.03, 0, 0), Vec3(-1, 0, 0)},
                        {Vec3(0, 0.03, 0), Vec3(0, 1, 0)}, {Vec3(0, -0.03, 0), Vec3(0, -1, 0)}}, 1);
  // three contacts crowded on one side plus one opposite, off-centre: closure at best marginal
  Grasp weak = graspOn({{Vec3(0.03, 0.0, 0.045), Vec3(1, 0, 0)}, {Vec3(-0.03, 0.0, -0.045), Vec3(-1, 0, 0)},
                        {Vec3(0.0, 0.03, 0.045), Vec3(0, 1, 0)}}, 2);
  std::vector<Grasp> grasps = {weak, good};
  RobustOptions o;
  o.friction = 0.5;
  computeRobustQuality(*box, grasps, o);
  EXPECT_EQ(grasps[1].holding.robustness, 1.0);
  EXPECT_LT(grasps[0].holding.robustness, 1.0);
  // the 8-edge epsilon of the good grasp, as the planner computes it
  std::vector<ContactPoint> cps;
  for (const auto& f : good.fingers) cps.push_back({f.p_O, f.n_O});
  WrenchOptions wo;
  wo.mu = 0.5;
  wo.torque_origin = box->bounds.centre();
  double lambda = 0;
  for (const Vec3& v : box->mesh.vertices) lambda = std::max(lambda, (v - wo.torque_origin).norm());
  wo.lambda = lambda;
  const double eps8 = evaluateGrasp(cps, wo).epsilon;
  ASSERT_GT(eps8, 0.0) << "precondition: the good grasp is force closure";
  EXPECT_GE(grasps[1].holding.epsilon_fine, eps8 - 1e-12);
  // any thread count, same numbers
  std::vector<Grasp> again = {weak, good};
  o.threads = 2;
  computeRobustQuality(*box, again, o);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(again[i].holding.robustness, grasps[i].holding.robustness);
    EXPECT_EQ(again[i].holding.epsilon_fine, grasps[i].holding.epsilon_fine);
  }
  rankGraspsRobust(grasps);
  EXPECT_EQ(grasps[0].frame_index, 1u);
  EXPECT_EQ(grasps[0].rank, 1);
  // the floor drops what is below it
  EXPECT_EQ(removeBelowEpsilon(grasps, grasps[0].holding.epsilon_fine), grasps[1].holding.epsilon_fine < grasps[0].holding.epsilon_fine ? 1u : 0u);
}

// min_epsilon > 0 skips the fine hull of grasps whose circumscribed 8-edge bound is below it:
// random 3- and 4-contact grasps on the box, with and without the floor. Grasps at or above the
// floor get the very same measures; those below get a bound that is below the floor and not below
// their true fine epsilon, so removeBelowEpsilon drops exactly the same grasps.
TEST(RobustQuality, EpsilonBoundSkipsOnlyGraspsBelowTheFloor) {
  const auto box = buildObjectModel(makeBox(Vec3(0.06, 0.06, 0.10)), "box", ObjectModelOptions{});
  const Vec3 half(0.03, 0.03, 0.05);
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Grasp> exact;
  for (int i = 0; i < 60; ++i) {
    std::vector<std::pair<Vec3, Vec3>> cs;
    for (int c = 0; c < 3 + i % 2; ++c) {
      const int axis = int(gen() % 3);
      const double side = gen() % 2 ? 1.0 : -1.0;
      Vec3 p(u(gen) * half.x(), u(gen) * half.y(), u(gen) * half.z());
      p[axis] = side * half[axis];
      cs.push_back({p, side * Vec3::Unit(axis)});
    }
    exact.push_back(graspOn(cs, std::uint64_t(i)));
  }
  std::vector<Grasp> floored = exact;
  RobustOptions o;
  computeRobustQuality(*box, exact, o);
  std::vector<double> eps;
  for (const Grasp& g : exact)
    if (g.holding.epsilon_fine > 0) eps.push_back(g.holding.epsilon_fine);
  ASSERT_GE(eps.size(), 4u) << "precondition: some random grasps are force closure";
  std::sort(eps.begin(), eps.end());
  o.min_epsilon = eps[eps.size() / 2];  // the median of the force-closure ones
  computeRobustQuality(*box, floored, o);
  int below = 0, above = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    const auto &e = exact[i].holding, &f = floored[i].holding;
    EXPECT_TRUE(f.has_quality);
    if (e.epsilon_fine >= o.min_epsilon) {
      ++above;
      EXPECT_EQ(f.epsilon_fine, e.epsilon_fine) << i;
      EXPECT_EQ(f.robustness, e.robustness) << i;
    } else {
      ++below;
      EXPECT_LT(f.epsilon_fine, o.min_epsilon) << i;
      EXPECT_GE(f.epsilon_fine, e.epsilon_fine - 1e-12) << i;
    }
  }
  ASSERT_GT(below, 0);
  ASSERT_GT(above, 0);
  std::vector<Grasp> a = exact, b = floored;
  EXPECT_EQ(removeBelowEpsilon(a, o.min_epsilon), removeBelowEpsilon(b, o.min_epsilon));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].frame_index, b[i].frame_index);
}
