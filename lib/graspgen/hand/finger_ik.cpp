#include "graspgen/hand/finger_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "graspgen/kinematics/damped_least_squares.hpp"

namespace graspgen {
namespace {

constexpr double kGeomTol = 1e-9;  // parallel / perpendicular / in-plane tests (m, unitless)

int sourceOf(const HandJoint& J) { return J.actuated >= 0 ? J.actuated : J.mimic_source; }
double multOf(const HandJoint& J) { return J.actuated >= 0 ? 1.0 : J.mimic_multiplier; }

// the solve state: target, configuration, FK counter
struct Solve {
  const HandModel& M;
  HandData& D;
  int f;
  Vec3 t;
  VecX& q;
  int fk = 0;
  Vec3 tip() {
    fingerForwardKinematics(M, D, q, f);
    ++fk;
    return fingertipCentre(M, D, f);
  }
  double error() { return (tip() - t).norm(); }
  // the tip after a change of q[a] alone since the last FK: the finger's joints from the first
  // one q[a] moves (itself or a coupled joint) on; the same transforms as a whole FK
  Vec3 tipMoving(size_t first) {
    fingerForwardKinematicsFrom(M, D, q, f, first);
    ++fk;
    return fingertipCentre(M, D, f);
  }
  size_t firstMovedBy(int a) const {
    const auto& fkj = M.fingers[static_cast<size_t>(f)].fk_joints;
    for (size_t k = 0; k < fkj.size(); ++k) {
      const HandJoint& J = M.joints[static_cast<size_t>(fkj[k])];
      if (J.actuated == a || J.mimic_source == a) return k;
    }
    return fkj.size();
  }
  // d tip / d q[a] at the last FK (a must be one of the finger's joints)
  Vec3 column(int a) const {
    const Finger& F = M.fingers[static_cast<size_t>(f)];
    const Eigen::Matrix3Xd J = fingertipJacobian(M, D, f);
    return J.col(static_cast<Eigen::Index>(std::find(F.joints.begin(), F.joints.end(), a) - F.joints.begin()));
  }
};

// safeguarded Newton for a root of g in [a, z] where g(a), g(z) differ in sign; gd(x) returns
// (g, g') at x
template <class G>
double bracketedNewton(G&& gd, double a, double ga, double z) {
  double x = 0.5 * (a + z);
  for (int it = 0; it < 40; ++it) {
    const auto [gx, dx] = gd(x);
    if (gx == 0) return x;
    if ((gx < 0) == (ga < 0)) { a = x; ga = gx; } else z = x;
    double next = dx != 0 ? x - gx / dx : 0.5 * (a + z);
    if (!(next > std::min(a, z) && next < std::max(a, z))) next = 0.5 * (a + z);
    if (std::abs(next - x) < 1e-14) return next;
    x = next;
  }
  return x;
}

// v + k * period inside [lo, hi] when some k allows it, else the clamped value nearest to one
double wrapInto(double v, double lo, double hi, double period) {
  double best = std::clamp(v, lo, hi), best_d = std::abs(best - v);
  for (int k = -3; k <= 3; ++k) {
    const double w = v + k * period, c = std::clamp(w, lo, hi), d = std::abs(c - w);
    if (d < best_d - 1e-15) { best = c; best_d = d; }
  }
  return best;
}

// golden-section minimum of f on [a, b]
template <class F>
double golden(F&& f, double a, double b, int iterations = 48) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - r * (b - a), x2 = a + r * (b - a), f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iterations; ++i) {
    if (f1 < f2) { b = x2; x2 = x1; f2 = f1; x1 = b - r * (b - a); f1 = f(x1); }
    else { a = x1; x1 = x2; f1 = f2; x2 = a + r * (b - a); f2 = f(x2); }
  }
  return f1 < f2 ? x1 : x2;
}

// global minimum of f on [lo, hi]: 32 samples, then golden refinement around each local minimum
template <class F>
double minimise1D(F&& f, double lo, double hi) {
  if (!(hi > lo)) return lo;
  constexpr int N = 32;
  double xs[N + 1], fs[N + 1];
  for (int i = 0; i <= N; ++i) { xs[i] = lo + (hi - lo) * i / N; fs[i] = f(xs[i]); }
  double best_x = xs[0], best_f = fs[0];
  for (int i = 0; i <= N; ++i) {
    if ((i > 0 && fs[i] > fs[i - 1]) || (i < N && fs[i] > fs[i + 1])) continue;
    const double x = golden(f, xs[std::max(i - 1, 0)], xs[std::min(i + 1, N)]);
    const double fx = f(x);
    if (fx < best_f) { best_f = fx; best_x = x; }
    if (fs[i] < best_f) { best_f = fs[i]; best_x = xs[i]; }
  }
  return best_x;
}

// the fingertip-position problem of dampedLeastSquares: normal equations
// (J^T J + lambda (diag(J^T J) + 1e-6)) dx = J^T e, steps clamped to the limits
struct TipProblem {
  Solve& s;
  const std::vector<int>& free;
  const std::vector<Eigen::Index>& col;
  double stop;
  Eigen::Index n;
  Vec3 e;
  double err;
  VecX x_old, dx, g;
  MatX A, Jf;
  TipProblem(Solve& solve, const std::vector<int>& f, const std::vector<Eigen::Index>& c, double stop_at)
      : s(solve), free(f), col(c), stop(stop_at), n(static_cast<Eigen::Index>(f.size())), e(s.t - s.tip()), err(e.norm()),
        x_old(n), dx(n), g(n), A(n, n), Jf(3, n) {}
  bool converged() const { return !(err > stop); }
  void linearise() {
    const Eigen::Matrix3Xd J = fingertipJacobian(s.M, s.D, s.f);
    for (Eigen::Index k = 0; k < n; ++k) Jf.col(k) = J.col(col[static_cast<size_t>(k)]);
    A.noalias() = Jf.transpose() * Jf;
    g.noalias() = Jf.transpose() * e;
    for (Eigen::Index k = 0; k < n; ++k) x_old[k] = s.q[free[static_cast<size_t>(k)]];
  }
  bool tryStep(double lambda) {
    MatX B = A;
    for (Eigen::Index k = 0; k < n; ++k) B(k, k) += lambda * (A(k, k) + 1e-6);
    dx = B.ldlt().solve(g);
    for (Eigen::Index k = 0; k < n; ++k) {
      const int a = free[static_cast<size_t>(k)];
      s.q[a] = std::clamp(x_old[k] + dx[k], s.M.q_lower[a], s.M.q_upper[a]);
    }
    const Vec3 e_new = s.t - s.tip();
    if (!(e_new.norm() < err)) return false;
    e = e_new;
    err = e.norm();
    return true;
  }
  void stalled() {  // restore the best point
    for (Eigen::Index k = 0; k < n; ++k) s.q[free[static_cast<size_t>(k)]] = x_old[k];
    s.tip();
  }
};

// numeric least squares from one start; returns the error reached
double levenbergMarquardt(Solve& s, const std::vector<int>& free, const std::vector<Eigen::Index>& col,
                          int iterations, double stop) {
  TipProblem p(s, free, col, stop);
  DampingSchedule schedule;
  schedule.initial = 1e-3;
  schedule.shrink = 0.2;
  schedule.floor = 1e-9;
  schedule.grow = 8;
  schedule.max_attempts = std::numeric_limits<int>::max();
  schedule.ceiling = 1e10;
  dampedLeastSquares(p, schedule, iterations);
  return p.err;
}

// radical inverse of i in base b (Halton sequence): deterministic, well spread restart seeds
double halton(int i, int b) {
  double f = 1, r = 0;
  for (; i > 0; i /= b) { f /= b; r += f * (i % b); }
  return r;
}

// numeric IK: starts at q, q_rest and Halton seeds; keeps the best; returns its error
double solveNumeric(Solve& s, const std::vector<int>& free, int restarts, int iterations, double tol) {
  const HandModel& M = s.M;
  const Finger& F = M.fingers[static_cast<size_t>(s.f)];
  std::vector<Eigen::Index> col;
  for (int a : free)
    col.push_back(static_cast<Eigen::Index>(std::find(F.joints.begin(), F.joints.end(), a) - F.joints.begin()));
  static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
  const double stop = std::min(1e-9, 1e-3 * tol);
  VecX best = s.q;
  double best_err = std::numeric_limits<double>::infinity();
  for (int start = 0; start < restarts + 2; ++start) {
    for (size_t k = 0; k < free.size(); ++k) {
      const int a = free[k];
      double v = start == 0 ? best[a] : start == 1 ? M.q_rest[a]
                 : M.q_lower[a] + (M.q_upper[a] - M.q_lower[a]) * halton(start - 1, primes[k % 12]);
      s.q[a] = std::clamp(v, M.q_lower[a], M.q_upper[a]);
    }
    if (start == 0) best = s.q;
    const double err = levenbergMarquardt(s, free, col, iterations, stop);
    if (err < best_err) { best_err = err; best = s.q; }
    if (best_err <= tol) break;
  }
  s.q = best;
  return best_err;
}

// the planar part of the closed form, for the current azimuth; leaves the best q in s.q
double solvePlanar(Solve& s, const FingerIKStructure& S) {
  const HandModel& M = s.M;
  const int b = S.q_b;
  if (S.q_c < 0) {  // one variable: the nearest point of a curve (samples, then Gauss-Newton)
    const double lo = M.q_lower[b], hi = M.q_upper[b];
    constexpr int N = 8;
    double fs[N + 1];
    for (int i = 0; i <= N; ++i) { s.q[b] = lo + (hi - lo) * i / N; fs[i] = (s.tip() - s.t).squaredNorm(); }
    double best_x = lo, best_f = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= N; ++i) {
      if ((i > 0 && fs[i] > fs[i - 1]) || (i < N && fs[i] > fs[i + 1])) continue;  // not a local minimum
      double x = lo + (hi - lo) * i / N;
      for (int it = 0; it < 30; ++it) {
        s.q[b] = x;
        const Vec3 r = s.tip() - s.t;
        const Vec3 j = s.column(b);
        const double jj = j.squaredNorm();
        if (!(jj > 0)) break;
        const double next = std::clamp(x - r.dot(j) / jj, lo, hi);
        if (std::abs(next - x) < 1e-14) { x = next; break; }
        x = next;
      }
      s.q[b] = x;
      const double fx = (s.tip() - s.t).squaredNorm();
      if (fx < best_f) { best_f = fx; best_x = x; }
    }
    s.q[b] = best_x;
    return s.error();
  }
  // two variables: |tip - o1| depends on q_c only; solve it equal to the target distance in the plane
  const int c = S.q_c;
  const HandJoint& P = M.joints[static_cast<size_t>(S.planar_joint)];
  s.tip();
  const Pose X1 = s.D.X_PJ[static_cast<size_t>(S.planar_joint)];
  const Vec3 o1 = X1.translation(), n = X1.linear() * P.axis;
  const Vec3 tp = s.t - n * n.dot(s.t - o1);  // target projected into the plane of motion
  const double dist = (tp - o1).norm();
  // from here to the roots only q[c] moves: FK from its first joint on
  const size_t from_c = s.firstMovedBy(c);
  auto g = [&](double x) { s.q[c] = x; return (s.tipMoving(from_c) - o1).norm() - dist; };
  auto gd = [&](double x) {
    s.q[c] = x;
    const Vec3 v = s.tipMoving(from_c) - o1;
    const double nv = v.norm();
    return std::pair<double, double>(nv - dist, nv > 0 ? v.dot(s.column(c)) / nv : 0.0);
  };
  constexpr int N = 8;
  const double lo = M.q_lower[c], hi = M.q_upper[c];
  std::vector<double> roots;
  double prev_x = lo, prev_g = g(lo);
  if (prev_g == 0) roots.push_back(lo);
  for (int i = 1; i <= N && hi > lo; ++i) {
    const double x = lo + (hi - lo) * i / N, gx = g(x);
    if (gx == 0) roots.push_back(x);
    else if ((prev_g < 0) != (gx < 0) && prev_g != 0) roots.push_back(bracketedNewton(gd, prev_x, prev_g, x));
    prev_x = x;
    prev_g = gx;
  }
  if (roots.empty()) roots.push_back(minimise1D([&](double x) { return std::abs(g(x)); }, lo, hi));
  const double m_b = multOf(P);
  const double qb0 = s.q[b];
  VecX best = s.q;
  double best_err = std::numeric_limits<double>::infinity();
  for (double r : roots) {
    s.q[c] = r;
    s.q[b] = qb0;
    const Vec3 v = s.tip() - o1, w = tp - o1;
    const double delta = std::atan2(n.dot(v.cross(w)), v.dot(w));
    s.q[b] = wrapInto(qb0 + delta / m_b, M.q_lower[b], M.q_upper[b], 2 * M_PI / std::abs(m_b));
    const double err = s.error();
    if (err < best_err) { best_err = err; best = s.q; }
  }
  s.q = best;
  return best_err;
}

// closed form: azimuth candidates (towards the target and opposite), then the planar problem
double solveClosedForm(Solve& s, const FingerIKStructure& S, const std::vector<bool>& is_free) {
  const HandModel& M = s.M;
  std::vector<double> azimuths;
  if (S.azimuth_joint >= 0 && is_free[static_cast<size_t>(S.azimuth_q)]) {
    const HandJoint& A = M.joints[static_cast<size_t>(S.azimuth_joint)];
    const int a = S.azimuth_q;
    s.tip();
    const Pose& X0 = s.D.X_PJ[static_cast<size_t>(S.azimuth_joint)];  // static: the finger base
    const Vec3 u = X0.linear() * A.axis, o0 = X0.translation();
    const Pose& X1 = s.D.X_PJ[static_cast<size_t>(S.planar_joint)];
    const Vec3 n = X1.linear() * M.joints[static_cast<size_t>(S.planar_joint)].axis;
    const Vec3 w = n.cross(u);  // a direction of the current plane of motion, normal to u
    Vec3 tperp = s.t - o0;
    tperp -= u * u.dot(tperp);
    const double m = multOf(A), period = 2 * M_PI / std::abs(m);
    if (tperp.norm() < 1e-12) {
      azimuths.push_back(s.q[a]);
    } else {
      const double delta = std::atan2(u.dot(w.cross(tperp)), w.dot(tperp));
      std::vector<double> clamped;
      for (double d : {delta, delta + M_PI}) {  // towards the target, and reaching over the axis
        const double raw = s.q[a] + d / m, v = wrapInto(raw, M.q_lower[a], M.q_upper[a], period);
        const double off = std::remainder(v - raw, period);  // 0 when no clamping was needed
        (std::abs(off) < 1e-12 ? azimuths : clamped).push_back(v);
      }
      if (azimuths.empty()) azimuths = clamped;
    }
  } else {
    azimuths.push_back(S.azimuth_q >= 0 ? s.q[S.azimuth_q] : 0.0);
  }
  VecX best = s.q;
  double best_err = std::numeric_limits<double>::infinity();
  for (double az : azimuths) {
    if (S.azimuth_q >= 0) s.q[S.azimuth_q] = az;
    const double err = solvePlanar(s, S);
    if (err < best_err) { best_err = err; best = s.q; }
  }
  s.q = best;
  return best_err;
}

}  // namespace

FingerIKResult solveFingerIK(const HandModel& model, HandData& scratch, int finger, const Vec3& p_P_target, VecX& q,
                             const FingerIKRequest& req) {
  const Finger& F = model.fingers[static_cast<size_t>(finger)];
  std::vector<int> free;
  std::vector<bool> is_free(static_cast<size_t>(model.nq()), false);
  for (int a : F.joints)
    if (!req.locked || !(*req.locked)[static_cast<size_t>(a)]) { free.push_back(a); is_free[static_cast<size_t>(a)] = true; }
  VecX work = q;
  for (int a : free) work[a] = std::clamp(work[a], model.q_lower[a], model.q_upper[a]);
  Solve s{model, scratch, finger, p_P_target, work};
  FingerIKResult res;
  const FingerIKStructure& S = F.ik;
  const bool planar_free = S.q_b >= 0 && is_free[static_cast<size_t>(S.q_b)] && (S.q_c < 0 || is_free[static_cast<size_t>(S.q_c)]);
  double err;
  if (free.empty()) {
    err = s.error();
  } else if (req.method == FingerIKMethod::Auto && S.closed_form && planar_free) {
    err = solveClosedForm(s, S, is_free);
    res.closed_form = true;
    if (err > req.tolerance) {  // clamped at a limit or out of reach: polish numerically
      const double polished = solveNumeric(s, free, 0, req.max_iterations, req.tolerance);
      if (polished < err) { err = polished; res.closed_form = false; }
    }
  } else {
    err = solveNumeric(s, free, req.restarts, req.max_iterations, req.tolerance);
  }
  err = s.error();  // leaves the scratch at the returned configuration
  for (int a : free) q[a] = work[a];
  res.error = err;
  res.reached = err <= req.tolerance;
  res.fk_evaluations = s.fk;
  return res;
}

FingerIKStructure analyseFingerIK(const HandModel& M, const HandData& rest, int finger) {
  const Finger& F = M.fingers[static_cast<size_t>(finger)];
  FingerIKStructure S;
  std::vector<int> qdep, src;
  for (int j : F.chain) {
    const HandJoint& J = M.joints[static_cast<size_t>(j)];
    if (!J.dependsOnQ()) continue;
    const int a = sourceOf(J);
    if (std::find(F.joints.begin(), F.joints.end(), a) == F.joints.end()) { S.reason = "joint " + J.name + " is on the chain but not planned"; return S; }
    if (J.type == JointType::Prismatic) { S.reason = "prismatic joint " + J.name; return S; }
    qdep.push_back(j);
    src.push_back(a);
  }
  auto axisP = [&](int j) { return Vec3(rest.X_PJ[static_cast<size_t>(j)].linear() * M.joints[static_cast<size_t>(j)].axis); };
  auto originP = [&](int j) { return Vec3(rest.X_PJ[static_cast<size_t>(j)].translation()); };
  const Vec3 tip = rest.X_PL[static_cast<size_t>(F.tip_link)] * F.tip_offset;
  auto allParallel = [&](size_t from) {
    for (size_t k = from + 1; k < qdep.size(); ++k)
      if (axisP(qdep[k]).cross(axisP(qdep[from])).norm() > kGeomTol) return false;
    return from < qdep.size();
  };
  size_t first_planar = 0;
  if (qdep.size() >= 2 && std::count(src.begin(), src.end(), src[0]) == 1 && allParallel(1)) {
    const Vec3 u = axisP(qdep[0]), n = axisP(qdep[1]), o0 = originP(qdep[0]);
    bool in_plane = std::abs(u.dot(n)) < kGeomTol && std::abs(n.dot(tip - o0)) < kGeomTol;
    for (size_t k = 1; k < qdep.size(); ++k) in_plane = in_plane && std::abs(n.dot(originP(qdep[k]) - o0)) < kGeomTol;
    if (in_plane) {
      S.azimuth_joint = qdep[0];
      S.azimuth_q = src[0];
      first_planar = 1;
    }
  }
  if (first_planar == 0 && !allParallel(0)) { S.reason = "joint axes are not an azimuth joint followed by parallel joints"; return S; }
  std::vector<int> vars(src.begin() + static_cast<long>(first_planar), src.end());
  S.planar_joint = qdep[first_planar];
  S.q_b = vars[0];
  for (size_t k = 1; k < vars.size(); ++k) {
    if (vars[k] == S.q_b) {
      if (S.q_c >= 0) { S.reason = "the first planar variable drives more than the first planar joint"; S.q_b = -1; return S; }
      continue;
    }
    if (S.q_c >= 0 && vars[k] != S.q_c) { S.reason = "more than two planar variables (redundant finger)"; S.q_b = S.q_c = -1; return S; }
    S.q_c = vars[k];
  }
  if (S.q_c >= 0 && std::count(vars.begin(), vars.end(), S.q_b) != 1) {
    S.reason = "the first planar variable drives more than the first planar joint";
    S.q_b = S.q_c = -1;
    return S;
  }
  S.closed_form = true;
  return S;
}

}  // namespace graspgen
