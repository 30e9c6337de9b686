#include <gtest/gtest.h>

#include "graspgen/grasp/ranking.hpp"

using namespace graspgen;

namespace {

// a grasp whose contacts have the given curvature scores (plus a resting finger)
Grasp grasp(std::vector<double> scores, std::uint64_t frame, double eps = 0.1) {
  Grasp g;
  g.frame_index = frame;
  g.epsilon = eps;
  g.contact_count = int(scores.size());
  for (double s : scores) {
    FingerContact c;
    c.in_contact = true;
    c.status = "contact";
    c.curvature_score = s;
    c.p_O = Vec3(s, frame, 0);
    g.fingers.push_back(c);
  }
  FingerContact rest;
  rest.status = "rest";
  g.fingers.push_back(rest);
  return g;
}

}  // namespace

TEST(Ranking, SameContactCountComparesTheWorstContact) {
  // 3 vs 3: the smallest scores 0.4 and 0.5 decide, whatever the others are
  EXPECT_EQ(compareCurvature(grasp({0.9, 0.4, 0.9}, 0), grasp({0.5, 0.6, 0.6}, 1)), -1);
  EXPECT_EQ(compareCurvature(grasp({0.5, 0.6, 0.6}, 1), grasp({0.9, 0.4, 0.9}, 0)), 1);
}

TEST(Ranking, DifferentCountsUseThePapersShiftedScore) {
  // n1 = 3, n2 = 4: compare g1's smallest (0.5) with g2's (4 - 3 + 1) = 2nd smallest (0.6): g2 wins
  const Grasp g1 = grasp({0.5, 0.8, 0.9}, 0), g2 = grasp({0.1, 0.6, 0.7, 0.9}, 1);
  EXPECT_EQ(compareCurvature(g1, g2), -1);
  EXPECT_EQ(compareCurvature(g2, g1), 1);
  // with g2's 2nd smallest 0.45 < 0.5, g1 wins even though g2 has more contacts
  const Grasp g3 = grasp({0.1, 0.45, 0.7, 0.9}, 2);
  EXPECT_EQ(compareCurvature(g1, g3), 1);
  // n1 = 3, n2 = 5: the 3rd smallest of g2
  EXPECT_EQ(compareCurvature(g1, grasp({0.0, 0.0, 0.51, 0.9, 0.9}, 3)), -1);
  EXPECT_EQ(compareCurvature(g1, grasp({0.0, 0.0, 0.49, 0.9, 0.9}, 3)), 1);
}

TEST(Ranking, TiesBreakByEpsilonThenContactsThenFrame) {
  EXPECT_TRUE(rankedBefore(grasp({0.5, 0.5, 0.5}, 9, 0.2), grasp({0.5, 0.5, 0.5}, 1, 0.1)));
  EXPECT_TRUE(rankedBefore(grasp({0.5, 0.5, 0.5}, 1, 0.1), grasp({0.5, 0.5, 0.5}, 2, 0.1)));
  EXPECT_FALSE(rankedBefore(grasp({0.5, 0.5, 0.5}, 2, 0.1), grasp({0.5, 0.5, 0.5}, 1, 0.1)));
}

TEST(Ranking, SortIsBestFirstAndIndependentOfInputOrderForSameCounts) {
  std::vector<Grasp> a = {grasp({0.3, 0.9, 0.9}, 0), grasp({0.8, 0.9, 0.9}, 1), grasp({0.5, 0.9, 0.9}, 2),
                          grasp({0.5, 0.9, 0.9}, 3), grasp({0.1, 0.9, 0.9}, 4)};
  std::vector<Grasp> b(a.rbegin(), a.rend());
  rankGrasps(a);
  rankGrasps(b);
  const std::vector<std::uint64_t> expected = {1, 2, 3, 0, 4};
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].frame_index, expected[i]);
    EXPECT_EQ(b[i].frame_index, expected[i]);
    EXPECT_EQ(a[i].rank, int(i + 1));
  }
}

TEST(Ranking, DuplicatesWithinToleranceAreDropped) {
  std::vector<Grasp> g = {grasp({0.5, 0.6, 0.7}, 0), grasp({0.5, 0.6, 0.7}, 1), grasp({0.5, 0.6, 0.7001}, 2)};
  // contact positions encode (score, frame, 0): frames 0 and 1 differ by 1 m in y -> not duplicates
  g[1].fingers = g[0].fingers;
  g[2].fingers = g[0].fingers;
  g[2].fingers[2].p_O.x() += 0.004;
  rankGrasps(g);
  removeDuplicateGrasps(g, 0.005);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].rank, 1);
}
