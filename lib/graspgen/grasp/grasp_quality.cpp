#include "graspgen/grasp/grasp_quality.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "graspgen/core/error.hpp"
#include "graspgen/grasp/force_closure.hpp"

namespace graspgen {
namespace {

// qhull's message sink: a process-wide /dev/null stream (stdio locks it per write, so threads may
// share it); qhull must never write on the user's stderr
FILE* qhullSink() {
  static FILE* sink = std::fopen("/dev/null", "w");
  ensure(sink != nullptr, "cannot open /dev/null for qhull messages");
  return sink;
}

// min over facets of -offset (origin distance, positive inside) from one qhull run; false when
// qhull fails (flat or degenerate input)
bool hullMinOffset(const MatX& W, const char* options, double& min_dist) {
  const int d = static_cast<int>(W.rows());
  const int N = static_cast<int>(W.cols());
  // qhull wants row-major points: Eigen's column-major d x N matrix is exactly that
  std::vector<coordT> pts(W.data(), W.data() + W.size());
  std::vector<char> cmd(options, options + std::strlen(options) + 1);
  FILE* sink = qhullSink();
  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, sink);
  const int exitcode = qh_new_qhull(qh, d, N, pts.data(), False, cmd.data(), nullptr, sink);
  bool ok = exitcode == 0;
  min_dist = std::numeric_limits<double>::infinity();
  if (ok) {
    facetT* facet;
    FORALLfacets {
      // facet plane: normal . x + offset = 0 with an outward unit normal, so the origin lies at
      // signed distance offset (negative inside)
      min_dist = std::min(min_dist, -facet->offset);
    }
    if (!std::isfinite(min_dist)) ok = false;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return ok;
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
  q.hull_ok = hullMinOffset(W, "qhull Q0", min_dist) || hullMinOffset(W, "qhull", min_dist);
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
