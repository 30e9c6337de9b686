#include "graspgen/select/numeric_ik.hpp"

#include <cmath>

#include "graspgen/kinematics/damped_least_squares.hpp"

namespace graspgen {
namespace {

// pose error target - current: translation, then rotation vector of R_target R^T (base frame)
void poseError(const Pose& X_target, const Pose& X, Vec6& e) {
  e.head<3>() = X_target.translation() - X.translation();
  const Eigen::AngleAxisd aa(X_target.linear() * X.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
}

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

void clampToLimits(const ArmModel& model, VecX& q) {
  for (int i = 0; i < model.nq(); ++i) q[i] = std::min(model.joints[i].upper, std::max(model.joints[i].lower, q[i]));
}

// a random in-limit configuration; unbounded joints draw from [-pi, pi]
void randomConfiguration(const ArmModel& model, Rng& rng, VecX& q) {
  for (int i = 0; i < model.nq(); ++i) {
    const ArmJoint& j = model.joints[i];
    const double lo = finiteOr(j.lower, -M_PI), hi = finiteOr(j.upper, M_PI);
    q[i] = rng.uniform(lo, hi);
  }
}

// the flange-pose problem of dampedLeastSquares: dq = J^T (J J^T + lambda (1 + |e|^2) I)^-1 e,
// the damping scaled by the error so that far starts take short steps; steps clamped to the limits
struct PoseProblem {
  const ArmModel& model;
  NumericIkData& data;
  const Pose& X_BF;
  const NumericIkRequest& request;
  NumericIkResult& result;
  double err;
  // within tolerance at data.q: the result is filled
  bool converged() {
    const double ep = data.e.head<3>().norm(), er = data.e.tail<3>().norm();
    if (ep > request.position_tolerance || er > request.rotation_tolerance) return false;
    result.success = true;
    result.q = data.q;
    result.position_error = ep;
    result.rotation_error = er;
    return true;
  }
  void linearise() {
    ++result.iterations;
    flangeJacobian(model, data.arm);
  }
  bool tryStep(double lambda) {
    const MatX& J = data.arm.J;
    data.A.noalias() = J * J.transpose();
    data.A.diagonal().array() += lambda * (1.0 + err);
    data.dq.noalias() = J.transpose() * data.A.ldlt().solve(data.e);
    data.q_try = data.q + data.dq;
    clampToLimits(model, data.q_try);
    forwardKinematics(model, data.arm, data.q_try);
    poseError(X_BF, flangePose(data.arm), data.e_try);
    const double err_try = data.e_try.squaredNorm();
    if (!(err_try < err)) return false;
    data.q.swap(data.q_try);
    data.e = data.e_try;
    err = err_try;
    return true;
  }
  void stalled() {}  // a local minimum or the limits: the caller restarts
};

}  // namespace

NumericIkData makeNumericIkData(const ArmModel& model) {
  NumericIkData d;
  d.arm = makeArmData(model);
  d.q.setZero(model.nq());
  d.q_try.setZero(model.nq());
  d.dq.setZero(model.nq());
  return d;
}

void numericIk(const ArmModel& model, NumericIkData& data, const Pose& X_BF, const VecX& seed,
               Rng& rng, const NumericIkRequest& request, NumericIkResult& result) {
  result = NumericIkResult{};
  double best = std::numeric_limits<double>::infinity();
  for (int start = 0; start < request.max_starts; ++start) {
    ++result.starts;
    if (start == 0) {
      data.q = seed;
      clampToLimits(model, data.q);
    } else {
      randomConfiguration(model, rng, data.q);
    }
    forwardKinematics(model, data.arm, data.q);
    poseError(X_BF, flangePose(data.arm), data.e);
    PoseProblem p{model, data, X_BF, request, result, data.e.squaredNorm()};
    DampingSchedule schedule;  // the defaults: shrink 0.1, floor 1e-12, grow 10, 8 attempts
    schedule.initial = request.initial_damping;
    if (dampedLeastSquares(p, schedule, request.max_iterations) == DlsStop::Converged) return;
    const double err = p.err;
    if (p.converged()) return;  // on the last iteration
    const double ep = data.e.head<3>().norm(), er = data.e.tail<3>().norm();
    if (err < best) {
      best = err;
      result.position_error = ep;
      result.rotation_error = er;
    }
  }
}

}  // namespace graspgen
