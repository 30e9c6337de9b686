#include "graspgen/select/ipopt_ik.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cmath>
#include <mutex>

#include "graspgen/core/error.hpp"

namespace graspgen {
namespace {

// Ipopt 3.11's MUMPS interface keeps global state: one solve at a time in the process
std::mutex& ipoptMutex() {
  static std::mutex m;
  return m;
}

// the objective sums u_i^kPower, u_i = ((q_i - mid_i) / half_i)^2: a smooth stand-in for the
// largest u_i (the joint nearest its limit); 4 (8th powers) gave the widest smallest margin on
// the Panda (bench_panda_ik, 300 poses: min-joint margin 0.17 with 1, 0.21 with 2, 0.22 with 4)
constexpr double kPower = 4.0;

bool bounded(const ArmJoint& j) { return std::isfinite(j.lower) && std::isfinite(j.upper); }

// f(i, mid, half) for every joint with finite limits (centre and half width of its range)
template <class F>
void forBoundedJoints(const ArmModel& model, F&& f) {
  for (int i = 0; i < model.nq(); ++i) {
    const ArmJoint& j = model.joints[i];
    if (bounded(j)) f(i, 0.5 * (j.upper + j.lower), 0.5 * (j.upper - j.lower));
  }
}

// the NLP of one pose: variables q [nq], constraints g(q) = 0 [6]: position error (3) and the
// rotation error 1/2 sum_k r_k x t_k (r_k, t_k: columns of R(q) and of the target rotation),
// zero exactly when R(q) = R_target near the start; its Jacobian is exact:
// d(r_k x t_k)/dq_j = (w_j x r_k) x t_k with w_j the angular Jacobian column
class PoseNlp : public Ipopt::TNLP {
 public:
  explicit PoseNlp(const ArmModel& model) : model_(model), arm_(makeArmData(model)) {
    const int n = model.nq();
    mid_.setZero(n);
    weight_.setZero(n);
    forBoundedJoints(model, [&](int i, double mid, double half) {
      mid_[i] = mid;
      weight_[i] = 1.0 / (half * half);
    });
  }
  void setProblem(const Pose& target, const VecX& start) {
    target_ = target;
    start_ = start;
    solution_ = start;
    finished_ = false;
  }
  const VecX& solution() const { return solution_; }
  bool finished() const { return finished_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = model_.nq();
    m = 6;
    nnz_jac_g = 6 * n;
    nnz_h_lag = 0;  // limited-memory quasi-Newton Hessian
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (int i = 0; i < n; ++i) {
      const ArmJoint& j = model_.joints[i];
      x_l[i] = std::isfinite(j.lower) ? j.lower : -2e19;  // Ipopt's "no bound"
      x_u[i] = std::isfinite(j.upper) ? j.upper : 2e19;
    }
    for (int k = 0; k < m; ++k) g_l[k] = g_u[k] = 0.0;
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (int i = 0; i < n; ++i) x[i] = start_[i];
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0.0;
    for (int i = 0; i < n; ++i) f += std::pow(weight_[i] * (x[i] - mid_[i]) * (x[i] - mid_[i]), kPower);
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    for (int i = 0; i < n; ++i) {
      const double u = weight_[i] * (x[i] - mid_[i]) * (x[i] - mid_[i]);
      g[i] = u > 0 ? kPower * std::pow(u, kPower - 1) * 2.0 * weight_[i] * (x[i] - mid_[i]) : 0.0;
    }
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    fk(n, x);
    const Pose& X = flangePose(arm_);
    const Vec3 dp = X.translation() - target_.translation();
    Vec3 er = Vec3::Zero();
    for (int k = 0; k < 3; ++k) er += 0.5 * Vec3(X.linear().col(k)).cross(Vec3(target_.linear().col(k)));
    for (int k = 0; k < 3; ++k) g[k] = dp[k], g[3 + k] = er[k];
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (!values) {  // dense structure, row major
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < n; ++c) iRow[r * n + c] = r, jCol[r * n + c] = c;
      return true;
    }
    fk(n, x);
    flangeJacobian(model_, arm_);
    const Pose& X = flangePose(arm_);
    for (int c = 0; c < n; ++c) {
      const Vec3 w = arm_.J.block<3, 1>(3, c);
      Vec3 d = Vec3::Zero();
      for (int k = 0; k < 3; ++k) d += 0.5 * w.cross(Vec3(X.linear().col(k))).cross(Vec3(target_.linear().col(k)));
      for (int r = 0; r < 3; ++r) values[r * n + c] = arm_.J(r, c), values[(3 + r) * n + c] = d[r];
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    for (int i = 0; i < n; ++i) solution_[i] = x[i];
    finished_ = true;
  }

 private:
  void fk(int n, const Ipopt::Number* x) {
    q_.resize(n);
    for (int i = 0; i < n; ++i) q_[i] = x[i];
    forwardKinematics(model_, arm_, q_);
  }
  const ArmModel& model_;
  ArmData arm_;
  Pose target_ = Pose::Identity();
  VecX start_, solution_, q_, mid_, weight_;
  bool finished_ = false;
};

}  // namespace

struct IpoptIkData::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<PoseNlp> nlp;
  NumericIkResult polished;
  bool used = false;  // after the first solve, ReOptimizeTNLP reuses Ipopt's set-up (same sizes)
};

IpoptIkData makeIpoptIkData(const ArmModel& model, const IpoptIkRequest& request) {
  IpoptIkData d;
  d.impl = std::make_shared<IpoptIkData::Impl>();
  std::lock_guard<std::mutex> lock(ipoptMutex());
  d.impl->app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *d.impl->app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetIntegerValue("max_iter", request.max_iterations);
  o.SetNumericValue("tol", request.tolerance);
  o.SetNumericValue("constr_viol_tol", request.constraint_tolerance);
  o.SetStringValue("honor_original_bounds", "yes");
  // the start is a solution: keep it nearly where it is (no large push off a limit)
  o.SetNumericValue("bound_push", 1e-6);
  o.SetNumericValue("bound_frac", 1e-6);
  // "" reads no ipopt.opt from the working directory: results must not depend on it
  if (d.impl->app->Initialize("") != Ipopt::Solve_Succeeded) throw Error("Ipopt", "", "could not initialise Ipopt", "check the Ipopt installation");
  d.impl->nlp = new PoseNlp(model);
  return d;
}

double jointLimitMargin(const ArmModel& model, const VecX& q) {
  double m = 1.0;
  forBoundedJoints(model, [&](int i, double, double half) {
    m = std::min(m, std::min(q[i] - model.joints[i].lower, model.joints[i].upper - q[i]) / half);
  });
  return m;
}

double jointLimitCost(const ArmModel& model, const VecX& q) {
  double f = 0.0;
  forBoundedJoints(model, [&](int i, double mid, double half) {
    f += std::pow((q[i] - mid) * (q[i] - mid) / (half * half), kPower);
  });
  return f;
}

IpoptIkResult refineIk(const ArmModel& model, IpoptIkData& data, NumericIkData& dls, const Pose& X_BF,
                       const NumericIkRequest& polish, Rng& rng, VecX& q) {
  IpoptIkResult result;
  IpoptIkData::Impl& I = *data.impl;
  I.nlp->setProblem(X_BF, q);
  {
    std::lock_guard<std::mutex> lock(ipoptMutex());
    const Ipopt::SmartPtr<Ipopt::TNLP> nlp(GetRawPtr(I.nlp));
    const Ipopt::ApplicationReturnStatus status = I.used ? I.app->ReOptimizeTNLP(nlp) : I.app->OptimizeTNLP(nlp);
    I.used = true;
    result.status = int(status);
    if (Ipopt::IsValid(I.app->Statistics())) result.iterations = I.app->Statistics()->IterationCount();
  }
  if (!I.nlp->finished()) return result;
  // back to the DLS tolerance from Ipopt's point (a few Newton steps: the margin barely moves)
  NumericIkRequest one = polish;
  one.max_starts = 1;
  numericIk(model, dls, X_BF, I.nlp->solution(), rng, one, I.polished);
  if (!I.polished.success || !model.withinLimits(I.polished.q)) return result;
  if (jointLimitCost(model, I.polished.q) >= jointLimitCost(model, q)) return result;
  q = I.polished.q;
  result.improved = true;
  return result;
}

}  // namespace graspgen
