#pragma once
// Grasp ranking (paper 3.6.3): a comparison function on contact curvature scores that compares
// grasps with different numbers of contacts, instead of a weighted score.
#include <vector>

#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

// the paper's comparison: with n1 <= n2 contacts, compare the smallest curvature score of g1 with
// the (n2 - n1 + 1)-th smallest of g2; the bigger is better. Returns +1 if a is better, -1 if b
// is better, 0 if the comparison cannot tell them apart.
int compareCurvature(const Grasp& a, const Grasp& b);

// a better than b: compareCurvature first; ties broken by larger epsilon, then more contacts, then
// smaller frame index (so the order never depends on threads or input order)
bool rankedBefore(const Grasp& a, const Grasp& b);

// sorts best first and sets rank = 1..n. A merge sort is used on purpose: the paper's comparison
// across different contact counts need not be transitive, which std::sort does not allow; the merge
// sort is well defined for any comparison and deterministic for a given input order.
void rankGrasps(std::vector<Grasp>& grasps);

// drops every grasp whose palm pose is within tol (metres, palm origins) AND angle (radians,
// palm orientations) of a better grasp that is kept (list must be ranked; a greedy cover in rank
// order, grasp_diversity.hpp); keeps the order and re-numbers ranks
void removeDuplicateGrasps(std::vector<Grasp>& grasps, double tol, double angle);

}  // namespace graspgen
