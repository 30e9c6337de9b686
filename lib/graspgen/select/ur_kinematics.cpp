#include "graspgen/select/ur_kinematics.hpp"

#include <cmath>

namespace graspgen {
namespace {

// one standard DH transform Rz(theta) Tz(d) Tx(a) Rx(alpha)
Pose dhTransform(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Pose T = Pose::Identity();
  T.matrix() << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,            //
      0, sa, ca, d,                             //
      0, 0, 0, 1;
  return T;
}

double wrap(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // in [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

// clamps x to [-1, 1] when it is within tol outside; returns false when farther out
bool clampUnit(double& x, double tol) {
  if (x > 1.0 + tol || x < -1.0 - tol || !std::isfinite(x)) return false;
  x = std::min(1.0, std::max(-1.0, x));
  return true;
}

}  // namespace

Pose urForward(const UrDh& dh, const UrJoints& q) {
  const double h = M_PI / 2;
  return dhTransform(q[0], dh.d1, 0, h) * dhTransform(q[1], 0, dh.a2, 0) *
         dhTransform(q[2], 0, dh.a3, 0) * dhTransform(q[3], dh.d4, 0, h) *
         dhTransform(q[4], dh.d5, 0, -h) * dhTransform(q[5], dh.d6, 0, 0);
}

void urInverse(const UrDh& dh, const Pose& X_BF, const UrIkRequest& request, UrIkResult& result) {
  result.count = 0;
  result.singular_wrist = false;
  const Mat3 R = X_BF.linear();
  const Vec3 p = X_BF.translation();
  const Vec3 x6 = R.col(0), y6 = R.col(1), z6 = R.col(2);
  // wrist centre (origin of DH frame 5): p05 . z1 = d4 with z1 = (sin q1, -cos q1, 0)
  const Vec3 p05 = p - dh.d6 * z6;
  const double rho = std::hypot(p05.x(), p05.y());
  if (!(rho > 0)) return;  // wrist centre on the base axis: no q1 when d4 != 0
  double s = dh.d4 / rho;
  if (!clampUnit(s, request.clamp)) return;  // wrist centre inside the d4 cylinder
  const double psi = std::atan2(p05.y(), p05.x());
  const double q1s[2] = {psi + std::asin(s), psi + M_PI - std::asin(s)};
  const int n1 = std::abs(s) == 1.0 ? 1 : 2;  // shoulder singularity: both branches coincide

  for (int i1 = 0; i1 < n1; ++i1) {
    const double q1 = q1s[i1], s1 = std::sin(q1), c1 = std::cos(q1);
    const Vec3 z1(s1, -c1, 0.0);
    // wrist 2: z6 . z1 = cos q5
    double c5 = z6.dot(z1);
    if (!clampUnit(c5, request.clamp)) continue;
    const double a5 = std::acos(c5);
    const int n5 = a5 == 0.0 ? 1 : 2;
    for (int i5 = 0; i5 < n5; ++i5) {
      const double q5 = i5 == 0 ? a5 : -a5, s5 = std::sin(q5);
      // wrist 3: x6 . z1 = cos q6 sin q5, y6 . z1 = -sin q6 sin q5
      double q6;
      if (std::abs(s5) < request.singular_sin) {
        q6 = request.q6_when_singular;
        result.singular_wrist = true;
      } else {
        q6 = std::atan2(-y6.dot(z1) / s5, x6.dot(z1) / s5);
      }
      // frames 1..4 turn about parallel axes: T14 = T01^-1 T06 T56^-1 T45^-1
      const Pose T01 = dhTransform(q1, dh.d1, 0, M_PI / 2);
      const Pose T45 = dhTransform(q5, dh.d5, 0, -M_PI / 2);
      const Pose T56 = dhTransform(q6, dh.d6, 0, 0);
      const Pose T14 = T01.inverse() * X_BF * T56.inverse() * T45.inverse();
      // origin of frame 3 in frame 1 (frame 4 origin minus d4 along the common z)
      const double px = T14(0, 3), py = T14(1, 3);
      double c3 = (px * px + py * py - dh.a2 * dh.a2 - dh.a3 * dh.a3) / (2.0 * dh.a2 * dh.a3);
      if (!clampUnit(c3, request.clamp)) continue;
      const double a3 = std::acos(c3);
      const int n3 = a3 == 0.0 ? 1 : 2;
      for (int i3 = 0; i3 < n3; ++i3) {
        const double q3 = i3 == 0 ? a3 : -a3;
        const double q2 = std::atan2(py, px) - std::atan2(dh.a3 * std::sin(q3), dh.a2 + dh.a3 * std::cos(q3));
        // x4 in frame 1 is (cos(q2+q3+q4), sin(q2+q3+q4), 0)
        const double q4 = std::atan2(T14(1, 0), T14(0, 0)) - q2 - q3;
        UrJoints q{wrap(q1), wrap(q2), wrap(q3), wrap(q4), wrap(q5), wrap(q6)};
        const Pose X = urForward(dh, q);
        const double ep = (X.translation() - p).norm();
        const double er = Eigen::AngleAxisd(X.linear().transpose() * R).angle();
        if (ep > request.verify || er > request.verify) continue;
        result.q[result.count++] = q;
      }
    }
  }
}

}  // namespace graspgen
