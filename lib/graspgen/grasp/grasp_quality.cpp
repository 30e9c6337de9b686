#include "graspgen/grasp/grasp_quality.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacet.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>

#include "graspgen/core/error.hpp"
#include "graspgen/grasp/force_closure.hpp"

namespace graspgen {
namespace {

// min over facets of -offset (origin distance, positive inside) from one qhull run; false when
// qhull fails (flat or degenerate input). One Qhull object per call (reentrant qhull_r inside);
// its messages go to a local string stream, never to the user's terminal. The C++ interface is
// used rather than qhT: Debian's libqhullcpp.so overrides qh_fprintf for the whole process and
// exits on any message from a plain qhT once it is loaded.
bool hullMinOffset(const MatX& W, const char* options, double& min_dist) {
  const int d = static_cast<int>(W.rows());
  const int N = static_cast<int>(W.cols());
  min_dist = std::numeric_limits<double>::infinity();
  std::ostringstream sink;
  try {
    orgQhull::Qhull qh;
    qh.setErrorStream(&sink);
    qh.setOutputStream(&sink);
    // qhull reads points row-major: Eigen's column-major d x N matrix is exactly that
    qh.runQhull("", d, N, W.data(), options);
    for (const orgQhull::QhullFacet& f : qh.facetList()) {
      // facet plane: normal . x + offset = 0 with an outward unit normal, so the origin lies at
      // signed distance offset (negative inside)
      min_dist = std::min(min_dist, -f.hyperplane().offset());
    }
  } catch (const orgQhull::QhullError&) {
    return false;
  }
  return std::isfinite(min_dist);
}

GraspQuality hullQuality(const MatX& W) {
  GraspQuality q;
  if (!W.allFinite())
    throw Error("", "ferrariCannyL1", "expected finite wrenches, got NaN or infinity",
                "check the contact points and normals");
  const int d = static_cast<int>(W.rows());
  if (d < 2 || W.cols() < d + 1) return q;  // qhull needs d + 1 points in d >= 2 dimensions
  double min_dist = 0;
  // unmerged hull first (Q0: 3-4x faster in 6-D, equal offsets to 1e-15 on random grasps);
  // when it hits a precision error (symmetric, coplanar input) the default merged hull (Qx)
  q.hull_ok = hullMinOffset(W, "Q0", min_dist) || hullMinOffset(W, "", min_dist);
  if (!q.hull_ok) return q;
  const double scale = W.colwise().norm().maxCoeff();
  if (min_dist > kHullClosureTolerance * scale) {
    q.force_closure = true;
    q.epsilon = min_dist;
  }
  return q;
}

}  // namespace

GraspQuality ferrariCannyL1(const MatX& W) { return hullQuality(W); }

GraspQuality ferrariCannyL1(const std::vector<Vec6>& wrenches) {
  return ferrariCannyL1(wrenchMatrix(wrenches));
}

GraspQuality evaluateGrasp(const std::vector<ContactPoint>& contacts, const WrenchOptions& options) {
  const MatX W = wrenchMatrix(contactWrenches(contacts, options));
  const ForceClosureResult lp = forceClosureLP(W);
  GraspQuality q;
  q.rank = lp.rank;
  q.lp_value = lp.lp_value;
  q.force_closure = lp.force_closure;
  if (!lp.force_closure) return q;
  const GraspQuality h = hullQuality(W);
  q.hull_ok = h.hull_ok;
  q.epsilon = h.force_closure ? h.epsilon : 0.0;
  return q;
}

}  // namespace graspgen
