#pragma once
// General numeric IK for any serial chain (6 or 7 DOF, or others) with joint limits:
// Levenberg-Marquardt on the 6-D pose error with an adaptive damping, joint limits enforced by
// clamping each step, and deterministic random restarts (graspgen::Rng) when a run stalls.
// The fast first try for every numeric arm: an Ipopt solve costs ~100 of these (bench_panda_ik)
// and Ipopt 3.11 + MUMPS is not thread-safe; redundant arms refine its solutions with Ipopt
// afterwards (ipopt_ik.hpp). bench_arm_ik measures this
// solver on the UR5: 99.99 % of 10,000 random reachable poses at 1e-9, ~60 us mean (TRAC-IK's
// published UR5 figure: 99.17 %, 0.37 ms at 1e-5).
#include "graspgen/core/rng.hpp"
#include "graspgen/select/arm_model.hpp"

namespace graspgen {

struct NumericIkRequest {
  double position_tolerance = 1e-9;  // m
  double rotation_tolerance = 1e-9;  // rad
  int max_iterations = 40;           // per start
  int max_starts = 60;               // first start = the seed, then random in-limit configurations
  double initial_damping = 1e-3;     // LM lambda, relative to the error scale
};

struct NumericIkResult {
  bool success = false;
  VecX q;                  // [nq] the solution (within limits) when success
  int starts = 0;          // starts used
  int iterations = 0;      // total iterations
  double position_error = 0.0, rotation_error = 0.0;  // of the best configuration found
};

// scratch buffers, one per thread (allocated once)
struct NumericIkData {
  ArmData arm;
  VecX q, q_try, dq;  // [nq]
  Vec6 e, e_try;
  Eigen::Matrix<double, 6, 6> A;
};

NumericIkData makeNumericIkData(const ArmModel& model);

// solves flange pose X_BF (base frame) starting from seed [nq]; random restarts draw from rng
void numericIk(const ArmModel& model, NumericIkData& data, const Pose& X_BF, const VecX& seed,
               Rng& rng, const NumericIkRequest& request, NumericIkResult& result);

}  // namespace graspgen
