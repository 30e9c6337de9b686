#include "graspgen/grasp/force_closure.hpp"

#include <glpk.h>

#include <Eigen/QR>
#include <cmath>
#include <csetjmp>
#include <limits>
#include <string>

#include "graspgen/core/error.hpp"
#include "graspgen/statics/glpk_thread.hpp"
#include "graspgen/grasp/grasp_wrench.hpp"

namespace graspgen {
namespace {

// swallows GLPK's terminal output (GLPK switches the terminal back on to report an error)
int glpkSilence(void*, const char*) { return 1; }

// where an internal GLPK error (glp_error, normally abort()) jumps back to
struct GlpkErrorJump {
  std::jmp_buf buf;
};
void glpkErrorHook(void* info) { std::longjmp(static_cast<GlpkErrorJump*>(info)->buf, 1); }

// The LP in GLPK's terms, solved inside a setjmp guard so that a GLPK internal error becomes
// "not solved" instead of killing the batch job. Only plain C data lives in this frame (longjmp
// must skip no destructor); after an error GLPK's docs require glp_free_env(), which also frees
// the problem. Returns false on such an error; otherwise sets *ret (glp_simplex) and *status.
bool solveGuarded(int d, int N, const double* obj, int nnz, const int* ia, const int* ja,
                  const double* ar, int* ret, int* status, double* value) {
  GlpkErrorJump jump;
  if (setjmp(jump.buf) != 0) {
    glp_error_hook(nullptr, nullptr);
    glp_free_env();
    return false;
  }
  glp_term_out(GLP_OFF);
  glp_term_hook(glpkSilence, nullptr);
  glp_error_hook(glpkErrorHook, &jump);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  glp_add_cols(lp, d);
  for (int k = 0; k < d; ++k) {
    glp_set_col_bnds(lp, k + 1, GLP_FR, 0.0, 0.0);
    glp_set_obj_coef(lp, k + 1, obj[k]);
  }
  glp_add_rows(lp, N);
  for (int j = 0; j < N; ++j) glp_set_row_bnds(lp, j + 1, GLP_UP, 0.0, 1.0);
  glp_load_matrix(lp, nnz, ia, ja, ar);
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;  // x = 0 is feasible: the standard basis is a primal feasible start
  glp_scale_prob(lp, GLP_SF_EQ);  // max-norm equilibration only: wrench rows are ~unit already
  *ret = glp_simplex(lp, &parm);
  if (*ret != 0) {  // a singular or ill-conditioned basis: retry from an advanced basis
    glp_adv_basis(lp, 0);
    *ret = glp_simplex(lp, &parm);
  }
  *status = glp_get_status(lp);
  *value = glp_get_obj_val(lp);
  glp_delete_prob(lp);
  glp_error_hook(nullptr, nullptr);
  return true;
}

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

  freeGlpkAtThreadExit();
  const VecX P = W.rowwise().mean();
  const VecX obj = -P;
  const MatX A = W.colwise() - P;  // rows of the LP: (w_j - P)^T
  // centring leaves rounding noise (~1e-17) where a coefficient is exactly 0; such entries
  // wreck GLPK's geometric-mean scaling (seen: optimum 1/6 reported instead of 1), so they are
  // dropped: an error below 1e-13 relative, far inside kLpClosureMargin
  const double drop = 1e-13 * A.cwiseAbs().maxCoeff();
  std::vector<int> ia(1), ja(1);  // GLPK arrays are 1-based: element 0 unused
  std::vector<double> ar(1);
  for (int j = 0; j < N; ++j)
    for (int k = 0; k < d; ++k) {
      const double a = A(k, j);
      if (std::abs(a) <= drop) continue;
      ia.push_back(j + 1);
      ja.push_back(k + 1);
      ar.push_back(a);
    }
  int ret = 0, status = 0;
  double value = 0;
  if (!solveGuarded(d, N, obj.data(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(),
                    ar.data(), &ret, &status, &value))
    return res;
  if (ret != 0) return res;
  if (status == GLP_UNBND) {
    res.lp_solved = true;
    return res;
  }
  if (status != GLP_OPT) return res;
  res.lp_solved = true;
  res.lp_value = value;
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
