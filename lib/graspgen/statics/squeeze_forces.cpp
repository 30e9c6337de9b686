#include "graspgen/statics/squeeze_forces.hpp"

#include <cmath>

#include <glpk.h>

#include "graspgen/statics/glpk_thread.hpp"

namespace graspgen {
namespace {

// the LP of the header: columns the cones' edges; rows the 6 balance rows, then one normal-part
// row per contact. x: the forces for unit force, when the LP is solved
bool conesSqueeze(const MatX& G, const std::vector<Vec3>& n_in, double mu, VecX& x) {
  const int k = int(n_in.size()), m = 8;
  std::vector<Vec3> e(size_t(k * m));
  for (int i = 0; i < k; ++i) {
    const Vec3 n = n_in[size_t(i)].normalized();
    Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    for (int j = 0; j < m; ++j) {
      const double a = 2 * M_PI * j / m;
      e[size_t(i * m + j)] = n + 0.8 * mu * (std::cos(a) * t1 + std::sin(a) * t2);
    }
  }
  freeGlpkAtThreadExit();
  glp_term_out(GLP_OFF);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  glp_add_cols(lp, k * m);
  for (int c = 0; c < k * m; ++c) {
    glp_set_col_bnds(lp, c + 1, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp, c + 1, 1.0);
  }
  glp_add_rows(lp, 6 + k);
  for (int r = 0; r < 6; ++r) glp_set_row_bnds(lp, r + 1, GLP_FX, 0.0, 0.0);
  for (int i = 0; i < k; ++i) glp_set_row_bnds(lp, 6 + i + 1, GLP_DB, 0.25, 1.0);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < m; ++j) {
      const int c = i * m + j + 1;
      const Vec6 w = G.block<6, 3>(0, 3 * i) * e[size_t(i * m + j)];
      for (int r = 0; r < 6; ++r)
        if (w[r] != 0) { ia.push_back(r + 1); ja.push_back(c); ar.push_back(w[r]); }
      ia.push_back(6 + i + 1); ja.push_back(c); ar.push_back(1.0);  // normal part of each edge is 1
    }
  glp_load_matrix(lp, int(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_ON;
  parm.it_lim = 2000;  // a few dozen pivots normally; a degenerate problem must not cycle (no time limit: no clock)
  const int ret = glp_simplex(lp, &parm);
  const bool ok = ret == 0 && glp_get_status(lp) == GLP_OPT;
  if (ok) {
    x = VecX::Zero(3 * k);
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < m; ++j) x.segment<3>(3 * i) += glp_get_col_prim(lp, i * m + j + 1) * e[size_t(i * m + j)];
  }
  glp_delete_prob(lp);
  return ok;
}

}  // namespace

SqueezeForces balancedSqueezeForces(const std::vector<Vec3>& p, const std::vector<Vec3>& n_in, const Vec3& ref, double force,
                                    double mu) {
  const Eigen::Index k = Eigen::Index(p.size());
  SqueezeForces out;
  out.f = VecX::Zero(3 * k);
  if (k == 0 || !(force > 0)) return out;
  MatX G = MatX::Zero(6, 3 * k);
  VecX f0(3 * k);
  for (Eigen::Index i = 0; i < k; ++i) {
    G.block<3, 3>(0, 3 * i).setIdentity();
    const Vec3 r = p[size_t(i)] - ref;
    Mat3 cross;
    cross << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    G.block<3, 3>(3, 3 * i) = cross;
    f0.segment<3>(3 * i) = force * n_in[size_t(i)].normalized();
  }
  if (conesSqueeze(G, n_in, mu, out.f)) {
    out.f *= force;
    out.in_cones = true;
  } else {
    const MatX GGt = G * G.transpose() + 1e-12 * MatX::Identity(6, 6);
    out.f = f0 - G.transpose() * GGt.ldlt().solve(G * f0);
  }
  return out;
}

}  // namespace graspgen
