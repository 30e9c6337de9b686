#pragma once
// Exact force-closure test without a convex hull (Liu 1999), solved with GLPK (section 3.6.2).
// Force closure <=> the origin is strictly inside the convex hull of the primitive wrenches.
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/grasp/grasp_wrench.hpp"

namespace graspgen {

// outcome of the LP test; rank and lp_value explain a negative verdict
struct ForceClosureResult {
  bool force_closure = false;
  int rank = 0;          // numerical rank of the d x N wrench matrix (force closure needs d)
  double lp_value = 0;   // optimum of the LP (< 1 <=> closure); +inf if unbounded or not solved
  bool lp_solved = false;  // the LP was run and GLPK reported an optimum or unboundedness
};

// closure margin: lp_value must be below 1 - kLpClosureMargin (a relative noise guard)
inline constexpr double kLpClosureMargin = 1e-9;
// relative pivot threshold of the rank test
inline constexpr double kRankTolerance = 1e-10;

// numerical rank of W (columns are wrenches): pivots of a column-pivoted QR of W^T above
// kRankTolerance times the largest
int wrenchRank(const MatX& W);

// Liu 1999: rank(W) = d is checked first; with P the mean of the columns w_j, solve
//   maximise (-P)^T x  subject to  (w_j - P)^T x <= 1 for all j,  x free in R^d;
// force closure iff the LP is bounded with optimum < 1 (-P is then strictly inside the hull
// of the shifted wrenches, i.e. the origin strictly inside conv(w_j)). This is NOT the Bounab LP,
// which accepts two antipodal contacts. W is d x N for any d >= 1 (6 for spatial grasps).
// Thread-safe: GLPK keeps its environment in thread-local storage (Debian's build has TLS);
// each thread's environment is freed when the thread ends. Throws Error on non-finite input.
ForceClosureResult forceClosureLP(const MatX& W);
ForceClosureResult forceClosureLP(const std::vector<Vec6>& wrenches);

// the LP test on the contacts' friction-cone wrenches (the cheap filter; no hull, no epsilon)
ForceClosureResult forceClosure(const std::vector<ContactPoint>& contacts, const WrenchOptions& options);

}  // namespace graspgen
