#include "graspgen/grasp/contact_filters.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace graspgen {

Vec3 forceEllipsoidAxis(const Eigen::Matrix3Xd& J) {
  if (J.cols() == 0 || J.norm() == 0.0) return Vec3::Zero();
  // eigenvectors of J J^T (3x3, symmetric): cheaper and as exact as an SVD of J
  Eigen::SelfAdjointEigenSolver<Mat3> es(J * J.transpose());
  Vec3 axis = es.eigenvectors().col(2);  // eigenvalues ascend
  const Vec3 closing = J * Eigen::VectorXd::Ones(J.cols());
  if (axis.dot(closing) < 0) axis = -axis;
  return axis;
}

double forceEllipsoidAngle(const Eigen::Matrix3Xd& J, const Vec3& n_outward) {
  const Vec3 a = forceEllipsoidAxis(J);
  if (a.squaredNorm() == 0.0) return M_PI;
  const double c = std::clamp(a.dot(-n_outward.normalized()), -1.0, 1.0);
  return std::acos(c);
}

Eigen::Matrix3Xd withoutColumn(const Eigen::Matrix3Xd& J, int col) {
  if (col < 0 || col >= J.cols()) return J;
  Eigen::Matrix3Xd R(3, J.cols() - 1);
  for (int c = 0, k = 0; c < J.cols(); ++c)
    if (c != col) R.col(k++) = J.col(c);
  return R;
}

}  // namespace graspgen
