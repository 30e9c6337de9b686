#include "graspgen/grasp/force_closure.hpp"

#include <glpk.h>

#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <string>

#include "graspgen/core/error.hpp"
#include "graspgen/grasp/grasp_wrench.hpp"

namespace graspgen {
namespace {

// one per thread that used GLPK: silences the terminal, frees the thread's GLPK environment at
// thread exit (GLPK allocates it lazily in thread-local storage and never frees it itself)
struct GlpkThreadEnv {
  GlpkThreadEnv() { glp_term_out(GLP_OFF); }
  ~GlpkThreadEnv() { glp_free_env(); }
};

// owns a glp_prob for exception safety
struct GlpkProblem {
  glp_prob* lp = glp_create_prob();
  ~GlpkProblem() { glp_delete_prob(lp); }
};

}  // namespace

int wrenchRank(const MatX& W) {
  if (W.size() == 0) return 0;
  // rank-revealing QR of the tall N x d matrix W^T: |R_ii| relative to the largest pivot
  Eigen::ColPivHouseholderQR<MatX> qr(W.transpose());
  qr.setThreshold(kRankTolerance);
  return static_cast<int>(qr.rank());
}

ForceClosureResult forceClosureLP(const MatX& W) {
  ForceClosureResult res;
  res.lp_value = std::numeric_limits<double>::infinity();
  if (!W.allFinite())
    throw Error("", "forceClosureLP", "expected finite wrenches, got NaN or infinity",
                "check the contact points and normals");
  const int d = static_cast<int>(W.rows());
  const int N = static_cast<int>(W.cols());
  if (d < 1 || N < 1) return res;
  res.rank = wrenchRank(W);
  if (res.rank < d) return res;  // the wrenches span a subspace: no closure (e.g. 2 contacts)

  thread_local GlpkThreadEnv env;  // constructed on this thread's first LP
  (void)env;
  const VecX P = W.rowwise().mean();
  GlpkProblem prob;
  glp_prob* lp = prob.lp;
  glp_set_obj_dir(lp, GLP_MAX);
  glp_add_cols(lp, d);
  for (int k = 0; k < d; ++k) {
    glp_set_col_bnds(lp, k + 1, GLP_FR, 0.0, 0.0);
    glp_set_obj_coef(lp, k + 1, -P[k]);
  }
  glp_add_rows(lp, N);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  ia.reserve(1 + d * N);
  ja.reserve(1 + d * N);
  ar.reserve(1 + d * N);
  const MatX A = W.colwise() - P;  // rows of the LP: (w_j - P)^T
  // centring leaves rounding noise (~1e-17) where a coefficient is exactly 0; such entries
  // wreck GLPK's geometric-mean scaling (seen: optimum 1/6 reported instead of 1), so they are
  // dropped: an error below 1e-13 relative, far inside kLpClosureMargin
  const double drop = 1e-13 * A.cwiseAbs().maxCoeff();
  for (int j = 0; j < N; ++j) {
    glp_set_row_bnds(lp, j + 1, GLP_UP, 0.0, 1.0);
    for (int k = 0; k < d; ++k) {
      const double a = A(k, j);
      if (std::abs(a) <= drop) continue;
      ia.push_back(j + 1);
      ja.push_back(k + 1);
      ar.push_back(a);
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());

  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;  // x = 0 is feasible: the standard basis is a primal feasible start
  glp_scale_prob(lp, GLP_SF_EQ);  // max-norm equilibration only: wrench rows are ~unit already
  int ret = glp_simplex(lp, &parm);
  if (ret != 0) {  // a singular or ill-conditioned basis: retry from an advanced basis
    glp_adv_basis(lp, 0);
    ret = glp_simplex(lp, &parm);
  }
  if (ret != 0) return res;
  const int status = glp_get_status(lp);
  if (status == GLP_UNBND) {
    res.lp_solved = true;
    return res;
  }
  if (status != GLP_OPT) return res;
  res.lp_solved = true;
  res.lp_value = glp_get_obj_val(lp);
  res.force_closure = res.lp_value < 1.0 - kLpClosureMargin;
  return res;
}

ForceClosureResult forceClosureLP(const std::vector<Vec6>& wrenches) {
  return forceClosureLP(wrenchMatrix(wrenches));
}

ForceClosureResult forceClosure(const std::vector<ContactPoint>& contacts, const WrenchOptions& options) {
  return forceClosureLP(wrenchMatrix(contactWrenches(contacts, options)));
}

}  // namespace graspgen
