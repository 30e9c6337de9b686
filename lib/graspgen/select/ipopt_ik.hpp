#pragma once
// IK for redundant chains (7-DOF arms) with Ipopt: the flange pose as six equality constraints,
// the joint limits as bounds, and the redundancy spent on a secondary objective, the distance
// from the joint limits:
//   minimise  sum_i ((q_i - mid_i) / half_i)^8     (mid, half: centre and half-range of joint i)
// (Liegeois' joint-limit criterion with a high power, so that the joint nearest its limit
// dominates: the quadratic one trades a tighter worst joint for a better mean; unbounded joints
// do not enter it). Started from a solution
// of the damped-least-squares solver (numeric_ik.hpp, the fast first try), so Ipopt begins
// feasible and moves along the self-motion manifold; the result is polished back to the DLS
// tolerance and kept only when it is a solution with a larger limit margin.
// Ipopt 3.11 with MUMPS is not thread-safe: every solve of the process holds one mutex.
#include <memory>

#include "graspgen/core/rng.hpp"
#include "graspgen/select/arm_model.hpp"
#include "graspgen/select/numeric_ik.hpp"

namespace graspgen {

struct IpoptIkRequest {
  int max_iterations = 60;        // Ipopt iterations
  double tolerance = 1e-8;        // Ipopt's optimality tolerance
  double constraint_tolerance = 1e-9;  // pose constraints (m, and rad-ish for the rotation rows)
};

struct IpoptIkResult {
  bool improved = false;   // the refined solution replaced the start
  int iterations = 0;      // Ipopt iterations of the solve
  int status = 0;          // Ipopt ApplicationReturnStatus
};

// per-thread solver state (the Ipopt application, the problem, scratch)
struct IpoptIkData {
  struct Impl;
  std::shared_ptr<Impl> impl;
};

IpoptIkData makeIpoptIkData(const ArmModel& model, const IpoptIkRequest& request = {});

// normalised joint-limit margin of q: min over bounded joints of min(q - lo, hi - q) / half-range,
// in [0, 1] (1: every joint at its centre); 1 when no joint is bounded
double jointLimitMargin(const ArmModel& model, const VecX& q);
// the secondary objective above (0 at the centre of every range)
double jointLimitCost(const ArmModel& model, const VecX& q);

// refines q (a solution of X_BF within the limits, e.g. from numericIk) in place: on return q is
// a solution within the limits whose jointLimitCost is at most the start's; polish: the DLS
// request used to bring Ipopt's point back to its tolerance
IpoptIkResult refineIk(const ArmModel& model, IpoptIkData& data, NumericIkData& dls, const Pose& X_BF,
                       const NumericIkRequest& polish, Rng& rng, VecX& q);

}  // namespace graspgen
