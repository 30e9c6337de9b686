#pragma once
// Grasp quality: the Ferrari-Canny L1 measure (largest ball around the origin inside the convex
// hull of the primitive wrenches) next to the exact LP force-closure verdict.
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/grasp/grasp_wrench.hpp"

namespace graspgen {

// quality of one grasp
struct GraspQuality {
  bool force_closure = false;
  double epsilon = 0;      // Ferrari-Canny L1: distance from the origin to the nearest hull facet
  int rank = 0;            // rank of the wrench matrix (evaluateGrasp only)
  double lp_value = 0;     // Liu LP optimum, < 1 for closure (evaluateGrasp only)
  bool hull_ok = false;    // qhull built a full-dimensional hull
};

// epsilon below this (relative to the largest wrench norm) counts as "origin on the boundary"
inline constexpr double kHullClosureTolerance = 1e-10;

// qhull (reentrant: one orgQhull::Qhull per call, messages kept off the terminal) of the columns of W (d x N, d >= 2):
// epsilon = min over facets of the origin's distance to the facet plane if the origin is strictly
// inside, else 0 and force_closure = false. Flat or degenerate input (qhull error, e.g. two
// contacts, mu = 0) -> not force closure, never a crash. Throws Error on non-finite input.
GraspQuality ferrariCannyL1(const MatX& W);
GraspQuality ferrariCannyL1(const std::vector<Vec6>& wrenches);

// both tests on the contact wrenches: force_closure is the LP verdict (exact); epsilon is the
// hull measure when the LP finds closure (0 otherwise, and the hull is not built; if qhull still
// fails on a grasp the LP accepts, epsilon is 0 and hull_ok false).
// Thread-safe; called concurrently on different data.
GraspQuality evaluateGrasp(const std::vector<ContactPoint>& contacts, const WrenchOptions& options);

}  // namespace graspgen
