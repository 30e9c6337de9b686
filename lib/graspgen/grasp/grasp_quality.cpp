#include "graspgen/grasp/grasp_quality.hpp"

#include <algorithm>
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

// the facet plane nearest the origin from one qhull run: min over facets of -offset (origin
// distance, positive inside) and that facet's outward unit normal; false when qhull fails (flat or
// degenerate input). One Qhull object per call (reentrant qhull_r inside); its messages go to a
// local string stream, never to the user's terminal. The C++ interface is used rather than qhT:
// Debian's libqhullcpp.so overrides qh_fprintf for the whole process and exits on any message
// from a plain qhT once it is loaded.
bool nearestFacet(const MatX& W, const char* options, double& min_dist, VecX& normal) {
  const int d = static_cast<int>(W.rows());
  const int N = static_cast<int>(W.cols());
  min_dist = std::numeric_limits<double>::infinity();
  normal = VecX::Zero(d);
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
      const orgQhull::QhullHyperplane h = f.hyperplane();
      if (-h.offset() < min_dist) {
        min_dist = -h.offset();
        normal = Eigen::Map<const VecX>(h.coordinates(), d);
      }
    }
  } catch (const orgQhull::QhullError&) {
    return false;
  }
  return std::isfinite(min_dist);
}

// unmerged hull first (Q0: 3-4x faster in 6-D, equal offsets to 1e-15 on random grasps); when it
// hits a precision error (symmetric, coplanar input) the default merged hull (Qx)
bool nearestFacet(const MatX& W, double& min_dist, VecX& normal) {
  return nearestFacet(W, "Q0", min_dist, normal) || nearestFacet(W, "", min_dist, normal);
}

void checkFinite(const MatX& W) {
  if (!W.allFinite())
    throw Error("", "ferrariCannyL1", "expected finite wrenches, got NaN or infinity",
                "check the contact points and normals");
}

// force closure and epsilon from the origin's distance to the nearest facet plane
GraspQuality fromNearestFacet(const MatX& W, double min_dist) {
  GraspQuality q;
  q.hull_ok = true;
  const double scale = W.colwise().norm().maxCoeff();
  if (min_dist > kHullClosureTolerance * scale) {
    q.force_closure = true;
    q.epsilon = min_dist;
  }
  return q;
}

GraspQuality hullQuality(const MatX& W) {
  checkFinite(W);
  const int d = static_cast<int>(W.rows());
  if (d < 2 || W.cols() < d + 1) return {};  // qhull needs d + 1 points in d >= 2 dimensions
  double min_dist = 0;
  VecX normal;
  if (!nearestFacet(W, min_dist, normal)) return {};
  return fromNearestFacet(W, min_dist);
}

}  // namespace

GraspQuality ferrariCannyL1Grown(const MatX& W, std::vector<Eigen::Index> subset, double stop_below) {
  checkFinite(W);
  const Eigen::Index d = W.rows(), N = W.cols();
  if (d < 2 || N < d + 1) return {};
  std::vector<bool> in(std::size_t(N), false);
  for (Eigen::Index k : subset) {
    ensure(k >= 0 && k < N, "ferrariCannyL1Grown: subset column out of range");
    in[std::size_t(k)] = true;
  }
  std::sort(subset.begin(), subset.end());
  subset.erase(std::unique(subset.begin(), subset.end()), subset.end());
  // a column this far beyond the nearest plane (relative to the largest wrench) is not added:
  // the epsilon returned is then within that of the whole hull's (qhull's own rounding is ~1e-15)
  const double tolerance = 1e-12 * W.colwise().norm().maxCoeff();
  MatX S;
  VecX normal;
  while (true) {
    double min_dist = 0;
    bool ok = Eigen::Index(subset.size()) >= d + 1;
    if (ok) {
      S.resize(d, Eigen::Index(subset.size()));
      for (std::size_t i = 0; i < subset.size(); ++i) S.col(Eigen::Index(i)) = W.col(subset[i]);
      ok = nearestFacet(S, min_dist, normal);
    }
    // a flat subset (or one qhull cannot build): the whole hull decides
    if (!ok) return Eigen::Index(subset.size()) == N ? GraspQuality{} : hullQuality(W);
    // conv(subset) lies inside conv(W): min_dist is a lower bound of W's value; the support of W
    // along the facet's normal is an upper bound (the ball cannot reach past W's extent that way)
    double support = -std::numeric_limits<double>::infinity();
    std::size_t beyond = 0;
    for (Eigen::Index k = 0; k < N; ++k) {
      const double h = normal.dot(W.col(k));
      support = std::max(support, h);
      if (!in[std::size_t(k)] && h > min_dist + tolerance) {
        in[std::size_t(k)] = true;
        subset.push_back(k);
        ++beyond;
      }
    }
    if (beyond == 0) return fromNearestFacet(W, min_dist);  // the plane supports all of W: exact
    if (stop_below > 0 && support < stop_below) {
      GraspQuality q;  // certainly below stop_below: the bound, not the value
      q.hull_ok = true;
      q.upper_bound = true;
      q.epsilon = std::max(0.0, support);
      return q;
    }
    std::sort(subset.begin(), subset.end());
  }
}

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
